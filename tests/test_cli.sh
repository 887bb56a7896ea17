#!/bin/bash
# intact-mesh from the outside: exit codes, messages, no output on error,
# an output that Gmsh reads back with the same number of tetrahedra.
# usage: test_cli.sh INTACT_MESH MESHES_DIR WORK_DIR
set -u
mesh=$1 meshes=$2 work=$3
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
expect 0 "usage" -- "$mesh" --help
expect 1 "no output file" -- "$mesh" "$meshes/twisted_tower.off"
expect 1 "unknown option" -- "$mesh" "$meshes/twisted_tower.off" -o x.msh --frobnicate
expect 1 "unknown output format" -- "$mesh" "$meshes/twisted_tower.off" -o x.vtk
no_file x.
expect 1 "cannot open" -- "$mesh" missing.off -o missing.msh
no_file missing.msh
expect 1 "cannot write" -- "$mesh" "$meshes/twisted_tower.off" -o no/such/dir/out.msh
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 7\n' > bad_index.off
expect 2 "7" -- "$mesh" bad_index.off -o bad_index.msh
no_file bad_index.msh
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n2 0 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > flat.off
expect 2 "degenerate" -- "$mesh" flat.off -o flat.msh
no_file flat.msh

if command -v gmsh > /dev/null; then
  gmsh tower.msh -0 -o back.msh > gmsh.txt 2>&1 || { echo "FAIL: gmsh cannot read tower.msh"; cat gmsh.txt; fail=1; }
  tets=$(python3 -c "import json; print(json.load(open('tower.json'))['tets'])")
  back=$(awk '/^\$Elements/{getline; getline; while ($0 != "$EndElements") { k = $4; if ($1 == 3 && $3 == 4) n += k; for (i = 0; i < k; ++i) getline; getline } } END {print n}' back.msh)
  [ "$tets" = "$back" ] || { echo "FAIL: gmsh read $back tets, intact wrote $tets"; fail=1; }
fi
[ $fail -eq 0 ] && echo "all CLI checks passed"
exit $fail
