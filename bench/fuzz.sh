#!/usr/bin/env bash
# Fuzzes one of gfem's readers with libFuzzer (+ ASan, UBSan) for a given time.
#   bench/fuzz.sh parser [SECONDS]   the scenario parser (default 1800 s)
#   bench/fuzz.sh meshes [SECONDS]   the mesh readers: .vtu, legacy .vtk, STL
# Seeds: every scenario shipped in scenarios/ (parser), tests/fuzz/seeds/
# (meshes; a first byte picks the reader, see tests/fuzz/mesh_reader_fuzz.cpp)
# and the earlier findings in tests/fuzz/findings/.
# The corpus grows in build-fuzz/corpus-TARGET; crashes, hangs and their
# inputs land in build-fuzz/findings-TARGET, the log in build-fuzz/fuzz-TARGET.log.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
target=${1:-}
seconds=${2:-1800}
build=$here/build-fuzz
jobs=${GFEM_JOBS:-$(nproc)}

case "$target" in
  parser) binary=gfem_fuzz_scenario_parser; max_len=8192 ;;
  meshes) binary=gfem_fuzz_mesh_readers; max_len=16384 ;;
  *) echo "usage: bench/fuzz.sh parser|meshes [SECONDS]" >&2; exit 2 ;;
esac

command -v clang++ >/dev/null || { apt-get update -qq && apt-get install -y -qq clang libclang-rt-14-dev; }
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGFEM_FUZZ=ON \
  -DGFEM_BUILD_TESTS=OFF
cmake --build "$build" -j "$jobs" --target "$binary"

corpus=$build/corpus-$target
findings=$build/findings-$target
mkdir -p "$corpus" "$findings"
if [ "$target" = parser ]; then
  find "$here/scenarios" -name '*.toml' -exec cp {} "$corpus/" \;
else
  # The selector byte: 0 .vtu, 1 .vtk, 2 .stl (its value modulo 3).
  for seed in "$here"/tests/fuzz/seeds/*; do
    case "$seed" in
      *.vtu) selector='\x00' ;;
      *.vtk) selector='\x01' ;;
      *.stl) selector='\x02' ;;
      *) continue ;;
    esac
    { printf "$selector"; cat "$seed"; } > "$corpus/seed-$(basename "$seed")"
  done
  # Earlier findings, selector byte included: each must now read or be refused.
  cp "$here"/tests/fuzz/findings/mesh-* "$corpus/"
fi
# VTK's own leaks on broken files are suppressed for the mesh readers
# (tests/fuzz/vtk-leaks.supp says why); the parser target suppresses nothing.
lsan_options=""
[ "$target" = meshes ] && lsan_options="suppressions=$here/tests/fuzz/vtk-leaks.supp:print_suppressions=0"
cd "$findings"
LSAN_OPTIONS=$lsan_options UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  "$build/tests/fuzz/$binary" "$corpus" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 2>&1 | tee "$build/fuzz-$target.log"
