#!/usr/bin/env bash
# Janssen's wall stresses in a filled cylindrical silo at rest (issue 16):
#   bench/janssen.sh [--quick]    (GFEM_BUILD_DIR: the build folder, default build;
#                                  GFEM_BENCH_KEEP=1 keeps the scratch folder)
# Writes (bench/silo/janssen.py) a silo 120 mm across (15 mean diameters) on a
# [[plane]] floor, its wall of rigid STL meshes: 6 rings 45 mm high (--quick:
# 3), each of 4 quarter-rings of 16 sides, and one wall above them; about 6900
# lognormal spheres packed at random (volume fraction 0.3) fall and settle
# into a bed about 320 mm (2.7 D) deep (--quick: 1.5 D packed). Wall friction
# holds the fill only where the fill has slid down the wall: a bed at rest
# from falling mobilises a twentieth of mu_w (RESULTS.md), so the floor sinks
# 1 mm between 0.6 and 0.65 s. One gfem run to 0.9 s on one thread (nice 10),
# about 3.5 minutes. From series.csv's wall loads averaged over the last 0.1 s:
#   sigma_h per ring: the sum over its quarters of each quarter's force along
#     its mean outward normal, over the sum of its sides' areas projected on
#     that normal (a full ring's forces cancel; for a pressure uniform round
#     the ring this is exact);
#   tau per ring: minus its vertical force over its area (the friction the
#     fill puts on it), and tau / sigma_h, at most mu_w = 0.4 by Coulomb;
#   mu_m = sum(tau) / sum(sigma_h), the friction the wall actually carries;
#   sigma_v at the bottom: the floor plane's load over the silo's section;
#   K = sigma_h(deepest ring) / sigma_v(floor);
#   rho_b and the free surface H from particles.csv as in bench/beverloo.sh.
# Prints each ring's sigma_h against K sigma_v(z) of Janssen, z the depth
# under H, with mu_m and with mu_w, the floor's load against Janssen's
# sigma_v(H) x area (both), and the balance floor + walls = weight. Exit 1
# unless, with mu_m, the profile's rms relative deviation (rings under the
# surface) is at most 0.25 and the floor load within 20 % of Janssen's, the
# balance holds within 2 % and tau <= mu_w sigma_h on every ring: with the
# measured mu_m this tests Janssen's form (K and tau / sigma_h constant up
# the wall), not the value of mu_w, which the fill does not reach.
# --from-run OUT compares an earlier run's output folder without running.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${GFEM_BUILD_DIR:-$root/build}
if [[ ! -x $build/app/gfem ]]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j2 --target gfem
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/gfem-janssen.XXXXXX")
[[ ${GFEM_BENCH_KEEP:-0} == 1 ]] && echo "scratch folder: $work" || trap 'rm -rf "$work"' EXIT
PYTHONDONTWRITEBYTECODE=1 python3 "$root/bench/silo/janssen.py" --gfem "$build/app/gfem" --work "$work" "$@"
