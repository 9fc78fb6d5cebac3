#!/usr/bin/env bash
# Beverloo's discharge rate from a flat-bottomed cylindrical silo (issue 16):
#   bench/beverloo.sh [--quick]   (GFEM_BUILD_DIR: the build folder, default build;
#                                  GFEM_BENCH_KEEP=1 keeps the scratch folder)
# For outlets D = 5, 6.5 and 8 mean diameters d (--quick: 6.5 alone) it writes
# (bench/silo/beverloo.py) a silo of rigid STL walls, 260 mm across, a floor
# with a 64-sided hole of D's area (its edge set back by the floor's half
# thickness, so that it passes spheres as a knife-edge hole of diameter D), a
# gate under it and about 11900 lognormal spheres packed at random (volume
# fraction 0.3) that settle to a bed about 120 mm deep. It runs gfem to the
# gate's opening at 0.25 s (one thread, nice 10), keeps that particles.csv,
# restarts from the checkpoint there and runs the discharge. Measured:
#   W     the slope of series.csv's in_discharged (spheres below z = -20 mm)
#         over 0.25 s from 0.1 s after the gate has cleared the outlet, times
#         the mean mass of the spheres discharged by the end (particles.csv);
#   rho_b the settled bed's bulk density: the spheres' volume (spherical caps
#         cut at the planes) between the floor and one d below the mean free
#         surface (the highest sphere top in each 20 mm cell within 104 mm of
#         the axis, averaged), over that slab's volume, times 2500 kg/m3;
#   d     the fill's number-weighted mean diameter (8.10 mm);
# and prints C = W / (rho_b sqrt(g) (D - 1.5 d)^(5/2)) per outlet and the
# straight-line fit of W^(2/5) against D (slope (C rho_b sqrt(g))^(2/5),
# intercept -k d). Exit 1 unless every C and the fitted C lie in 0.5-0.7 and
# the fitted k in 1-3 (the scatter of the correlation: Beverloo, Leniger & van
# de Velde 1961; Nedderman 1992). About 7 minutes a run (three runs) on the
# shared 2-core machine at a load of 5-7.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GFEM_BUILD_DIR:-$root/build}
if [[ ! -x $build/app/gfem ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j2 --target gfem
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/gfem-beverloo.XXXXXX")
[[ ${GFEM_BENCH_KEEP:-0} == 1 ]] && echo "scratch folder: $work" || trap 'rm -rf "$work"' EXIT
PYTHONDONTWRITEBYTECODE=1 python3 "$root/bench/silo/beverloo.py" --gfem "$build/app/gfem" --work "$work" "$@"
