#!/usr/bin/env python3
"""Writes a twisted prism tower as OFF: the bundled default input of intact.

Each storey is an n-gon prism whose top is turned by TWIST degrees, with
every side quad split along its reflex diagonal, as in Schönhardt's prism.
Such storeys cannot be tetrahedralized with their own vertices alone, so
the Delaunay tetrahedralization misses boundary edges and faces, Steiner
points must be inserted, and they must all be suppressed again: a small,
exact, reproducible exercise of every step of the paper's Algorithm 1.

usage: twisted_tower.py [SIDES] [STOREYS] [TWIST_DEGREES] > tower.off
"""
import math
import sys


def tower(sides, storeys, twist):
    points = []
    for level in range(storeys + 1):
        for i in range(sides):
            a = 2 * math.pi * i / sides + math.radians(twist) * level
            points.append((math.cos(a), math.sin(a), 0.6 * level))
    bottom = len(points)
    points.append((0.0, 0.0, 0.0))
    top = len(points)
    points.append((0.0, 0.0, 0.6 * storeys))
    ring = lambda level, i: level * sides + i % sides
    triangles = []
    for i in range(sides):
        triangles.append((bottom, ring(0, i + 1), ring(0, i)))
        triangles.append((top, ring(storeys, i), ring(storeys, i + 1)))
        for level in range(storeys):
            a, b = ring(level, i), ring(level, i + 1)
            c, d = ring(level + 1, i + 1), ring(level + 1, i)
            # The reflex diagonal a-c of the twisted quad (a, b, c, d).
            triangles.append((a, b, c))
            triangles.append((a, c, d))
    return points, triangles


def main():
    sides = int(sys.argv[1]) if len(sys.argv) > 1 else 8
    storeys = int(sys.argv[2]) if len(sys.argv) > 2 else 12
    twist = float(sys.argv[3]) if len(sys.argv) > 3 else 20.0
    points, triangles = tower(sides, storeys, twist)
    out = sys.stdout
    out.write("OFF\n# twisted prism tower: %d sides, %d storeys, %g degrees per storey\n" % (sides, storeys, twist))
    out.write("%d %d 0\n" % (len(points), len(triangles)))
    for p in points:
        out.write("%.17g %.17g %.17g\n" % p)
    for t in triangles:
        out.write("3 %d %d %d\n" % t)


if __name__ == "__main__":
    main()
