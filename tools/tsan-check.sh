#!/usr/bin/env bash
# ThreadSanitizer check of the parallel stages.
#
# Debian's libtbb is not built with TSan, so TSan cannot see the
# synchronisation inside it and reports races in oneTBB's own task and
# partitioner code. This script builds oneTBB 2021.8 from Debian's source
# package with TBB_SANITIZE=thread (once), builds gfem
# and its tests with -fsanitize=thread against it, and runs the tests that
# exercise the step graph on several threads. Needs deb-src entries for
# bookworm (it adds /etc/apt/sources.list.d/gfem-deb-src.sources if apt has
# none). Takes about 10 minutes on 2 cores the first time; the library is
# kept outside the clone, in ~/.cache/gfem/ (GFEM_TSAN_TBB_DIR to move it),
# under the version of the source package, so that later clones reuse it.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
tbb_version=$(dpkg-query -W -f='${source:Version}' libtbb-dev 2> /dev/null || true)
deps=${GFEM_TSAN_TBB_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/gfem/onetbb-${tbb_version:-unknown}-tsan}
build=$here/build-tsan
jobs=${GFEM_JOBS:-$(nproc)}

if [ ! -f "$deps/install/lib/cmake/TBB/TBBConfig.cmake" ]; then
  mkdir -p "$deps/src"
  if ! grep -rqs "deb-src" /etc/apt/sources.list /etc/apt/sources.list.d/; then
    printf 'Types: deb-src\nURIs: http://deb.debian.org/debian\nSuites: bookworm\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
      > /etc/apt/sources.list.d/gfem-deb-src.sources
    apt-get update -qq
  fi
  (cd "$deps/src" && apt-get source --download-only onetbb)
  tar -C "$deps/src" -xf "$deps"/src/onetbb_*.orig.tar.xz
  cmake -S "$deps"/src/oneTBB-* -B "$deps/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_TEST=OFF \
    -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF -DTBB_SANITIZE=thread -DTBBMALLOC_BUILD=OFF \
    -DCMAKE_INSTALL_PREFIX="$deps/install"
  cmake --build "$deps/build" -j "$jobs"
  cmake --install "$deps/build"
fi

source "$here/tools/compiler-cache.sh"
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGFEM_SANITIZE=thread \
  -DTBB_DIR="$deps/install/lib/cmake/TBB" "${compiler_cache_args[@]}"
cmake --build "$build" -j "$jobs" --target gfem gfem_tests
# The cases: those that run the step graph, its detection and its outputs on
# several threads. The [memory] tests are left to the Release suite
# (tools/asan-check.sh says why), and so are the cases below, several
# minutes each under TSan, whose threaded stages the other cases run too:
# they repeat a run at many restart steps or thread counts to compare bits.
selection=("[determinism]" "[detection]" "[energy]" "[cli]~[memory]" "[scaling]" "[render]~[memory]")
repeats=("a run resumed from a checkpoint ends in the same bits"
  "a run with shell walls resumes from a checkpoint to the same bits on any thread count"
  "a run of spheres on a deforming solid resumes from a checkpoint*"
  "a run with a solid resumed from a checkpoint continues solids.pvd*"
  "contact history and forces follow the ids when the sphere storage is permuted"
  "an elastic frictionless system conserves energy over many collisions"
  "the rubber liner demo writes its stress field as solids.pvd*")
spec=""
for term in "${selection[@]}"; do
  for name in "${repeats[@]}"; do term+="~\"$name\""; done
  spec+="${spec:+,}$term"
done
# One process per core, each with every jobs-th case: a TSan run is mostly
# serial, and the cases take minutes each.
# (Catch2 v2 exits with the number of cases it lists.)
{ "$build/tests/gfem_tests" "$spec" --list-test-names-only || true; } | sed '/^$/d' > "$build/tsan-cases.txt"
cases=$(wc -l < "$build/tsan-cases.txt")
[ "$cases" -gt 0 ] || { echo "tsan-check: no test case matches $spec" >&2; exit 1; }
# No more processes than cases: an empty -f file would run the whole suite.
[ "$jobs" -le "$cases" ] || jobs=$cases
echo "tsan-check: $cases cases in $jobs processes"
# Races reported inside Mesa's llvmpipe (render/) are suppressed: tools/tsan.supp says why.
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$here/tools/tsan.supp"
pids=()
for ((shard = 0; shard < jobs; ++shard)); do
  # -f reads test specs: the characters special in one are escaped.
  awk -v n="$jobs" -v k="$shard" 'NR % n == k' "$build/tsan-cases.txt" | sed 's/[][,~*\\]/\\&/g' \
    > "$build/tsan-cases-$shard.txt"
  "$build/tests/gfem_tests" -f "$build/tsan-cases-$shard.txt" > "$build/tsan-$shard.log" 2>&1 &
  pids+=($!)
done
status=0
for ((shard = 0; shard < jobs; ++shard)); do
  if wait "${pids[$shard]}"; then
    tail -n 2 "$build/tsan-$shard.log"
  else
    status=1
    echo "tsan-check: shard $shard failed ($build/tsan-$shard.log):"
    cat "$build/tsan-$shard.log"
  fi
done
exit $status
