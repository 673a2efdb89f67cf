#!/usr/bin/env python3
"""Writes obstacle.stl: the box obstacle of SPHERIC benchmark test 2 (Kleefsman et al. 2005),
from (0.6635, 0.2955, 0) to (0.8245, 0.6985, 0.161) m, as a closed binary STL with outward
normals (12 triangles). Run from this folder: python3 makeObstacle.py"""
import struct

lo = (0.6635, 0.2955, 0.0)
hi = (0.8245, 0.6985, 0.161)


def corner(i, j, k):
    return (hi[0] if i else lo[0], hi[1] if j else lo[1], hi[2] if k else lo[2])


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


# Each face as four corners counter-clockwise seen from outside.
faces = [
    [corner(0, 0, 0), corner(0, 1, 0), corner(1, 1, 0), corner(1, 0, 0)],  # bottom (-z)
    [corner(0, 0, 1), corner(1, 0, 1), corner(1, 1, 1), corner(0, 1, 1)],  # top (+z)
    [corner(0, 0, 0), corner(1, 0, 0), corner(1, 0, 1), corner(0, 0, 1)],  # front (-y)
    [corner(0, 1, 0), corner(0, 1, 1), corner(1, 1, 1), corner(1, 1, 0)],  # back (+y)
    [corner(0, 0, 0), corner(0, 0, 1), corner(0, 1, 1), corner(0, 1, 0)],  # left (-x)
    [corner(1, 0, 0), corner(1, 1, 0), corner(1, 1, 1), corner(1, 0, 1)],  # right (+x)
]
triangles = []
for a, b, c, d in faces:
    triangles += [(a, b, c), (a, c, d)]

with open("obstacle.stl", "wb") as f:
    f.write(b"SPHERIC test 2 obstacle, sphSuite".ljust(80, b" "))
    f.write(struct.pack("<I", len(triangles)))
    for t in triangles:
        n = cross(sub(t[1], t[0]), sub(t[2], t[0]))
        length = sum(x * x for x in n) ** 0.5
        f.write(struct.pack("<3f", *(x / length for x in n)))
        for p in t:
            f.write(struct.pack("<3f", *p))
        f.write(struct.pack("<H", 0))
