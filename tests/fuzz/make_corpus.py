#!/usr/bin/env python3
"""Writes the fuzzers' seed corpus (corpus/project, corpus/image): small valid
files and broken ones, each a few KiB at most. Seeds named valid-* must load,
broken-* must be refused with a message (FuzzReplayTest.cpp checks both).
Needs python3 and oiiotool (openimageio-tools). Run from anywhere:
    python3 tests/fuzz/make_corpus.py
"""
import json, os, struct, subprocess, sys, tempfile, zipfile, zlib

here = os.path.dirname(os.path.abspath(__file__))
proj = os.path.join(here, "corpus", "project")
img = os.path.join(here, "corpus", "image")
data = os.path.join(here, "..", "data", "tsk")
os.makedirs(proj, exist_ok=True)
os.makedirs(img, exist_ok=True)
tmp = tempfile.mkdtemp()


def oiio(name, *args):
    out = os.path.join(tmp, name)
    subprocess.run(["oiiotool", *args, "-o", out], check=True)
    return open(out, "rb").read()


def png_chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def png(width, height, rows=None):
    """An 8-bit greyscale PNG; rows: the raw scanlines (default: zeros)."""
    if rows is None:
        rows = b"".join(b"\0" + bytes(width) for _ in range(height))
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 0, 0, 0, 0))
            + png_chunk(b"IDAT", zlib.compress(rows)) + png_chunk(b"IEND", b""))


def write(path, data):
    with open(path, "wb") as f:
        f.write(data)


# Images.
small_png = oiio("c.png", "--pattern", "checker:width=4:height=4", "8x8", "3", "-d", "uint8")
write(os.path.join(img, "valid-rgb8.png"), small_png)
write(os.path.join(img, "valid-rgba16.png"),
      oiio("c16.png", "--pattern", "checker:width=2:height=2", "6x5", "4", "-d", "uint16"))
write(os.path.join(img, "valid-grey.jpg"),
      oiio("c.jpg", "--pattern", "constant:color=0.5", "8x8", "1", "-d", "uint8"))
write(os.path.join(img, "valid-float.tif"),
      oiio("c.tif", "--pattern", "fill:top=0,0,0:bottom=1,1,1", "4x6", "3", "-d", "float", "--compression", "zip"))
write(os.path.join(img, "valid-half.exr"),
      oiio("c.exr", "--pattern", "checker", "8x4", "4", "-d", "half"))
write(os.path.join(img, "valid-grey.png"), png(5, 3))
write(os.path.join(img, "broken-empty.png"), b"")
write(os.path.join(img, "broken-truncated.png"), small_png[: len(small_png) // 2])
write(os.path.join(img, "broken-huge-header.png"), png(100000, 100000, rows=b"\0" * 16))
write(os.path.join(img, "broken-zero-width.png"), png(0, 4, rows=b""))
write(os.path.join(img, "broken-not-an-image.png"), b"this is not an image at all\n" * 4)

# Projects.
spec = json.load(open(os.path.join(data, "spec-example.json")))


def tsk(entries, mimetype=True):
    """A .tsk from (name, bytes) pairs; mimetype first and stored, as the spec says."""
    path = os.path.join(tmp, "p.tsk")
    with zipfile.ZipFile(path, "w") as z:
        if mimetype:
            z.writestr(zipfile.ZipInfo("mimetype"), b"application/x-texsketch", zipfile.ZIP_STORED)
        for name, body in entries:
            info = zipfile.ZipInfo(name)
            info.compress_type = zipfile.ZIP_DEFLATED
            z.writestr(info, body)
    return open(path, "rb").read()


def project(**changes):
    p = json.loads(json.dumps(spec))
    p.update(changes)
    return json.dumps(p).encode()


tex = png(4, 4, rows=b"".join(b"\0" + bytes([0, 255, 0, 255]) for _ in range(4)))
base = png(64, 48)
good = [("project.json", project()), ("image.png", base), ("textures/checker.png", tex)]
write(os.path.join(proj, "valid-spec-example.tsk"), tsk(good))
write(os.path.join(proj, "valid-no-regions.tsk"),
      tsk([("project.json", project(regions=[], textures={})), ("image.png", base)]))
write(os.path.join(proj, "broken-not-a-zip.tsk"), b"PK\x03\x04 but nothing else of a zip")
write(os.path.join(proj, "broken-truncated.tsk"), tsk(good)[:300])
write(os.path.join(proj, "broken-no-mimetype.tsk"), tsk(good, mimetype=False))
write(os.path.join(proj, "broken-json-syntax.tsk"),
      tsk([("project.json", b'{"format": "texsketch", "version": 1,'), ("image.png", base)]))
write(os.path.join(proj, "broken-newer-version.tsk"),
      tsk([("project.json", project(version=99)), ("image.png", base), ("textures/checker.png", tex)]))
write(os.path.join(proj, "broken-dotdot-path.tsk"),
      tsk([("project.json", project(image="../image.png")), ("image.png", base), ("textures/checker.png", tex)]))
write(os.path.join(proj, "broken-missing-image.tsk"),
      tsk([("project.json", project()), ("textures/checker.png", tex)]))
write(os.path.join(proj, "broken-undecodable-image.tsk"),
      tsk([("project.json", project()), ("image.png", base[:40]), ("textures/checker.png", tex)]))
write(os.path.join(proj, "broken-unknown-texture.tsk"),
      tsk([("project.json", project(textures={})), ("image.png", base)]))
write(os.path.join(proj, "broken-nan.tsk"),
      tsk([("project.json", project().replace(b"120.0", b"NaN", 1)), ("image.png", base),
           ("textures/checker.png", tex)]))
print("corpus written:", len(os.listdir(proj)), "projects,", len(os.listdir(img)), "images")
