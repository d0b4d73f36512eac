#!/usr/bin/env python3
"""Builds the large project of docs/performance.md ("Peak memory of
texsketch-cli render"): a 6000 x 4000 (24 MP) photo with one disc region of
4 MP (radius 1128 px) with a convex placement, the demo checker texture,
depth 1 to 1.5 and shading 0.5.

    make_large_project.py OUT.tsk [--depth 8|16] [--size W H R]

(--size 4243 2828 798: the 12 MP photo with a 2 MP region of the editor check.)

The photo is a smooth gradient with noise made by ImageMagick (`convert`),
stored as PNG; the archive is written with Python's zipfile as the spec
describes it (mimetype first and stored)."""
import json, math, os, subprocess, sys, tempfile, zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
CHECKER = os.path.join(HERE, "..", "..", "..", "resources", "demo", "checker.png")


def circle(cx, cy, r, n=128):
    return [[round(cx + r * math.cos(2 * math.pi * k / n), 2),
             round(cy + r * math.sin(2 * math.pi * k / n), 2)] for k in range(n)]


def main():
    argv = sys.argv[1:]
    depth, width, height, r = 8, 6000, 4000, 1128.0
    if "--depth" in argv:
        k = argv.index("--depth")
        depth = int(argv[k + 1])
        del argv[k:k + 2]
    if "--size" in argv:
        k = argv.index("--size")
        width, height, r = int(argv[k + 1]), int(argv[k + 2]), float(argv[k + 3])
        del argv[k:k + 4]
    if len(argv) != 1 or depth not in (8, 16):
        sys.exit(__doc__)
    out = argv[0]
    cx, cy = width / 2.0, height / 2.0
    project = {
        "format": "texsketch", "version": 1, "image": "image.png",
        "textures": {"checker": "textures/checker.png"},
        "regions": [{
            "id": "ball", "name": "Ball", "visible": True,
            "silhouette": circle(cx, cy, r), "splits": [],
            "placements": [{"seed": None, "palette": "convex", "anchor": [cx, cy],
                            "center": [0.0, 0.0], "scale": 1.0 / r, "rotation": 0.0}],
            "strokes": [], "depth": {"nearest": 1.0, "furthest": 1.5},
            "texture": {"id": "checker", "pin_image": [cx, cy], "pin_texture": [0, 0],
                        "scale": 1.0, "rotation": 20.0, "wrap": "repeat"},
            "uv": "propagate", "blend": {"opacity": 1.0, "shading": 0.5}, "contour": False,
        }],
    }
    with tempfile.TemporaryDirectory() as tmp:
        photo = os.path.join(tmp, "photo.png")
        subprocess.run(["convert", "-limit", "thread", "1", "-size", f"{width}x{height}", "gradient:#a07050-#283c58",
                        "-attenuate", "0.3", "+noise", "Gaussian", "-depth", str(depth), photo], check=True)
        with zipfile.ZipFile(out, "w") as z:
            z.writestr(zipfile.ZipInfo("mimetype"), "application/x-texsketch", compress_type=zipfile.ZIP_STORED)
            z.writestr("project.json", json.dumps(project, indent=1), compress_type=zipfile.ZIP_DEFLATED)
            z.write(photo, "image.png", compress_type=zipfile.ZIP_STORED)
            z.write(CHECKER, "textures/checker.png", compress_type=zipfile.ZIP_STORED)


if __name__ == "__main__":
    main()
