#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (build-asan/). Any report fails the run.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$here/build-asan
jobs=${GFEM_JOBS:-$(nproc)}

source "$here/tools/compiler-cache.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGFEM_SANITIZE=address,undefined \
  "${compiler_cache_args[@]}"
cmake --build "$build" -j "$jobs"
# The full-size hopper run (8768 spheres and 5668 shells for 5000 steps) is
# left to the Release suite: under ASan it takes over 20 minutes on two cores,
# and the same kernels run here in the smaller [facet], [shell] and [stress]
# tests. Everything else runs.
# The [memory] tests (the memory estimate against a run's peak RSS, and
# runs under `ulimit -v`) measure the program's own memory: under ASan its
# shadow and quarantine dwarf that, and an address-space limit stops it
# before main. They run in the Release suite.
# Three long validation runs are left to the Release suite too (about 9 of
# the 13 CPU minutes the suite takes under ASan): the damped frictional pile
# (5 min), the pressurised plate relaxing to Timoshenko's deflection in the
# running step (2.3 min) and the square plate's static deflection (1.4 min).
# Their kernels (sphere-plane Coulomb contact, the shell kernel with
# pressure in the step graph, the shell stiffness) run here in the smaller
# [contact], [shell] and [checkpoint] cases. So do three more, at 85-90 s
# each under ASan: the two cases of the meshed sphere pressed on a plane
# (Gmsh's mesh, linear tetrahedra, node-to-plane contact: the [solid] mesh
# and contact cases) and the ore resting on the rubber liner's stress case
# (spheres on a solid: the solids' determinism cases).
# Leaks inside Mesa's OSMesa (render/) are suppressed: tools/lsan.supp says why.
LSAN_OPTIONS="suppressions=$here/tools/lsan.supp:print_suppressions=0" \
ASAN_OPTIONS="detect_leaks=1:abort_on_error=1" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
  ctest --test-dir "$build" --output-on-failure -j "$jobs" \
  -E "a short hopper run|memory estimate|running out of memory|a damped frictional pile comes to rest|relaxes to Timoshenko's deflection in the running step|square plate under uniform pressure|a meshed elastic sphere pressed on a rigid plane|ore resting on the rubber liner"
