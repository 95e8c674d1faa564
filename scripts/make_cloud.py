#!/usr/bin/env python3
"""Writes config/clouds/bin_clutter.pcd: use case B (sec. VI-B) as a depth camera sees it.

A tall open bin (inner 0.40 x 0.30 m, walls 0.35 m high) on a table, with clutter inside
(boxes, cylinders and spheres; the target sphere r = 0.04 m), seen from a camera 1.0 m
above the bin looking straight down. Every pixel of a 256 x 192 image is ray-cast
against the scene, giving an organised cloud (WIDTH 256, HEIGHT 192) with NaN where a
ray misses the table, plus 1 mm of seeded Gaussian range noise. Points are in the bin
(robot base) frame: z up, the bin floor's centre at (0, 0, 0.02). Fields x y z rgb as
PCL writes them (DATA binary, little endian, rgb packed in a float).

Deterministic: python3 standard library only, fixed seed. Run from the repository root:
    python3 scripts/make_cloud.py [output.pcd]
"""
import math
import random
import struct
import sys

WIDTH, HEIGHT = 256, 192
CAMERA = (0.0, 0.0, 1.0)
HALF_VIEW = 0.70  # m at z = 0 along x (y scales with the aspect ratio)
SEED = 20240601

# Axis-aligned boxes (min, max, rgb): table top, bin floor and walls, clutter.
BOXES = [
    ((-0.60, -0.45, -0.02), (0.60, 0.45, 0.00), (150, 120, 90)),    # table
    ((-0.22, -0.17, 0.00), (0.22, 0.17, 0.02), (40, 90, 160)),      # bin floor
    ((-0.22, -0.17, 0.02), (-0.20, 0.17, 0.37), (40, 90, 160)),     # wall -x
    ((0.20, -0.17, 0.02), (0.22, 0.17, 0.37), (40, 90, 160)),       # wall +x
    ((-0.20, -0.17, 0.02), (0.20, -0.15, 0.37), (40, 90, 160)),     # wall -y
    ((-0.20, 0.15, 0.02), (0.20, 0.17, 0.37), (40, 90, 160)),       # wall +y
    ((-0.18, -0.13, 0.02), (-0.06, -0.02, 0.10), (200, 60, 40)),    # clutter boxes
    ((0.05, 0.03, 0.02), (0.17, 0.13, 0.14), (220, 200, 40)),
    ((-0.15, 0.05, 0.02), (-0.08, 0.13, 0.22), (90, 180, 70)),      # a tall box
]
# Vertical cylinders (centre x, y, z0, z1, radius, rgb).
CYLINDERS = [
    (0.10, -0.08, 0.02, 0.16, 0.035, (120, 120, 120)),
    (-0.02, 0.10, 0.02, 0.09, 0.05, (180, 90, 160)),
]
# Spheres (centre, radius, rgb); the first is the target of the pick.
SPHERES = [
    ((0.00, -0.05, 0.06), 0.04, (240, 240, 240)),
    ((-0.12, -0.07, 0.13), 0.03, (60, 200, 200)),
    ((0.12, 0.08, 0.17), 0.025, (250, 140, 0)),
]


def hit_box(o, d, lo, hi):
    t0, t1 = 0.0, math.inf
    for i in range(3):
        if abs(d[i]) < 1e-15:
            if o[i] < lo[i] or o[i] > hi[i]:
                return None
            continue
        a, b = (lo[i] - o[i]) / d[i], (hi[i] - o[i]) / d[i]
        if a > b:
            a, b = b, a
        t0, t1 = max(t0, a), min(t1, b)
        if t0 > t1:
            return None
    return t0


def hit_sphere(o, d, c, r):
    oc = [o[i] - c[i] for i in range(3)]
    b = sum(oc[i] * d[i] for i in range(3))
    cc = sum(x * x for x in oc) - r * r
    disc = b * b - cc
    if disc < 0:
        return None
    t = -b - math.sqrt(disc)
    return t if t > 0 else None


def hit_cylinder(o, d, cx, cy, z0, z1, r):
    best = None
    ox, oy = o[0] - cx, o[1] - cy
    a = d[0] * d[0] + d[1] * d[1]
    if a > 1e-15:
        b = ox * d[0] + oy * d[1]
        c = ox * ox + oy * oy - r * r
        disc = b * b - a * c
        if disc >= 0:
            t = (-b - math.sqrt(disc)) / a
            z = o[2] + t * d[2]
            if t > 0 and z0 <= z <= z1:
                best = t
    if abs(d[2]) > 1e-15:
        t = (z1 - o[2]) / d[2]  # top cap
        x, y = ox + t * d[0], oy + t * d[1]
        if t > 0 and x * x + y * y <= r * r and (best is None or t < best):
            best = t
    return best


def cast(o, d):
    best, rgb = math.inf, None
    for lo, hi, col in BOXES:
        t = hit_box(o, d, lo, hi)
        if t is not None and t < best:
            best, rgb = t, col
    for cx, cy, z0, z1, r, col in CYLINDERS:
        t = hit_cylinder(o, d, cx, cy, z0, z1, r)
        if t is not None and t < best:
            best, rgb = t, col
    for c, r, col in SPHERES:
        t = hit_sphere(o, d, c, r)
        if t is not None and t < best:
            best, rgb = t, col
    return (best, rgb) if rgb is not None else (None, None)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "config/clouds/bin_clutter.pcd"
    rng = random.Random(SEED)
    half_y = HALF_VIEW * HEIGHT / WIDTH
    records = []
    valid = 0
    for v in range(HEIGHT):
        for u in range(WIDTH):
            px = -HALF_VIEW + (u + 0.5) * 2 * HALF_VIEW / WIDTH
            py = half_y - (v + 0.5) * 2 * half_y / HEIGHT
            d = (px - CAMERA[0], py - CAMERA[1], -CAMERA[2])
            n = math.sqrt(sum(x * x for x in d))
            d = tuple(x / n for x in d)
            t, rgb = cast(CAMERA, d)
            noise = rng.gauss(0.0, 0.001)
            if t is None:
                records.append(struct.pack("<fffI", math.nan, math.nan, math.nan, 0))
                continue
            t += noise
            p = [CAMERA[i] + t * d[i] for i in range(3)]
            packed = (rgb[0] << 16) | (rgb[1] << 8) | rgb[2]
            records.append(struct.pack("<fffI", p[0], p[1], p[2], packed))
            valid += 1
    header = (
        "# .PCD v0.7 - Point Cloud Data file format\n"
        "# bin_clutter: generated by scripts/make_cloud.py (seed %d), %d valid points\n"
        "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
        "WIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary\n"
        % (SEED, valid, WIDTH, HEIGHT, WIDTH * HEIGHT)
    )
    with open(out, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(b"".join(records))
    print("%s: %d x %d, %d valid, %d NaN" % (out, WIDTH, HEIGHT, valid, WIDTH * HEIGHT - valid))


if __name__ == "__main__":
    main()
