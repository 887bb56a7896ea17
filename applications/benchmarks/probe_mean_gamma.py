#!/usr/bin/env python3
"""Probes for the mean gamma-quality that a small mesh could reach (issue 6).

intact's optimisation raises the worst dihedral angle first and never lowers
it; on two tiny CAD models (hole.off, middle_box.obj) its mean gamma stays
below TetGen's.  These probes measure whether a mesh with both a worst angle
at least some floor and a higher mean gamma is within reach, so that the
trade-off is a measured fact and not a guess (doc/quality.md).

  flips MESH.msh FLOOR [--max-states N]
      Every triangulation reachable from MESH (Gmsh 4.1 as intact-mesh
      writes it) by 2-3 and 3-2 flips whose new tets all have a smallest
      dihedral angle of at least FLOOR degrees, breadth first: the number
      found, whether the search ran out, and the best mean gamma among them.
  cone SURFACE X,Y,Z
      The tets joining point X,Y,Z to every triangle of SURFACE (.off or
      .obj), if all have one orientation: their number, mean gamma and worst
      dihedral angle.
  ilp MESH.msh FLOOR [X,Y,Z ...]
      The best mean gamma over *every* triangulation of MESH's domain whose
      tets all have a smallest dihedral angle of at least FLOOR degrees and
      whose vertices are MESH's nodes and the extra points given (each may
      be used or not), solved exactly as a 0-1 programme with GLPK: "none"
      if no such triangulation exists.  A single-region mesh: its boundary
      is the faces with one tet.  "extra points used" lists them by their
      place in the list, from 0.  The number of candidate tets grows as
      n^4, so this is for meshes of a few dozen points.

Floating-point geometry with a relative volume tolerance: an analysis aid,
not part of intact, whose combinatorial decisions rest on exact predicates.
"""
import ctypes
import itertools
import math
import sys


def sub(a, b):
    return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def volume(p):
    return dot(sub(p[1], p[0]), cross(sub(p[2], p[0]), sub(p[3], p[0]))) / 6


def gamma(p):
    s = sum(dot(sub(p[i], p[j]), sub(p[i], p[j])) for i, j in itertools.combinations(range(4), 2))
    return 72 * math.sqrt(3) * abs(volume(p)) / s ** 1.5


def min_dihedral(p):
    worst = 180.0
    for i, j in itertools.combinations(range(4), 2):
        k, l = [x for x in range(4) if x not in (i, j)]
        e = sub(p[j], p[i])
        n1, n2 = cross(e, sub(p[k], p[i])), cross(e, sub(p[l], p[i]))
        c = dot(n1, n2) / math.sqrt(dot(n1, n1) * dot(n2, n2))
        worst = min(worst, math.degrees(math.acos(max(-1.0, min(1.0, c)))))
    return worst


def read_msh(path):
    """Nodes and tets of a Gmsh 4.1 ASCII file."""
    lines = open(path).read().split("\n")
    nodes, tets, i = {}, [], 0
    while i < len(lines):
        if lines[i] == "$Nodes":
            blocks = int(lines[i + 1].split()[0])
            i += 2
            for _ in range(blocks):
                n = int(lines[i].split()[3])
                ids = [int(lines[i + 1 + k]) for k in range(n)]
                for k in range(n):
                    nodes[ids[k]] = tuple(map(float, lines[i + 1 + n + k].split()))
                i += 1 + 2 * n
            continue
        if lines[i] == "$Elements":
            blocks = int(lines[i + 1].split()[0])
            i += 2
            for _ in range(blocks):
                _, _, kind, n = map(int, lines[i].split())
                if kind == 4:
                    tets += [tuple(map(int, lines[i + 1 + k].split()[1:5])) for k in range(n)]
                i += 1 + n
            continue
        i += 1
    return nodes, tets


def read_surface(path):
    """Points and triangles (polygons fanned) of an OFF or OBJ file."""
    points, triangles = [], []
    if path.endswith(".obj"):
        for line in open(path):
            f = line.split()
            if f and f[0] == "v":
                points.append(tuple(map(float, f[1:4])))
            elif f and f[0] == "f":
                v = [int(x.split("/")[0]) - 1 for x in f[1:]]
                triangles += [(v[0], v[k], v[k + 1]) for k in range(1, len(v) - 1)]
        return points, triangles
    words = open(path).read().split()
    nv, nf = int(words[1]), int(words[2])
    points = [tuple(map(float, words[4 + 3 * i:7 + 3 * i])) for i in range(nv)]
    at = 4 + 3 * nv
    for _ in range(nf):
        n = int(words[at])
        v = list(map(int, words[at + 1:at + 1 + n]))
        triangles += [(v[0], v[k], v[k + 1]) for k in range(1, n - 1)]
        at += 1 + n
    return points, triangles


def probe_flips(path, floor, max_states):
    nodes, tets = read_msh(path)
    memo = {}

    def measure(t):
        if t not in memo:
            p = [nodes[x] for x in t]
            v = abs(volume(p))
            memo[t] = None if v <= 1e-12 * max(1.0, max(abs(c) for q in p for c in q)) ** 3 else (
                gamma(p), min_dihedral(p), v)
        return memo[t]

    def replace(mesh, old, new):
        q = [measure(t) for t in new]
        if any(x is None for x in q) or min(x[1] for x in q) < floor:
            return None
        before = sum(measure(t)[2] for t in old)
        if abs(sum(x[2] for x in q) - before) > 1e-9 * before:
            return None  # the new tets do not fill the old ones' union
        return (mesh - set(old)) | set(new)

    def neighbours(mesh):
        faces, edges = {}, {}
        for t in mesh:
            for f in itertools.combinations(t, 3):
                faces.setdefault(f, []).append(t)
            for e in itertools.combinations(t, 2):
                edges.setdefault(e, []).append(t)
        for f, around in faces.items():
            if len(around) == 2:
                d = [x for x in around[0] if x not in f][0]
                e = [x for x in around[1] if x not in f][0]
                new = [tuple(sorted((d, e) + pair)) for pair in itertools.combinations(f, 2)]
                m = replace(mesh, around, new)
                if m:
                    yield m
        for e, around in edges.items():
            ring = sorted(set(x for t in around for x in t) - set(e))
            inner = sum(1 for f, a in faces.items() if set(e) <= set(f) and len(a) == 2)
            if len(around) == 3 and len(ring) == 3 and inner == 3:
                m = replace(mesh, around, [tuple(sorted(ring + [e[0]])), tuple(sorted(ring + [e[1]]))])
                if m:
                    yield m

    start = frozenset(tuple(sorted(t)) for t in tets)
    seen, todo, best = {start}, [start], None
    while todo and len(seen) < max_states:
        mesh = todo.pop(0)
        mean = sum(measure(t)[0] for t in mesh) / len(mesh)
        if best is None or mean > best[0]:
            best = (mean, min(measure(t)[1] for t in mesh), len(mesh))
        for m in neighbours(mesh):
            if m not in seen:
                seen.add(m)
                todo.append(m)
    print("triangulations %d, search %s" % (len(seen), "complete" if not todo else "cut at --max-states"))
    print("start: %d tets, mean gamma %.5f" % (len(start), sum(measure(t)[0] for t in start) / len(start)))
    print("best: %d tets, mean gamma %.5f, worst dihedral %.4f" % (best[2], best[0], best[1]))


def probe_cone(path, apex):
    points, triangles = read_surface(path)
    tets = [[points[a], points[b], points[c], apex] for a, b, c in triangles]
    signs = set(volume(p) > 0 for p in tets)
    if len(signs) != 1 or any(volume(p) == 0 for p in tets):
        print("the point does not see every triangle from inside")
        return
    q = [gamma(p) for p in tets]
    print("cone: %d tets, mean gamma %.5f, worst dihedral %.4f" % (len(tets), sum(q) / len(q),
                                                                 min(min_dihedral(p) for p in tets)))


class Glpk:
    """The few GLPK calls a 0-1 programme with equality rows needs, via ctypes."""

    def __init__(self):
        self.lib = ctypes.CDLL("libglpk.so.40")
        self.lib.glp_create_prob.restype = ctypes.c_void_p
        self.lib.glp_mip_col_val.restype = ctypes.c_double
        self.lib.glp_term_out(0)

    def maximise(self, n_rows, rhs, columns, weights):
        """max sum w_j x_j, x binary, sum_j a_ij x_j = rhs_i; columns[j] = [(i, a_ij)] (0-based).

        Returns the chosen columns, or None if the programme is infeasible."""
        lib, d = self.lib, ctypes.c_double
        prob = ctypes.c_void_p(lib.glp_create_prob())
        lib.glp_set_obj_dir(prob, 2)  # GLP_MAX
        lib.glp_add_rows(prob, n_rows)
        for i in range(n_rows):
            lib.glp_set_row_bnds(prob, i + 1, 5, d(rhs[i]), d(rhs[i]))  # GLP_FX
        lib.glp_add_cols(prob, len(columns))
        ia, ja, ar = [0], [0], [0.0]
        for j, column in enumerate(columns):
            lib.glp_set_col_kind(prob, j + 1, 3)  # GLP_BV
            lib.glp_set_obj_coef(prob, j + 1, d(weights[j]))
            for i, a in column:
                ia.append(i + 1), ja.append(j + 1), ar.append(float(a))
        n = len(ia) - 1
        lib.glp_load_matrix(prob, n, (ctypes.c_int * (n + 1))(*ia), (ctypes.c_int * (n + 1))(*ja),
                            (ctypes.c_double * (n + 1))(*ar))
        # The parameter structs are opaque here: a generous buffer, defaults, and msg_lev (the first
        # int) set to GLP_MSG_OFF. Without presolve, glp_intopt needs the LP relaxation solved first.
        try:
            for init, solve in (("glp_init_smcp", "glp_simplex"), ("glp_init_iocp", "glp_intopt")):
                parm = ctypes.create_string_buffer(4096)
                getattr(lib, init)(parm)
                ctypes.cast(parm, ctypes.POINTER(ctypes.c_int))[0] = 0
                if getattr(lib, solve)(prob, parm) != 0:
                    raise RuntimeError("GLPK: %s failed" % solve)
                if solve == "glp_simplex" and lib.glp_get_status(prob) == 4:  # GLP_NOFEAS
                    return None
            status = lib.glp_mip_status(prob)
            if status == 4:
                return None
            if status != 5:  # GLP_OPT: only a proven optimum answers the question
                raise RuntimeError("GLPK: no proven optimum (status %d)" % status)
            return [j for j in range(len(columns)) if lib.glp_mip_col_val(prob, j + 1) > 0.5]
        finally:
            lib.glp_delete_prob(prob)


def sides(points, tet):
    """Each triangle of tet (sorted ids) with the side of it that the fourth vertex is on, +-1."""
    for f in itertools.combinations(sorted(tet), 3):
        d = [v for v in tet if v not in f][0]
        yield f, 1 if volume([points[f[0]], points[f[1]], points[f[2]], points[d]]) > 0 else -1


def probe_ilp(path, floor, extra):
    """Every triangulation is a 0-1 choice of positively oriented candidate tets whose oriented faces
    cancel inside and add up to the boundary: sum over the tets on one side of each triangle minus
    those on the other equals 0, or +-1 on a boundary triangle. Such a chain covers every point of the
    domain exactly once, since all its tets are positive, and every face of a chosen tet is matched on
    its other side by a tet with the same face, so the choice is a face-to-face triangulation. The mean
    gamma, a ratio, is maximised by Dinkelbach's iteration: max sum (gamma - mean) x, until the mean
    stops rising."""
    nodes, tets = read_msh(path)
    ids = sorted(nodes)
    points = [nodes[i] for i in ids] + extra
    index = {v: k for k, v in enumerate(ids)}
    side = {}
    for t in tets:
        for f, s in sides(points, [index[v] for v in t]):
            side[f] = None if f in side else s
    boundary = {f: s for f, s in side.items() if s is not None}
    domain = sum(abs(volume([points[index[v]] for v in t])) for t in tets)
    scale = max(abs(c) for q in points for c in q) ** 3
    candidates, rows = [], {}
    for c in itertools.combinations(range(len(points)), 4):
        p = [points[i] for i in c]
        v = abs(volume(p))
        if v <= 1e-12 * scale:
            continue
        angle = min_dihedral(p)
        if angle < floor:
            continue
        column = [(rows.setdefault(f, len(rows)), s) for f, s in sides(points, c)]
        candidates.append((c, column, gamma(p), angle, v))
    if any(f not in rows for f in boundary):
        print("none: a boundary triangle is in no candidate tet (%d candidates)" % len(candidates))
        return
    rhs = [0] * len(rows)
    for f, s in boundary.items():
        rhs[rows[f]] = s
    # The start mesh is a lower bound when it keeps the floor: starting there, the first programme
    # already prices out most tets, and Dinkelbach needs fewer rounds.
    start = [[points[index[v]] for v in t] for t in tets]
    start_mean = sum(gamma(p) for p in start) / len(start)
    glpk, best = Glpk(), None
    mean = start_mean if min(min_dihedral(p) for p in start) >= floor else 0.0
    while True:
        chosen = glpk.maximise(len(rows), rhs, [c[1] for c in candidates], [c[2] - mean for c in candidates])
        if chosen is None:
            print("none: no triangulation at this floor (%d candidates)" % len(candidates))
            return
        new_mean = sum(candidates[j][2] for j in chosen) / len(chosen)
        if best is not None and new_mean <= mean + 1e-12:
            break
        best, mean = chosen, new_mean
    used = sorted(set(v for j in best for v in candidates[j][0]))
    print("candidates %d, start: %d tets, mean gamma %.5f" % (len(candidates), len(tets), start_mean))
    print("best: %d tets, mean gamma %.5f, worst dihedral %.4f, volume %.9g of %.9g, extra points used %s" % (
        len(best), mean, min(candidates[j][3] for j in best), sum(candidates[j][4] for j in best), domain,
        [v - len(ids) for v in used if v >= len(ids)]))


def main(args):
    if len(args) >= 3 and args[0] == "flips":
        max_states = int(args[args.index("--max-states") + 1]) if "--max-states" in args else 100000
        probe_flips(args[1], float(args[2]), max_states)
    elif len(args) == 3 and args[0] == "cone":
        probe_cone(args[1], tuple(map(float, args[2].split(","))))
    elif len(args) >= 3 and args[0] == "ilp":
        probe_ilp(args[1], float(args[2]), [tuple(map(float, a.split(","))) for a in args[3:]])
    else:
        print(__doc__.split("\n\n")[2], file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
