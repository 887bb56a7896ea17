#!/bin/bash
# Fuzzes each surface reader with libFuzzer (clang from Debian), not in CI.
# usage: tests/fuzz/run_fuzzers.sh [SECONDS_PER_READER] [EXTENSIONS...]
# Builds one target per format into build-fuzz/, seeds it with the
# project's meshes and small valid files, runs it for SECONDS (default 600)
# and prints executions and findings; crashes are kept as build-fuzz/crash-*.
# The msh target reads through libintact_gmsh.so of build/ (build it first):
# it fuzzes the header check and the child-process containment of the Gmsh
# SDK, seeded with ASCII and binary MSH 2.2 and 4.1 files made by Gmsh.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-600}
shift || true
extensions=${*:-off obj stl ply mesh smesh poly msh}
out=$here/build-fuzz
mkdir -p "$out"
sources="base/exceptions.cc geometry/predicates.cc io/input_error.cc io/read_surface.cc io/facet_projection.cc io/triangulate_polygon.cc io/triangulate_facet.cc io/read_off.cc io/read_obj.cc
         io/read_stl.cc io/read_smesh.cc io/read_ply.cc io/read_medit.cc io/find_self_intersections.cc
         io/surface_checks.cc io/validate_surface.cc mesh/triangle_sides.cc geometry/quality.cc"
for ext in $extensions; do
  target=$out/fuzz_$ext
  stale=$(find "$here/tests/fuzz/fuzz_reader.cc" "$here/source/io" "$here/source/base" "$here/source/geometry" \
          "$here/include/intact/io" -newer "$target" 2>/dev/null | head -1)
  if [ ! -x "$target" ] || [ -n "$stale" ]; then
    clang++ -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -DINTACT_FUZZ_EXTENSION="\".$ext\"" \
      -I"$here/include" -I"$here/source" -I/usr/lib/x86_64-linux-gnu/openmpi/include -I/usr/include/trilinos \
      "$here/tests/fuzz/fuzz_reader.cc" \
      $(for s in $sources; do echo "$here/source/$s"; done) -lgmp -lmpfr -ldeal.ii -ltrilinos_teuchoscore -ltrilinos_teuchoscomm -ltrilinos_teuchosparameterlist -ldl -o "$target"
  fi
  seeds=$out/seeds_$ext
  mkdir -p "$seeds"
  find "$here/meshes" "$here/tests" -name "*.$ext" -size -64k -exec cp {} "$seeds/" \; 2>/dev/null || true
  case $ext in
    off) printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > "$seeds/tet.off" ;;
    obj) printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' > "$seeds/tet.obj" ;;
    stl) printf 'solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n' > "$seeds/tri.stl" ;;
    ply) printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > "$seeds/tet.ply" ;;
    mesh) printf 'MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\nTriangles\n4\n1 3 2 1\n1 2 4 1\n1 4 3 1\n2 3 4 1\nEnd\n' > "$seeds/tet.mesh" ;;
    poly) printf '4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n4 1\n1 0 1\n3 0 2 1\n1 0 2\n3 0 1 3\n1 0 3\n3 0 3 2\n1 0 4\n3 1 2 3\n1\n0 0.1 0.1 0.1\n' > "$seeds/tet.poly" ;;
    msh) /usr/bin/python3 - "$seeds" <<'PY'
import os, sys
import gmsh
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
gmsh.model.occ.synchronize()
gmsh.model.addPhysicalGroup(2, [s for _, s in gmsh.model.getEntities(2)], 7)
gmsh.option.setNumber("Mesh.MeshSizeMax", 1.0)
gmsh.model.mesh.generate(2)
for version in (4.1, 2.2):
    for binary in (0, 1):
        gmsh.option.setNumber("Mesh.MshFileVersion", version)
        gmsh.option.setNumber("Mesh.Binary", binary)
        gmsh.write(os.path.join(sys.argv[1], "cube_%s_%s.msh" % (version, "bin" if binary else "ascii")))
gmsh.finalize()
PY
      ;;
    smesh) printf '4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n4 1\n3 0 2 1 1\n3 0 1 3 1\n3 0 3 2 1\n3 1 2 3 1\n0\n0\n' > "$seeds/tet.smesh" ;;
  esac
  corpus=$out/corpus_$ext
  mkdir -p "$corpus"
  echo "== $ext: fuzzing for $seconds s"
  (cd "$out" && LD_LIBRARY_PATH="$here/build/source" "$target" -max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
     "$corpus" "$seeds" 2>&1 | grep -E "^#[0-9]+.*DONE|ERROR|SUMMARY|crash-|Done [0-9]+ runs" | tail -5)
done
