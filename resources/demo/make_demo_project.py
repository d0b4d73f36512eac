#!/usr/bin/env python3
"""Builds demo.tsk from demo-photo.png and checker.png with Python's own
zipfile module: a .tsk written by a program other than TexSketch, as the
spec describes it (mimetype first and stored, then project.json and images)."""
import json, math, zipfile

def circle(cx, cy, r, n=48):
    return [[round(cx + r * math.cos(2 * math.pi * k / n), 2),
             round(cy + r * math.sin(2 * math.pi * k / n), 2)] for k in range(n)]

project = {
    "format": "texsketch",
    "version": 1,
    "image": "image.png",
    "textures": {"checker": "textures/checker.png"},
    "regions": [
        {
            "id": "ball", "name": "Ball", "visible": True,
            "silhouette": circle(300, 330, 150.5),
            "splits": [],
            "placements": [{"seed": None, "palette": "convex", "anchor": [300, 330],
                            "center": [0.0, 0.0], "scale": 1 / 150.5, "rotation": 0.0}],
            "strokes": [],
            "depth": None,
            "texture": {"id": "checker", "pin_image": [300, 330], "pin_texture": [0, 0],
                        "scale": 1.0, "rotation": 0.0, "wrap": "repeat"},
            "uv": "propagate",
            "blend": {"opacity": 1.0, "shading": 0.8},
            "contour": False,
        },
        {
            "id": "can", "name": "Can", "visible": True,
            "silhouette": [[546, 190], [734, 190], [734, 420], [700, 437], [640, 443], [580, 437], [546, 420]],
            "splits": [],
            "placements": [],
            "strokes": [
                {"canvas": [[548, 300], [732, 300]], "palette": "convex", "path": [[-0.98, 0.0], [0.98, 0.0]]},
                {"canvas": [[548, 380], [732, 380]], "palette": "convex", "path": [[-0.98, 0.0], [0.98, 0.0]]},
            ],
            "depth": None,
            "texture": None,
            "uv": "propagate",
            "blend": {"opacity": 1.0, "shading": 0.5},
            "contour": False,
        },
    ],
}

with zipfile.ZipFile("demo.tsk", "w") as z:
    info = zipfile.ZipInfo("mimetype", date_time=(1980, 1, 1, 0, 0, 0))
    info.compress_type = zipfile.ZIP_STORED
    z.writestr(info, b"application/x-texsketch")
    def add(name, data, method=zipfile.ZIP_DEFLATED):
        zi = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
        zi.compress_type = method
        z.writestr(zi, data)
    add("project.json", json.dumps(project, indent=2).encode())
    add("image.png", open("demo-photo.png", "rb").read(), zipfile.ZIP_STORED)
    add("textures/checker.png", open("checker.png", "rb").read(), zipfile.ZIP_STORED)
