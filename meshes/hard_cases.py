#!/usr/bin/env python3
"""Generators of hard inputs for boundary recovery (issue 5), written as OFF.
(Chazelle's notched block is meshes/chazelle.geo: Gmsh makes its surface.)

  schonhardt_tiny   Schönhardt's prism twisted by 0.5 degrees: untetrahedralizable
                    without a Steiner point, and nearly degenerate.
  wedge             a prism whose cross-section has a 0.5 degree angle.
  needle            a triangular prism 1000 times longer than wide.
  stretched_sphere  an icosphere (642 vertices) stretched 1:50.
  thin_slab         a 1 x 1 x 0.001 box with its faces subdivided.
  fan_cylinder      an elliptic cylinder (10 x 1 x 3) whose caps are fans of 10
                    long thin triangles, as CAD exporters write flat faces: the
                    case for planar patches (recovery/recover_patch_by_cavity.h).
  fan_cylinders_nested  an elliptic fan cylinder (10 x 2 x 3, 16-gon caps)
                    around a smaller one (6 x 1 x 1): the outer caps' cavities
                    wrap the inner solid, and no single apex sees them (a known
                    failure until plane flips, session 8).
  structured_box    the unit cube, each face split 3 x 3: all 54 face diagonals
                    are missing from the Delaunay of its points.
  touching_parts    four cubes of a 2 x 2 x 2 checkerboard, faces split 3 x 3:
                    solids touching along edges, as in CAD assemblies.
  structured_plate  a 2 x 1 x 0.5 box, each face split 8 x 8: structured faces
                    of rectangles, not squares, and finer than structured_box.

Known failures would be written to OUTPUT_DIR/known_failures/ (intact must
refuse them honestly, exit code 3 and no output); there are none now.

usage: hard_cases.py OUTPUT_DIR   (writes OUTPUT_DIR/<name>.off for each)
"""
import math
import os
import sys


def write_off(path, points, faces):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        for p in points:
            f.write("%.17g %.17g %.17g\n" % tuple(p))
        for t in faces:
            f.write("%d %s\n" % (len(t), " ".join(map(str, t))))


def prism(bottom, top):
    """Triangular prism, each side quad split along a reflex-making diagonal."""
    faces = [(0, 2, 1), (3, 4, 5)]
    for i in range(3):
        j = (i + 1) % 3
        faces += [(i, j, 3 + j), (i, 3 + j, 3 + i)]
    return bottom + top, faces


def schonhardt_tiny():
    twist = math.radians(0.5)
    bottom = [(math.cos(2 * math.pi * i / 3), math.sin(2 * math.pi * i / 3), 0) for i in range(3)]
    top = [(math.cos(2 * math.pi * i / 3 + twist), math.sin(2 * math.pi * i / 3 + twist), 1) for i in range(3)]
    return prism(bottom, top)


def needle():
    return prism([(0, 0, 0), (0.01, 0, 0), (0, 0.01, 0)], [(0, 0, 10), (0.01, 0, 10), (0, 0.01, 10)])


class Welder:
    """Points by value: points equal to 12 decimals get one index."""

    def __init__(self):
        self.points, self.index = [], {}

    def __call__(self, p):
        key = tuple(round(x, 12) for x in p)
        if key not in self.index:
            self.index[key] = len(self.points)
            self.points.append(p)
        return self.index[key]


def grid_box(size, n, offset=(0, 0, 0), vertex=None):
    """A box [offset, offset + size] with every face split into n x n squares, two triangles each,
    outward; its points are welded by vertex (a Welder, a new one if None) to those it holds."""
    vertex = vertex or Welder()
    faces = []

    for axis in range(3):
        for side in (0, 1):
            u, v = [a for a in range(3) if a != axis]
            for i in range(n):
                for j in range(n):
                    corner = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0.0] * 3
                        p[axis] = side * size[axis]
                        p[u] = (i + di) * size[u] / n
                        p[v] = (j + dj) * size[v] / n
                        corner.append(vertex([p[k] + offset[k] for k in range(3)]))
                    a, b, c, d = corner
                    flip = (axis % 2 == 1) != (side == 1)
                    faces += [(a, c, b), (a, d, c)] if flip else [(a, b, c), (a, c, d)]
    return vertex.points, faces


def wedge():
    """A prism over a triangle with a 0.5 degree angle: a small input angle along a whole edge."""
    a = math.radians(0.5)
    base = [(0, 0, 0), (1, 0, 0), (math.cos(a), math.sin(a), 0)]
    return prism(base, [(x, y, 1) for x, y, _ in base])


def icosphere(levels):
    t = (1 + 5 ** 0.5) / 2
    points = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
              (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11),
             (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    points = [tuple(c / math.sqrt(sum(x * x for x in p)) for c in p) for p in points]
    for _ in range(levels):
        middle, out = {}, []

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                p = [(points[a][k] + points[b][k]) / 2 for k in range(3)]
                r = math.sqrt(sum(x * x for x in p))
                middle[key] = len(points)
                points.append(tuple(x / r for x in p))
            return middle[key]

        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = out
    return points, faces


def stretched_sphere():
    points, faces = icosphere(3)
    return [(50 * x, y, z) for x, y, z in points], faces


def thin_slab():
    return grid_box((1.0, 1.0, 0.001), 6)


def elliptic_fan_cylinder(n, a, b, z0, z1, first=0):
    """Cylinder over an ellipse of n vertices; each cap a fan from vertex 0."""
    points = [(a * math.cos(2 * math.pi * k / n), b * math.sin(2 * math.pi * k / n), z)
              for z in (z0, z1) for k in range(n)]
    faces = []
    for k in range(1, n - 1):
        faces += [(0, k + 1, k), (n, n + k, n + k + 1)]
    for k in range(n):
        k1 = (k + 1) % n
        faces += [(k, k1, n + k1), (k, n + k1, n + k)]
    return points, [tuple(v + first for v in f) for f in faces]


def fan_cylinder():
    return elliptic_fan_cylinder(12, 10, 1, 0, 3)


def fan_cylinders_nested():
    outer_points, outer = elliptic_fan_cylinder(16, 10, 2, 0, 3)
    inner_points, inner = elliptic_fan_cylinder(12, 6, 1, 1, 2, len(outer_points))
    return outer_points + inner_points, outer + inner


def touching_parts():
    """The four black cells of a 2 x 2 x 2 board, each face split 3 x 3: parts of an
    assembly that touch along six edges and all meet at (1, 1, 1)."""
    vertex, faces = Welder(), []
    for offset in ((0, 0, 0), (1, 1, 0), (1, 0, 1), (0, 1, 1)):
        faces += grid_box((1, 1, 1), 3, offset, vertex)[1]
    return vertex.points, faces


def structured_box():
    """The unit cube, each face split 3 x 3 as a transfinite CAD mesh would be."""
    return grid_box((1, 1, 1), 3)


def structured_plate():
    """A 2 x 1 x 0.5 box, each face split 8 x 8: its squares are stretched into rectangles of up to 4:1."""
    return grid_box((2, 1, 0.5), 8)


def polygon_cap_cylinder(n):
    """A unit cylinder whose two caps are single n-gons, as CAD exports write them: every vertex of a
    cap cocircular, the caps triangulated by the reader."""
    points = [(math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n), z) for z in (0.0, 1.0) for k in range(n)]
    faces = [tuple(reversed(range(n))), tuple(range(n, 2 * n))]
    for k in range(n):
        k1 = (k + 1) % n
        faces += [(k, k1, n + k1), (k, n + k1, n + k)]
    return points, faces


CASES = {"schonhardt_tiny": schonhardt_tiny, "wedge": wedge, "needle": needle,
         "stretched_sphere": stretched_sphere, "thin_slab": thin_slab, "fan_cylinder": fan_cylinder,
         "fan_cylinders_nested": fan_cylinders_nested, "touching_parts": touching_parts,
         "structured_box": structured_box, "structured_plate": structured_plate,
         "cylinder_caps_1000": lambda: polygon_cap_cylinder(1000)}
# Inputs that intact cannot mesh yet, written to known_failures/ (none now:
# fan_cylinders_nested was one until plane flips, session 8).
KNOWN_FAILURES = {}


def main():
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(sys.argv) == 2 else 1
    os.makedirs(sys.argv[1], exist_ok=True)
    for name, make in CASES.items():
        points, faces = make()
        write_off(os.path.join(sys.argv[1], name + ".off"), points, faces)
    os.makedirs(os.path.join(sys.argv[1], "known_failures"), exist_ok=True)
    for name, make in KNOWN_FAILURES.items():
        points, faces = make()
        write_off(os.path.join(sys.argv[1], "known_failures", name + ".off"), points, faces)
    return 0


if __name__ == "__main__":
    sys.exit(main())
