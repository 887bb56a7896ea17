#!/bin/bash
# The project's own inputs (meshes/): the hard cases from hard_cases.py and
# the Gmsh .geo models and the TetGen .poly, each meshed by intact-mesh (also refined) and
# passed by intact-check; the sphere in the box has two regions.
# usage: test_project_meshes.sh INTACT_MESH INTACT_CHECK MESHES_DIR WORK_DIR
set -u
mesh=$1 check=$2 meshes=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail=0
run() { # run SURFACE NAME [intact-mesh options]
  local surface=$1 name=$2; shift 2
  if ! "$mesh" "$surface" -o "$name.msh" --stats "$name.json" -q "$@" 2> "$name.err"; then
    echo "FAIL: intact-mesh $surface $*"; cat "$name.err"; fail=1; return
  fi
  "$check" "$surface" "$name.msh" > "$name.check" 2>&1 || { echo "FAIL: intact-check $name"; cat "$name.check"; fail=1; }
}
python3 "$meshes/hard_cases.py" hard || { echo "FAIL: hard_cases.py"; exit 1; }
for off in hard/*.off; do
  name=$(basename "$off" .off)
  run "$off" "$name"
  run "$off" "${name}_refined" --refine
done
# Known failures must fail honestly: exit code 3, a reason, no output file.
for off in hard/known_failures/*.off; do
  [ -e "$off" ] || continue # none at the moment
  name=$(basename "$off" .off)
  "$mesh" "$off" -o "$name.msh" -q 2> "$name.err"; rc=$?
  if [ $rc -ne 3 ]; then echo "FAIL: $name exited $rc, not 3 (if it is fixed, move it to CASES)"; fail=1; fi
  if [ -e "$name.msh" ]; then echo "FAIL: $name left an output file"; fail=1; fi
  grep -q "no output written" "$name.err" || { echo "FAIL: $name gave no reason"; cat "$name.err"; fail=1; }
done
for geo in "$meshes"/*.geo; do
  name=$(basename "$geo" .geo)
  gmsh -2 "$geo" -o "$name.surface.msh" -format msh41 > "$name.gmsh.log" 2>&1 || { echo "FAIL: gmsh $geo"; fail=1; continue; }
  if grep -q "^Error" "$name.gmsh.log"; then echo "FAIL: gmsh reported errors on $geo"; grep "^Error" "$name.gmsh.log"; fail=1; fi
  run "$name.surface.msh" "$name"
done
# A TetGen .poly with facet holes, a facet segment and point, region points.
run "$meshes/slotted_block.poly" slotted_block
run "$meshes/slotted_block.poly" slotted_block_refined --refine
grep -q '"regions": 2' slotted_block.json || { echo "FAIL: slotted_block should have 2 regions"; fail=1; }
grep -Eq '^3 2 4 [0-9]+$' slotted_block_refined.msh || { echo "FAIL: slotted_block's inclusion is not region 2 (no tets in volume 2)"; fail=1; }
grep -q '"regions": 2' sphere_in_box.json || { echo "FAIL: sphere_in_box should have 2 regions"; fail=1; }
[ $fail -eq 0 ] && echo "all project meshes meshed and checked"
exit $fail
