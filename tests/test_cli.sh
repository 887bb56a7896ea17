#!/bin/bash
# intact-mesh from the outside: exit codes, messages, no output on error,
# an output that Gmsh reads back with the same number of tetrahedra.
# usage: test_cli.sh INTACT_MESH INTACT_CHECK MESHES_DIR CORPUS_DIR WORK_DIR
set -u
mesh=$1 check=$2 meshes=$3 corpus=$4 work=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
expect() { # expect CODE PATTERN -- command...
  local code=$1 pattern=$2; shift 3
  "$@" > out.txt 2> err.txt; local rc=$?
  if [ $rc -ne "$code" ]; then echo "FAIL: '$*' exited $rc, expected $code"; cat err.txt; fail=1; fi
  if ! grep -q -- "$pattern" err.txt out.txt; then echo "FAIL: '$*' did not say '$pattern'"; cat err.txt; fail=1; fi
}
no_file() { if ls "$1"* > /dev/null 2>&1; then echo "FAIL: $1 (or a part of it) was left behind"; fail=1; fi; }

expect 0 "boundary recovered" -- "$mesh" "$meshes/twisted_tower.off" -o tower.msh --stats tower.json
[ -s tower.msh ] || { echo "FAIL: no tower.msh"; fail=1; }
grep -q '"boundary_steiner_points_remaining": 0' tower.json || { echo "FAIL: report"; fail=1; }
# Refinement: the boundary still passes the independent check, the report
# carries the quality figures, the plot is drawn.
expect 0 "refinement" -- "$mesh" "$meshes/twisted_tower.off" -o refined.msh --refine --quality 1.4 --size 0.5 \
  --stats refined.json --plot refined.svg
expect 0 "valid" -- "$check" "$meshes/twisted_tower.off" refined.msh --json refined_check.json
for key in gamma_min gamma_avg edge_ratio_min edge_ratio_avg radius_ratio_min radius_ratio_avg dihedral_min \
           dihedral_min_avg sharp_angle_histogram; do
  grep -q "\"$key\"" refined.json || { echo "FAIL: --stats lacks $key"; fail=1; }
done
grep -q '"refinement_points": [1-9]' refined.json || { echo "FAIL: no refinement points reported"; fail=1; }
grep -q '<svg' refined.svg || { echo "FAIL: no plot"; fail=1; }
# The same plot as PNG: a well-formed file (chunk CRCs, the zlib stream of
# 420 rows of 760 RGB pixels) with the bars' colour in it.
expect 0 "boundary recovered" -- "$mesh" "$meshes/twisted_tower.off" -o refined.msh --refine --plot refined.png
/usr/bin/python3 - refined.png <<'PY' || { echo "FAIL: refined.png is not a valid PNG plot"; fail=1; }
import struct, sys, zlib
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n"
at, chunks = 8, {}
while at < len(data):
    n, = struct.unpack(">I", data[at:at + 4]); kind = data[at + 4:at + 8]; body = data[at + 8:at + 8 + n]
    crc, = struct.unpack(">I", data[at + 8 + n:at + 12 + n])
    assert zlib.crc32(kind + body) == crc, kind
    chunks.setdefault(kind, b""); chunks[kind] += body; at += 12 + n
w, h, depth, colour = struct.unpack(">IIBB", chunks[b"IHDR"][:10])
assert (w, h, depth, colour) == (760, 420, 8, 2)
raw = zlib.decompress(chunks[b"IDAT"])
assert len(raw) == h * (1 + 3 * w)
assert bytes([0x3b, 0x75, 0xaf]) in raw and b"\x00\x00\x00" in raw
PY
# --min-dihedral: slivers below the angle are refined too, so a larger angle
# inserts more points; the optimisation reports its steps' times.
points() { sed -n 's/.*"refinement_points": \([0-9]*\).*/\1/p' "$1"; }
for angle in 0 20; do
  expect 0 "refinement" -- "$mesh" "$meshes/twisted_tower.off" -o sliver$angle.msh --refine --quality 1.4 --size 0.5 \
    --min-dihedral $angle --stats sliver$angle.json
done
[ "$(points sliver20.json)" -gt "$(points sliver0.json)" ] ||
  { echo "FAIL: --min-dihedral 20 inserted $(points sliver20.json) points, 0 inserted $(points sliver0.json)"; fail=1; }
for step in flips insertion smoothing collapse polish; do
  grep -q "\"optimization: $step\": [0-9]" sliver20.json || { echo "FAIL: no time for the optimisation's $step"; fail=1; }
done
expect 1 "from 0 to below 60" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --refine --min-dihedral 75
# --extra-rounds 0: the four regular rounds at most, as --stats counts them.
expect 0 "refinement" -- "$mesh" "$meshes/twisted_tower.off" -o plain.msh --refine --quality 1.4 --extra-rounds 0 \
  --stats plain.json
rounds=$(sed -n 's/.*"optimization_rounds": \([0-9]*\).*/\1/p' plain.json)
[ -n "$rounds" ] && [ "$rounds" -le 4 ] || { echo "FAIL: --extra-rounds 0 ran '$rounds' rounds"; fail=1; }
# --raise-worst on: the runs at a raised bound are counted in the report.
expect 0 "refinement" -- "$mesh" "$meshes/twisted_tower.off" -o raised.msh --refine --quality 1.4 --raise-worst on \
  --stats raised.json
grep -q '"optimization_raised_stages": [0-9]' raised.json || { echo "FAIL: no count of raised runs"; fail=1; }
grep -q '"optimization_worst_tet_passes": [0-9]' raised.json || { echo "FAIL: no count of worst-tet passes"; fail=1; }
grep -q '"optimization_worst_tet_neighbour_moves": [0-9]' raised.json || { echo "FAIL: no count of neighbour moves"; fail=1; }
expect 1 "on or off" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --refine --raise-worst maybe
expect 1 "whole number from 0 to 100" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --refine --extra-rounds 2.5
expect 1 "whole number from 0 to 100" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --refine --extra-rounds -1
expect 1 "takes a number" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --refine --size big
expect 1 "positive length" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --refine --size -1
expect 0 "usage" -- "$mesh" --help
expect 1 "no output file" -- "$mesh" "$meshes/twisted_tower.off"
expect 1 "unknown option" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --frobnicate
expect 1 "unknown output format" -- "$mesh" "$meshes/twisted_tower.off" -o x.vtk
expect 1 "takes when-needed, always or never" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --planar-patches sometimes
expect 1 "takes on or off" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --plane-flips maybe
expect 1 "takes when-needed, always or never" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --deep-flips sometimes
expect 1 "takes on or off" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --volume-points maybe
expect 1 "takes on or off" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --flip-eligibility maybe
# part.off (CAD): the paper's route alone, with the paper's plain flips, no
# volume points and the paper's Step 4, leaves Steiner points in its planes
# and fails honestly; with deep flips the paper's route finishes; with
# planar patches it is recovered; with volume points, with flips that never
# make a face the edge passes through, or with the edge points removed again
# before the facets, the paper's route finishes at once.
paper_flips=(--planar-patches never --plane-flips off --deep-flips never --volume-points off)
expect 1 "takes on or off" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --segment-point-removal maybe
expect 3 "no output written" -- "$mesh" "$corpus/cgal/part.off" -o part.msh "${paper_flips[@]}" --flip-eligibility off --segment-point-removal off --stats part.json
no_file part.msh
grep -q '"planar_patches": 0' part.json || { echo "FAIL: part.json does not say planar_patches 0"; fail=1; }
grep -q '"volume_points": 0' part.json || { echo "FAIL: part.json does not say volume_points 0"; fail=1; }
expect 0 "boundary recovered" -- "$mesh" "$corpus/cgal/part.off" -o part.msh "${paper_flips[@]}" --segment-point-removal off --stats part.json
python3 -c "import json,sys; d=json.load(open('part.json')); sys.exit(not (d['runs'] == 1 and d['deep_flips'] == 0 and d['volume_points'] == 0))" ||
  { echo "FAIL: part.json should say one run of plain flips without volume points"; fail=1; }
expect 0 '"valid": true' -- "$check" "$corpus/cgal/part.off" part.msh
expect 0 "boundary recovered" -- "$mesh" "$corpus/cgal/part.off" -o part.msh "${paper_flips[@]}" --flip-eligibility off --stats part.json
python3 -c "import json,sys; d=json.load(open('part.json')); sys.exit(not (d['runs'] == 1 and d['segment_points_removed'] > 0))" ||
  { echo "FAIL: part.json should say one run that removed edge points again"; fail=1; }
expect 0 '"valid": true' -- "$check" "$corpus/cgal/part.off" part.msh
expect 0 "boundary recovered" -- "$mesh" "$corpus/cgal/part.off" -o part.msh --planar-patches never --plane-flips off --deep-flips always --volume-points off --flip-eligibility off --segment-point-removal off --stats part.json
grep -q '"deep_flips": 1' part.json || { echo "FAIL: part.json does not say deep_flips 1"; fail=1; }
expect 0 '"valid": true' -- "$check" "$corpus/cgal/part.off" part.msh
expect 0 "boundary recovered" -- "$mesh" "$corpus/cgal/part.off" -o part.msh --plane-flips off --volume-points off --flip-eligibility off --segment-point-removal off --stats part.json
grep -q '"planar_patches": 1' part.json || { echo "FAIL: part.json does not say planar_patches 1"; fail=1; }
expect 0 '"valid": true' -- "$check" "$corpus/cgal/part.off" part.msh
expect 0 "boundary recovered" -- "$mesh" "$corpus/cgal/part.off" -o part.msh --planar-patches never --deep-flips never --stats part.json
python3 -c "import json,sys; d=json.load(open('part.json')); sys.exit(not (d['volume_points'] > 0 and d['runs'] == 1 and d['planar_patches'] == 0))" ||
  { echo "FAIL: part.json should say volume points > 0 in one run of the paper's route"; fail=1; }
expect 0 '"valid": true' -- "$check" "$corpus/cgal/part.off" part.msh
expect 0 "boundary recovered" -- "$mesh" "$corpus/cgal/part.off" -o part.msh --stats part.json
expect 0 '"valid": true' -- "$check" "$corpus/cgal/part.off" part.msh
# oblong.off: the paper's route misses 36 or more edges inside planes after
# its flips, so by default the planar route runs at once, and finishes.  The
# paper's route alone fails with the paper's Step 4, and finishes when the
# edge points are removed again before the facets.
expect 3 "no output written" -- "$mesh" "$corpus/cgal/oblong.off" -o oblong.msh --planar-patches never --segment-point-removal off --stats oblong.json
python3 -c "import json,sys; sys.exit(json.load(open('oblong.json'))['planar_edges_missing_after_flips'] < 36)" ||
  { echo "FAIL: oblong.json should count 36 or more planar edges missing after flips"; fail=1; }
expect 0 "boundary recovered" -- "$mesh" "$corpus/cgal/oblong.off" -o oblong.msh --planar-patches never --stats oblong.json
grep -q '"planar_patches": 0' oblong.json || { echo "FAIL: oblong.json does not say planar_patches 0"; fail=1; }
expect 0 '"valid": true' -- "$check" "$corpus/cgal/oblong.off" oblong.msh
expect 0 "boundary recovered" -- "$mesh" "$corpus/cgal/oblong.off" -o oblong.msh --stats oblong.json
grep -q '"planar_patches": 1' oblong.json || { echo "FAIL: oblong.json does not say planar_patches 1"; fail=1; }
grep -q '"boundary_steiner_points_remaining": 0' oblong.json || { echo "FAIL: oblong kept boundary Steiner points"; fail=1; }
expect 0 '"valid": true' -- "$check" "$corpus/cgal/oblong.off" oblong.msh
no_file x.
expect 1 "cannot open" -- "$mesh" missing.off -o missing.msh
no_file missing.msh
expect 1 "cannot write" -- "$mesh" "$meshes/twisted_tower.off" -o no/such/dir/out.msh
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 7\n' > bad_index.off
expect 2 "7" -- "$mesh" bad_index.off -o bad_index.msh
no_file bad_index.msh
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > flat.off
expect 2 "collinear corners" -- "$mesh" flat.off -o flat.msh
no_file flat.msh
printf 'OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n' > open.off
expect 2 "open boundary: edge 1-2" -- "$mesh" open.off -o open.msh
no_file open.msh
printf 'OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 3 2 1\n' > twice.off
expect 2 "repeats triangle 3" -- "$mesh" twice.off -o twice.msh
no_file twice.msh
printf 'OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 4\n' > repeated_vertex.off
printf 'OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n.25 .25 .25\n1.25 .25 .25\n.25 1.25 .25\n.25 .25 1.25\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n' > crossing.off
expect 2 "self-intersection: triangle" -- "$mesh" crossing.off -o crossing.msh
no_file crossing.msh
expect 1 "--hole takes X,Y,Z" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --hole 1,2
expect 0 "repeats vertex 3: merged" -- "$mesh" repeated_vertex.off -o repeated_vertex.msh
# --threads: with two, an input of 2,048 triangles or more is checked on the
# second core while the recovery runs, and the result is checked and
# measured in two halves.  The mesh, the errors and the warnings are those
# of one thread.  boot.obj has 39,906 triangles; cut open it is refused.
boot="$corpus/odedstein/boot.obj"
expect 0 "boundary recovered" -- "$mesh" "$boot" -o threads1.msh --threads 1 --stats threads1.json
expect 0 "boundary recovered" -- "$mesh" "$boot" -o threads2.msh --threads 2 --stats threads2.json
cmp -s threads1.msh threads2.msh || { echo "FAIL: --threads 1 and 2 wrote different meshes"; fail=1; }
same_quality=$(python3 -c "import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); print(all(a[k]==b[k] for k in ('gamma_min','dihedral_min','sharp_angle_histogram','tets')))" threads1.json threads2.json)
[ "$same_quality" = True ] || { echo "FAIL: --threads 1 and 2 report different quality figures"; fail=1; }
awk '/^f /{last=NR} {line[NR]=$0} END{for (i = 1; i <= NR; ++i) if (i != last) print line[i]}' "$boot" > boot_open.obj
printf 'v 100 100 100\n' >> boot_open.obj # a warning as well: a vertex on no triangle
for t in 1 2; do
  expect 2 "open boundary: edge" -- "$mesh" boot_open.obj -o boot_open$t.msh --threads $t
  cp err.txt boot_open$t.txt
  no_file boot_open$t.msh
done
cmp -s boot_open1.txt boot_open2.txt || { echo "FAIL: --threads 1 and 2 report the open boot differently"; fail=1; }
grep -q "is on no triangle" boot_open2.txt || { echo "FAIL: the warning of the open boot is missing"; fail=1; }
expect 1 "whole number from 1 to 1024" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --threads 0

if command -v gmsh > /dev/null; then
  gmsh tower.msh -0 -o back.msh > gmsh.txt 2>&1 || { echo "FAIL: gmsh cannot read tower.msh"; cat gmsh.txt; fail=1; }
  tets=$(python3 -c "import json; print(json.load(open('tower.json'))['tets'])")
  back=$(awk '/^\$Elements/{getline; getline; while ($0 != "$EndElements") { k = $4; if ($1 == 3 && $3 == 4) n += k; for (i = 0; i < k; ++i) getline; getline } } END {print n}' back.msh)
  [ "$tets" = "$back" ] || { echo "FAIL: gmsh read $back tets, intact wrote $tets"; fail=1; }
fi
# VTU for ParaView: well-formed XML with as many cells as the .msh has
# tets, indices in range, a region and a positive gamma per cell.
expect 0 "boundary recovered" -- "$mesh" "$meshes/twisted_tower.off" -o tower.vtu
python3 - tower.vtu tower.json << 'PY' || { echo "FAIL: tower.vtu"; fail=1; }
import json, sys, xml.etree.ElementTree as ET
piece = ET.parse(sys.argv[1]).getroot().find("UnstructuredGrid/Piece")
cells, points = int(piece.get("NumberOfCells")), int(piece.get("NumberOfPoints"))
arrays = {a.get("Name"): a.text.split() for a in piece.iter("DataArray") if a.get("Name")}
assert cells == json.load(open(sys.argv[2]))["tets"], "cell count"
assert len(arrays["connectivity"]) == 4 * cells and max(map(int, arrays["connectivity"])) < points
assert arrays["types"] == ["10"] * cells and len(arrays["region"]) == cells
assert all(float(g) > 0 for g in arrays["gamma"]) and len(arrays["min_dihedral"]) == cells
PY
# intact-check passes intact's output, in both formats, and corpus models.
expect 0 '"valid": true' -- "$check" "$meshes/twisted_tower.off" tower.msh --json check.json
grep -q '"valid": true' check.json || { echo "FAIL: check.json"; fail=1; }
"$mesh" "$meshes/twisted_tower.off" -o tower.mesh -q
expect 0 '"valid": true' -- "$check" "$meshes/twisted_tower.off" tower.mesh
for model in cgal/3torus.off cgal/P.off cgal/elephant.off cgal/knot1.off; do
  "$mesh" "$corpus/$model" -o corpus.msh -q || { echo "FAIL: intact-mesh $model"; fail=1; }
  expect 0 '"valid": true' -- "$check" "$corpus/$model" corpus.msh
done
# ... and fails what breaks a promise: a tet turned inside out, a tet
# missing, a point on the boundary.
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > tet.off
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTetrahedra\n1\n1 2 3 4 1\nEnd\n' > tet.mesh
expect 0 '"valid": true' -- "$check" tet.off tet.mesh
sed 's/^1 2 3 4 1$/2 1 3 4 1/' tet.mesh > inverted.mesh
expect 1 'not strictly positive' -- "$check" tet.off inverted.mesh
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0.25 0.25 0 0\nTetrahedra\n3\n5 2 3 4 1\n1 5 3 4 1\n1 2 5 4 1\nEnd\n' > split.mesh
expect 1 'lies on input triangle' -- "$check" tet.off split.mesh
printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0.25 0.25 0 0\nTetrahedra\n2\n5 2 3 4 1\n1 5 3 4 1\nEnd\n' > missing.mesh
expect 1 'is not a face' -- "$check" tet.off missing.mesh
expect 2 'cannot open' -- "$check" tet.off nothing.mesh

[ $fail -eq 0 ] && echo "all CLI checks passed"
exit $fail
