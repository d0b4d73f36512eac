#!/usr/bin/env python3
"""Renders the demo photo: a ball, a can and a cushion on a table, lit from the
upper left. Run once by hand; its output, demo-photo.png, is committed.
Pure Python so it needs nothing beyond the interpreter and ImageMagick's
`convert` (PPM to PNG)."""
import math, random, subprocess, sys

W, H = 960, 640
L = (-0.45, 0.55, 0.70)
n = math.sqrt(sum(c * c for c in L)); L = tuple(c / n for c in L)
random.seed(7)

def shade(nx, ny, nz, base, spec=0.25, shin=30):
    d = max(0.0, nx * L[0] + ny * L[1] + nz * L[2])
    hx, hy, hz = L[0], L[1], L[2] + 1.0
    hn = math.sqrt(hx * hx + hy * hy + hz * hz)
    s = max(0.0, (nx * hx + ny * hy + nz * hz) / hn) ** shin
    amb = 0.22
    return tuple(min(1.0, c * (amb + 0.85 * d) + spec * s) for c in base)

ball = (300.0, 330.0, 150.0)          # cx, cy, r
can = (640.0, 190.0, 420.0, 95.0)     # cx, top, bottom, radius
table_y = 400

px = bytearray()
for y in range(H):
    for x in range(W):
        if y < table_y:
            t = y / table_y
            col = (0.78 - 0.15 * t, 0.74 - 0.15 * t, 0.68 - 0.12 * t)
        else:
            t = (y - table_y) / (H - table_y)
            grain = 0.04 * math.sin(x * 0.05 + 6 * math.sin(y * 0.013)) 
            col = (0.55 + grain - 0.1 * t, 0.36 + grain * 0.7 - 0.07 * t, 0.22 + grain * 0.4 - 0.05 * t)
            # soft shadows on the table
            for sx, sy, rx, ry in ((ball[0] + 80, 470, 170, 40), (can[0] + 60, 425, 120, 22)):
                e = ((x - sx) / rx) ** 2 + ((y - sy) / ry) ** 2
                if e < 1.5:
                    f = 1.0 - 0.45 * max(0.0, 1.0 - e / 1.5)
                    col = tuple(c * f for c in col)
        # can: a cylinder with elliptic top
        cx, top, bot, r = can
        if abs(x - cx) < r and top < y < bot + r * 0.25 * math.sqrt(max(0.0, 1 - ((x - cx) / r) ** 2)):
            u = (x - cx) / r
            nz = math.sqrt(max(0.0, 1 - u * u))
            col = shade(u, 0.0, nz, (0.25, 0.45, 0.70), spec=0.5, shin=60)
        ex = (x - cx) / r; ey = (y - top) / (r * 0.25)
        if ex * ex + ey * ey < 1.0:
            col = shade(0.0, 0.97, 0.24, (0.80, 0.80, 0.82), spec=0.3)
        # ball
        bx, by, br = ball
        dx, dy = (x - bx) / br, (y - by) / br
        rr = dx * dx + dy * dy
        if rr < 1.0:
            nz = math.sqrt(1.0 - rr)
            col = shade(dx, -dy, nz, (0.86, 0.30, 0.20), spec=0.35, shin=40)
        # edge anti-aliasing is left to the downscale below
        noise = (random.random() - 0.5) * 0.02
        px += bytes(max(0, min(255, int(255 * (c + noise)))) for c in col)

ppm = b"P6 %d %d 255\n" % (W, H) + bytes(px)
out = sys.argv[1] if len(sys.argv) > 1 else "demo-photo.png"
subprocess.run(["convert", "ppm:-", "-strip", "-define", "png:exclude-chunks=date,time", out], input=ppm, check=True)
