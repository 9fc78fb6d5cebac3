#!/usr/bin/env bash
# A Gmsh sphere of tetrahedra pressed on a rigid plane by its weight, on
# finer meshes than the test suite affords: contact radius and approach
# against Hertz (tests/test_solid_hertz.cpp, the hidden [hertz_bench] case;
# docs/solids.md, "Validation"). One line per mesh, measured / closed form.
#   bench/hertz.sh            (GFEM_BUILD_DIR: the build folder, default build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GFEM_BUILD_DIR:-$root/build}
if [[ ! -x $build/tests/gfem_tests ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j2 --target gfem_tests
fi
"$build/tests/gfem_tests" "[hertz_bench]" --durations yes
