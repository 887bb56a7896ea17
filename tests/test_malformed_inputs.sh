#!/bin/bash
# The catalogue of malformed inputs (issue 5): each is generated here, and
# for each intact-mesh must exit 2 (1 for a file it cannot open), say what
# is wrong with the element or line involved, and leave no output file.
# usage: test_malformed_inputs.sh INTACT_MESH WORK_DIR DATA_DIR INTACT_CHECK
set -u
mesh=$1 work=$2 data=$3 checker=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0 n=0
check() { # check CODE PATTERN FILE
  local code=$1 pattern=$2 file=$3
  n=$((n + 1))
  "$mesh" "$file" -o "out_$n.msh" > out.txt 2> err.txt; local rc=$?
  if [ $rc -ne "$code" ]; then echo "FAIL [$file]: exited $rc, expected $code"; cat err.txt; fail=1; fi
  if ! grep -q -- "$pattern" err.txt; then echo "FAIL [$file]: did not say '$pattern'"; cat err.txt; fail=1; fi
  if ls "out_$n.msh"* > /dev/null 2>&1; then echo "FAIL [$file]: an output was left behind"; fail=1; fi
}
tet='0 0 0\n1 0 0\n0 1 0\n0 0 1\n'
faces='3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'

# OFF: header, counts, numbers, indices.
: > empty.off;                                              check 2 "not an OFF file\|ends before" empty.off
printf "OFX\n4 4 0\n$tet$faces" > keyword.off;               check 2 "not an OFF file" keyword.off
printf "OFF\n\n" > no_counts.off;                            check 2 "counts" no_counts.off
printf "OFF\n-4 4 0\n$tet$faces" > negative_count.off;       check 2 "negative count" negative_count.off
printf "OFF\n1000000000 4 0\n$tet$faces" > huge_count.off;   check 2 "ends before vertex 8 of 1000000000" huge_count.off
printf "OFF\n4 4 0\n0 0 0\n1 0 0\n0 nan 0\n0 0 1\n$faces" > nan.off;  check 2 "non-finite" nan.off
printf "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 inf\n$faces" > inf.off;  check 2 "non-finite" inf.off
printf "OFF\n4 4 0\n0 0 0\n1 zero 0\n0 1 0\n0 0 1\n$faces" > word.off;   check 2 "vertex 1: expected three numbers" word.off
printf "OFF\n4 4 0\n${tet}3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 9\n" > range.off;   check 2 "names vertex 9" range.off
printf "OFF\n4 4 0\n${tet}3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 -1\n" > minus.off;  check 2 "names vertex -1" minus.off
printf "OFF\n4 4 0\n${tet}3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 1 3\n" > corner.off;  check 2 "repeats a corner" corner.off
printf "OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n0 0 1\n$faces" > collinear.off;     check 2 "collinear corners" collinear.off
printf "OFF\n4 5 0\n$tet${faces}3 3 2 1\n" > duplicate.off;  check 2 "repeats triangle 3" duplicate.off
printf "OFF\n4 3 0\n${tet}3 0 2 1\n3 0 1 3\n3 0 3 2\n" > open.off;          check 2 "open boundary: edge 1-2" open.off
printf "OFF\n8 8 0\n${tet}.25 .25 .25\n1.25 .25 .25\n.25 1.25 .25\n.25 .25 1.25\n${faces}3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n" > crossing.off
check 2 "self-intersection: triangle.*cross each other near (" crossing.off
# Two spheres that cross, from the corpus: intact-mesh tests for crossings
# on a second thread while the recovery runs, and must still refuse.
check 2 "self-intersection: triangle" "$data/cgal/spheres_intersecting.off"
# Found by the fuzzer: the contact point of near-coplanar crossing triangles.
check 2 "self-intersection: triangle.*cross each other near (" "$data/regression/bug-contact-point-1.off"
printf "OFF\n7 8 0\n${tet}0 0 -1\n0 -1 0\n-1 0 0\n${faces}3 0 5 6\n3 0 4 5\n3 0 6 4\n3 4 6 5\n" > bowtie.off
check 2 "non-manifold vertex 0" bowtie.off
printf "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n0 0 1\n4 0 1 2 3\n3 0 1 4\n" > warped.off
check 2 "facet 0" warped.off
printf "OFF\n4 4 0\n${tet}3 0 2 1\n3 0 1 3\n" > short_faces.off;          check 2 "facet 2 of 4" short_faces.off

# OBJ.
printf "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 5\n" > range.obj;  check 2 "5" range.obj
printf "v 0 0 0\nv 1 x 0\n" > word.obj;                      check 2 "word.obj:2: vertex 2" word.obj

# STL, ASCII and binary.
printf "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n" > cut.stl;    check 2 "cut.stl" cut.stl
python3 - << 'PY'
import struct
def stl(name, announced, written, bad=None):
    with open(name, "wb") as f:
        f.write(b"binary".ljust(80, b" ") + struct.pack("<I", announced))
        corners = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
        for k, t in enumerate([(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)][:written]):
            p = [c for i in t for c in corners[i]]
            if bad is not None and k == 1:
                p[4] = bad
            f.write(struct.pack("<12fH", 0, 0, 0, *p, 0))
stl("truncated.stl", 4, 3)
stl("huge.stl", 4000000000, 4)
stl("nan.stl", 4, 4, float("nan"))
def ply(name, header, body):
    with open(name, "wb") as f:
        f.write(header.encode() + body)
head = "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
verts = b"".join(struct.pack("<3f", *c) for c in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)])
faces = b"".join(struct.pack("<B3i", 3, *t) for t in [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)])
ply("truncated.ply", head, verts + faces[:-5])
ply("range.ply", head, verts + faces[:-4] + struct.pack("<i", 12))
ply("no_end.ply", head.replace("end_header\n", ""), b"")
PY
check 2 "truncated" truncated.stl
check 2 "announces 4000000000 triangles" huge.stl
check 2 "non-finite" nan.stl
check 2 "face 3 of 4: the file ends inside it" truncated.ply
check 2 "names vertex 12 of 4" range.ply
check 2 "no end_header" no_end.ply

# TetGen .smesh.
printf "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n4 0\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 8\n0\n0\n" > range.smesh
check 2 "names node 8" range.smesh
printf "4 3 0 0\n0 0 0 0\n1 1 0 0\n" > cut.smesh;            check 2 "ends before" cut.smesh
printf "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n1 0\n1 1\n3 0 2 1\n1 0.2 0.2 0\n0\n" > holed.poly
check 2 "vertex 0 is outside the facet or inside one of its holes" holed.poly
printf "8 3 0 0\n0 0 0 0\n1 2 0 0\n2 2 2 0\n3 0 2 0\n4 1 1 0\n5 3 1 0\n6 3 3 0\n7 1 3 0\n1 0\n2 0\n4 0 1 2 3\n4 4 5 6 7\n0\n" > crossing.poly
check 2 "facet 0 of 1: edge 4-5 crosses another edge of the facet" crossing.poly
tet_smesh='4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n4 0\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n0\n'
printf "${tet_smesh}1\n0 0.1 0.1 0.1 0\n" > region_zero.smesh
check 2 "region 0: expected its region id, a whole number from 1" region_zero.smesh
printf "${tet_smesh}1\n0 0.2 0 0.2 5\n" > region_on_face.smesh
check 2 "region point 0 at (0.20000000000000001, 0, 0.20000000000000001) lies on input triangle 1" region_on_face.smesh
printf "${tet_smesh}2\n0 0.1 0.1 0.1 5\n1 2 2 2 6\n" > region_outside.smesh
check 2 "region point 1 at (2, 2, 2) lies outside the meshed domain" region_outside.smesh
printf "${tet_smesh}2\n0 0.1 0.1 0.1 5\n1 0.2 0.1 0.1 6\n" > region_twice.smesh
check 2 "gives id 6 to the region that region point 0 gave id 5" region_twice.smesh

# MEDIT .mesh.
printf "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n${tet//\\n/ 0\\n}Triangles\n1\n1 2 5 0\nEnd\n" > range.mesh
check 2 "names vertex 5, outside 1..4" range.mesh

# Gmsh .msh (read through the Gmsh SDK).
printf "this is no mesh\n" > garbage.msh;                   check 2 "not a Gmsh mesh file" garbage.msh
printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n$EndNodes\n$Elements\n1\n1 3 2 1 1 1 2 3 4\n$EndElements\n' > quads.msh
check 2 "intact needs triangles" quads.msh
printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 15 2 1 1 1\n$EndElements\n' > points_only.msh
check 2 "no surface triangles" points_only.msh

# Unknown format, missing file.
printf "whatever\n" > surface.xyz;                           check 2 "unknown surface format '.xyz'" surface.xyz
check 1 "cannot open" missing.off

echo "$n malformed inputs checked"
[ "$n" -ge 25 ] || { echo "FAIL: the catalogue has $n cases, fewer than 25"; fail=1; }
[ $fail -eq 0 ] && echo "all malformed inputs rejected cleanly"
exit $fail
