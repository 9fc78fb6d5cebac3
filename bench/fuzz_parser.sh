#!/usr/bin/env bash
# Fuzzes the scenario parser with libFuzzer (+ ASan, UBSan) for a given time.
#   bench/fuzz_parser.sh [SECONDS]     (default 1800)
# Seeds: every scenario shipped in scenarios/. The corpus grows in
# build-fuzz/corpus; crashes, hangs and their inputs land in build-fuzz/findings.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-1800}
build=$here/build-fuzz
jobs=${GFEM_JOBS:-$(nproc)}

command -v clang++ >/dev/null || { apt-get update -qq && apt-get install -y -qq clang libclang-rt-14-dev; }
CC=clang CXX=clang++ cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGFEM_FUZZ=ON \
  -DGFEM_BUILD_TESTS=OFF
cmake --build "$build" -j "$jobs" --target gfem_fuzz_scenario_parser

mkdir -p "$build/corpus" "$build/findings"
find "$here/scenarios" -name '*.toml' -exec cp {} "$build/corpus/" \;
cd "$build/findings"
UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  "$build/tests/fuzz/gfem_fuzz_scenario_parser" "$build/corpus" -max_total_time="$seconds" -timeout=10 \
  -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 2>&1 | tee "$build/fuzz.log"
