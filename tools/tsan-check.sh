#!/usr/bin/env bash
# ThreadSanitizer check of the parallel stages.
#
# Debian's libtbb is not built with TSan, so TSan cannot see the
# synchronisation inside it and reports races in oneTBB's own task and
# partitioner code. This script builds oneTBB 2021.8 from Debian's source
# package with TBB_SANITIZE=thread (once, into build-tsan-deps/), builds gfem
# and its tests with -fsanitize=thread against it, and runs the tests that
# exercise the step graph on several threads. Needs deb-src entries for
# bookworm (it adds /etc/apt/sources.list.d/gfem-deb-src.sources if apt has
# none). Takes about 10 minutes on 2 cores the first time.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
deps=$here/build-tsan-deps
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

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGFEM_SANITIZE=thread \
  -DTBB_DIR="$deps/install/lib/cmake/TBB"
cmake --build "$build" -j "$jobs" --target gfem gfem_tests
# Races reported inside Mesa's llvmpipe (render/) are suppressed: tools/tsan.supp says why.
# The [memory] tests are left to the Release suite (tools/asan-check.sh says why).
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$here/tools/tsan.supp" \
  "$build/tests/gfem_tests" "[determinism],[detection],[energy],[cli]~[memory],[scaling],[render]~[memory]"
