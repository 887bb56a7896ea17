#!/bin/bash
# Inputs and runs an attacker or a careless user would try: each must end
# with the documented exit code and a message naming the problem, leave no
# output and no temporary file, and do nothing else (no command run, no
# file written outside the outputs, no file overwritten).
# usage: test_hostile_inputs.sh INTACT_MESH INTACT_CHECK WORK_DIR
set -u
mesh=$1 checker=$2 work=$3
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0 n=0
expect() { # expect CODE PATTERN -- command...
  local code=$1 pattern=$2; shift 3
  n=$((n + 1))
  timeout 120 "$@" > out.txt 2> err.txt; local rc=$?
  if [ $rc -ne "$code" ]; then echo "FAIL: '$*' exited $rc, expected $code"; head -c 2000 err.txt; fail=1; fi
  if ! grep -q -- "$pattern" err.txt out.txt; then echo "FAIL: '$*' did not say '$pattern'"; head -c 2000 err.txt; fail=1; fi
}
no_file() { for f in "$@"; do if ls -d "$f" > /dev/null 2>&1; then echo "FAIL: $f was left behind"; fail=1; fi; done; }
no_temporary() { if ls -a | grep -q '^\.intact-'; then echo "FAIL: a temporary file was left: $(ls -a | grep '^\.intact-')"; fail=1; fi; }
tet='0 0 0\n1 0 0\n0 1 0\n0 0 1\n'
faces='3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'
printf "OFF\n4 4 0\n$tet$faces" > tet.off

# 1. A .msh that is a Gmsh script: refused before the SDK sees it, nothing run.
printf 'SystemCall "touch PWNED_mesh";\nPrintf("x") > "PWNED_printf";\n' > evil.msh
expect 2 "not a Gmsh mesh file" -- "$mesh" evil.msh -o evil_out.msh
expect 2 "not a Gmsh mesh file" -- "$checker" evil.msh tet.off
# ... and one that starts as a mesh but is a script after its header.
printf '$MeshFormat\nSystemCall "touch PWNED_header";\n' > evil_header.msh
expect 2 "evil_header.msh" -- "$mesh" evil_header.msh -o evil_out.msh
sleep 0.2
no_file PWNED_mesh PWNED_printf PWNED_header evil_out.msh

# 2. A link planted at the output: replaced by the mesh, the victim untouched.
echo "precious" > victim.txt
ln -s victim.txt linked.msh
expect 0 "boundary recovered" -- "$mesh" tet.off -o linked.msh
[ "$(cat victim.txt)" = "precious" ] || { echo "FAIL: the victim of a planted link was overwritten"; fail=1; }
[ -L linked.msh ] && { echo "FAIL: linked.msh is still a link"; fail=1; }
grep -q '^\$MeshFormat' linked.msh || { echo "FAIL: linked.msh is not the mesh"; fail=1; }
no_temporary

# 3. Damaged binary MSH 4.1 (the SDK's reader can crash on them): contained,
#    never a signal, never a hang.
if /usr/bin/python3 "$here/hostile_msh.py" . 2> python.txt; then
  expect 0 "boundary recovered" -- "$mesh" cube_bin41.msh -o cube.msh
  crashed=0
  for m in mutant_*.msh; do
    timeout 60 "$mesh" "$m" -o "$m.out.msh" -q > /dev/null 2> mutant_err.txt; rc=$?
    if [ $rc -ge 124 ] || { [ $rc -ne 0 ] && [ $rc -ne 2 ] && [ $rc -ne 3 ]; }; then
      echo "FAIL: $m: exit $rc"; head -c 500 mutant_err.txt; fail=1
    fi
    [ $rc -eq 2 ] && { grep -q "$m" mutant_err.txt || { echo "FAIL: $m: the message does not name the file"; fail=1; }; }
    grep -q "the Gmsh reader failed on this file (it died" mutant_err.txt && crashed=$((crashed + 1))
    [ $rc -ne 0 ] && no_file "$m.out.msh"
  done
  echo "binary MSH mutants: 40 run, $crashed crashes of the Gmsh reader contained"
  # 9. Surfaces outside every physical group are meshed, with tag 0.
  expect 0 "boundary recovered" -- "$mesh" two_boxes.msh -o two_boxes_out.msh --stats two_boxes.json
  grep -q "\"input_triangles\": $(cat two_boxes.triangles)," two_boxes.json ||
    { echo "FAIL: not every triangle of two_boxes.msh ($(cat two_boxes.triangles)) was meshed"; fail=1; }
  # 18. An upper-case extension is the same format.
  cp cube_bin41.msh CUBE.MSH
  expect 0 "boundary recovered" -- "$mesh" CUBE.MSH -o cube_upper.msh
else
  echo "FAIL: hostile_msh.py could not make the Gmsh files"; cat python.txt; fail=1
fi

# 3b. A damaged file on which the Gmsh SDK allocated gigabytes without end
#     (found by tests/fuzz/mutate_msh.py): the reader's child hits its limits.
expect 2 "bug-gmsh-memory-1.msh" -- "$mesh" "$here/data/regression/bug-gmsh-memory-1.msh" -o x.msh
no_file x.msh

# 4. A PLY whose extra element claims 10^18 items and has no properties.
{ printf 'ply\nformat binary_little_endian 1.0\nelement junk 1000000000000000000\nelement vertex 4\nproperty float x\nproperty float y\n'
  printf 'property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n'; } > hang.ply
expect 2 "junk' declares 1000000000000000000 items but has no properties" -- "$mesh" hang.ply -o hang.msh
{ printf 'ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n'
  printf 'element face 4\nproperty list uchar int vertex_indices\nend_header\n'; } > big_count.ply
expect 2 "more than the 0 bytes after the header can hold" -- "$mesh" big_count.ply -o hang.msh
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty list uchar float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n' > list_x.ply
expect 2 "vertex property x is a list" -- "$mesh" list_x.ply -o hang.msh
no_file hang.msh

# 8. Endless lines and devices: refused at once, the message short.
head -c 3000000 /dev/zero | tr '\0' '7' > long_line.off
expect 2 "line longer than 1048576 characters" -- "$mesh" long_line.off -o long.msh
[ "$(wc -c < err.txt)" -lt 1000 ] || { echo "FAIL: the message on a long line is $(wc -c < err.txt) bytes"; fail=1; }
{ printf 'solid x\n'; head -c 3000000 /dev/zero | tr '\0' 'a'; } > long_line.stl
expect 2 "line longer than" -- "$mesh" long_line.stl -o long.msh
ln -s /dev/zero zero.off
expect 1 "not a regular file" -- "$mesh" zero.off -o long.msh
mkdir folder.off
expect 1 "is a directory" -- "$mesh" folder.off -o long.msh
printf '\xef\xbb\xbfOFF\n4 4 0\n'"$tet$faces" > bom.off
expect 0 "boundary recovered" -- "$mesh" bom.off -o bom.msh
printf "OFX\x01\x02\n" > binary_header.off
expect 2 "'OFX\\\\x01\\\\x02'" -- "$mesh" binary_header.off -o long.msh
no_file long.msh

# 10, 11. Outputs that name the input or each other.
printf "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n${tet//\\n/ 0\\n}Triangles\n4\n1 3 2 1\n1 2 4 1\n1 4 3 1\n2 3 4 1\nEnd\n" > keep.mesh
cp keep.mesh keep_copy.mesh
expect 1 "names the input file" -- "$mesh" keep.mesh -o keep.mesh
cmp -s keep.mesh keep_copy.mesh || { echo "FAIL: -o INPUT changed the input"; fail=1; }
cp tet.off keep.off
expect 1 "names the input file" -- "$mesh" keep.off -o k.msh --stats keep.off
expect 1 "name the same file" -- "$mesh" keep.off -o same.msh --stats same.msh
expect 1 "name the same file" -- "$mesh" keep.off -o same.msh --stats ./same.msh
cmp -s keep.off tet.off || { echo "FAIL: the input was changed"; fail=1; }
no_file same.msh k.msh

# 12. Data past the declared counts, words after numbers, tags out of range.
printf "OFF\n4 3 0\n$tet$faces" > short_count.off
expect 2 "data past the declared 4 vertices and 3 facets" -- "$mesh" short_count.off -o x.msh
printf "OFF\n4 4 0\n0 0 0 red\n1 0 0\n0 1 0\n0 0 1\n$faces" > word_after.off
expect 2 "vertex 0: 'red' after its numbers is not a number" -- "$mesh" word_after.off -o x.msh
printf "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n${tet//\\n/ 0\\n}Triangles\n4\n1 3 2 8589934593\n1 2 4 1\n1 4 3 1\n2 3 4 1\nEnd\n" > big_ref.mesh
expect 2 "reference 8589934593 is outside the range of a tag" -- "$mesh" big_ref.mesh -o x.msh
no_file x.msh

# 13. An output that cannot be written: refused before the work, nothing written.
expect 1 "no output written" -- "$mesh" tet.off -o fresh.msh --stats /nonexistent/dir/report.json
expect 1 "no output written" -- "$mesh" tet.off -o /nonexistent/dir/x.msh
expect 1 "is a directory" -- "$mesh" tet.off -o fresh.msh --stats folder.off
no_file fresh.msh

# 14. SIGTERM while writing: no partial file left (SIGKILL cannot be helped).
/usr/bin/python3 - <<'PY'
import math
n = 160
with open("sphere.off", "w") as f:
    pts = []
    for i in range(n + 1):
        t = math.pi * i / n
        for j in range(2 * n if 0 < i < n else 1):
            p = 2 * math.pi * j / (2 * n)
            pts.append((math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t)))
    tris = []
    def ring(i):
        if i == 0: return [0]
        if i == n: return [len(pts) - 1]
        return [1 + (i - 1) * 2 * n + j for j in range(2 * n)]
    for i in range(n):
        a, b = ring(i), ring(i + 1)
        for j in range(2 * n):
            if len(a) == 1: tris.append((a[0], b[j], b[(j + 1) % (2 * n)]))
            elif len(b) == 1: tris.append((a[j], b[0], a[(j + 1) % (2 * n)]))
            else:
                tris.append((a[j], b[j], b[(j + 1) % (2 * n)]))
                tris.append((a[j], b[(j + 1) % (2 * n)], a[(j + 1) % (2 * n)]))
    f.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
    for p in pts: f.write("%.17g %.17g %.17g\n" % p)
    for t in tris: f.write("3 %d %d %d\n" % t)
PY
for delay in 0.5 1.5 3; do
  "$mesh" sphere.off -o signalled.vtu --refine --size 0.02 -q 2> /dev/null & pid=$!
  sleep $delay; kill -TERM $pid 2> /dev/null; wait $pid 2> /dev/null
  no_temporary
done
rm -f signalled.vtu

# 19. Numbers that are not numbers, names near the system's limit, reports on exit 2.
expect 1 "--seed takes a" -- "$mesh" tet.off -o x.msh --seed abc
expect 1 "--retries takes a whole number from 0" -- "$mesh" tet.off -o x.msh --retries -1
expect 1 "see intact-mesh --help" -- "$mesh" tet.off -o x.msh --no-such-option
[ "$(wc -l < err.txt)" -le 2 ] || { echo "FAIL: a usage error printed $(wc -l < err.txt) lines"; fail=1; }
expect 1 "--size has no effect without --refine" -- "$mesh" tet.off -o x.msh --size 0.1
expect 1 "--plot writes SVG or PNG" -- "$mesh" tet.off -o x.msh --plot q.gif
no_file x.msh q.gif
long=$(printf 'n%.0s' $(seq 1 246)).msh
expect 0 "boundary recovered" -- "$mesh" tet.off -o "$long"
[ -f "$long" ] || { echo "FAIL: a 250-character output name was not written"; fail=1; }
printf "OFF\n4 3 0\n${tet}3 0 2 1\n3 0 1 3\n3 0 3 2\n" > open.off
expect 2 "open boundary" -- "$mesh" open.off -o x.msh --stats open.json
grep -q '"status": "invalid_input"' open.json || { echo "FAIL: no report on exit 2"; fail=1; }
grep -q '"intact_version"' open.json || { echo "FAIL: the report lacks the version"; fail=1; }
expect 0 "intact-mesh [0-9]" -- "$mesh" --version
no_file x.msh; no_temporary

# 15, 16. Far from the origin, huge and tiny: checked in range, refused with the range outside it.
cube() { # cube SCALE OFFSET FILE
  /usr/bin/python3 -c "
import sys
s, o = float(sys.argv[1]), float(sys.argv[2])
print('OFF\n8 12 0')
for i in range(8): print(repr(o + (i & 1) * s), repr(o + (i >> 1 & 1) * s), repr(o + (i >> 2 & 1) * s))
for t in [(0,2,1),(1,2,3),(4,5,6),(5,7,6),(0,1,4),(1,5,4),(2,6,3),(3,6,7),(0,4,2),(2,4,6),(1,3,5),(3,7,5)]: print(3, *t)
" "$1" "$2" > "$3"
}
cube 1 1e15 far.off; cube 1 1e8 near.off; cube 1e40 0 huge.off; cube 1e-40 0 tiny.off
for c in far near huge tiny; do
  expect 0 "boundary recovered" -- "$mesh" $c.off -o $c.msh
  expect 0 '"valid": true' -- "$checker" $c.off $c.msh --json $c.json
done
cube 1e60 0 too_huge.off; cube 1e-60 0 too_tiny.off
expect 2 "outside the supported coordinate range: intact takes coordinates within +-1e50" -- "$mesh" too_huge.off -o x.msh
expect 2 "below the supported size" -- "$mesh" too_tiny.off -o x.msh
no_file x.msh
expect 2 "unsupported volume mesh format '.vtu'" -- "$checker" tet.off some.vtu
cp far.msh far_copy.msh
expect 2 "names the input file" -- "$checker" far.off far.msh --json far.msh
expect 2 "names the input file" -- "$checker" far.off far.msh --plot far.off
expect 2 "name the same file" -- "$checker" far.off far.msh --json r.json --plot r.json
cmp -s far.msh far_copy.msh || { echo "FAIL: intact-check overwrote its input"; fail=1; }

# 7. A size that asks for 10^9 points: refused at once, in bounded memory.
cube 1 0 unit.off
expect 2 "asks for about 1.5e+09 points" -- bash -c "ulimit -v 2000000; exec '$mesh' unit.off -o x.msh --refine --size 1e-3"
expect 1 "--max-points takes a whole number" -- "$mesh" unit.off -o x.msh --refine --max-points -5
no_file x.msh

# 17. A stray vertex outside the surface is dropped with a warning.
printf "OFF\n9 12 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n5 5 5\n3 0 2 1\n3 1 2 3\n3 4 5 6\n3 5 7 6\n3 0 1 4\n3 1 5 4\n3 2 6 3\n3 3 6 7\n3 0 4 2\n3 2 4 6\n3 1 3 5\n3 3 7 5\n" > stray.off
expect 0 "vertex 8 at (5, 5, 5) is on no triangle and outside the surface: dropped" -- "$mesh" stray.off -o stray.msh
expect 0 '"valid": true' -- "$checker" stray.off stray.msh

# 18. Hole points that name no cell.
expect 2 "hole point 0 at (2, 2, 2) lies outside the meshed domain" -- "$mesh" unit.off -o x.msh --hole 2,2,2
expect 2 "leave no cell to mesh" -- "$mesh" unit.off -o x.msh --hole 0.5,0.5,0.5
no_file x.msh

# 5, 6. Polygons of many vertices: cylinders with 800- and 1000-gon caps
#       are meshed, and a 20,000-gon is read (and refused, being open) at once.
/usr/bin/python3 - <<'PY'
import math
for name, n, caps in (("cylinder_800.off", 800, True), ("cylinder_1000.off", 1000, True),
                      ("polygon_20000.off", 20000, False)):
    with open(name, "w") as f:
        rings = 2 if caps else 1
        faces = []
        if caps:
            for i in range(n):
                j = (i + 1) % n
                faces.append((i, j, n + j)); faces.append((i, n + j, n + i))
            faces.append(tuple(reversed(range(n)))); faces.append(tuple(range(n, 2 * n)))
        else:
            faces.append(tuple(range(n)))
        f.write("OFF\n%d %d 0\n" % (rings * n, len(faces)))
        for z in range(rings):
            for i in range(n):
                a = 2 * math.pi * i / n
                f.write("%.17g %.17g %d\n" % (math.cos(a), math.sin(a), z))
        for t in faces:
            f.write("%d %s\n" % (len(t), " ".join(map(str, t))))
PY
expect 0 "boundary recovered" -- "$mesh" cylinder_800.off -o cylinder.msh
expect 0 '"valid": true' -- "$checker" cylinder_800.off cylinder.msh
expect 0 "boundary recovered" -- "$mesh" cylinder_1000.off -o cylinder.msh
expect 0 '"valid": true' -- "$checker" cylinder_1000.off cylinder.msh
expect 2 "open boundary" -- "$mesh" polygon_20000.off -o x.msh
no_file x.msh

echo "$n hostile inputs and runs checked"
[ $fail -eq 0 ] && echo "all hostile inputs handled cleanly"
exit $fail
