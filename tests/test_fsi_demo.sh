#!/bin/bash
# The FSI demo's short run (issue 7): every step must pass the demo's own
# checks (interface triangles exact faces, positive tets, volume filled,
# CG converged), and the VTU/PVD files must be there, whole.  Then a bad
# option must be refused with exit code 1 and no output.
# usage: test_fsi_demo.sh FSI_BINARY WORK_DIR
set -u
bin=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }

"$bin" --steps 6 --size 0.15 --every 3 --output "$work/out" > "$work/log.txt" 2>&1
rc=$?
cat "$work/log.txt"
[ $rc -eq 0 ] || fail "the demo exited with $rc"
grep -q "^done: 6 steps, all checks passed" "$work/log.txt" || fail "no final line"
[ "$(grep -c 'interface exact' "$work/log.txt")" -eq 6 ] || fail "not every step reported its exactness check"
for f in solution-0000.vtu solution-0003.vtu solution-0006.vtu solution.pvd; do
  [ -s "$work/out/$f" ] || fail "$f missing"
done
grep -q 'Name="temperature"' "$work/out/solution-0006.vtu" || fail "no temperature field in the VTU"
tail -c 20 "$work/out/solution-0006.vtu" | grep -q "</VTKFile>" || fail "the VTU is cut short"
[ "$(grep -c 'DataSet' "$work/out/solution.pvd")" -eq 3 ] || fail "the PVD does not list the 3 outputs"
ls "$work/out" | grep -q tmp && fail "a temporary file was left"

"$bin" --size 0.001 --output "$work/bad" > "$work/bad.txt" 2>&1
rc=$?
[ $rc -eq 1 ] || fail "a bad --size gave exit code $rc, not 1"
grep -q "size" "$work/bad.txt" || fail "the error does not name the option"
[ -e "$work/bad" ] && fail "output was written for a refused run"
echo "PASS"
