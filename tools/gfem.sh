#!/usr/bin/env bash
# Set-up, build and the two entry points of README.md:
#   tools/gfem.sh demo   install what is missing, build Release, run the paper's hopper filling
#   tools/gfem.sh test   install what is missing, build Release, run the whole test suite
# Runs on a fresh Debian 12 machine as root (or with sudo available).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${GFEM_BUILD_DIR:-$here/build}
jobs=${GFEM_JOBS:-$(nproc)}

packages=(cmake g++ make ccache libtbb-dev libeigen3-dev libspectra-dev catch2 libtomlplusplus-dev libcli11-dev libfmt-dev zlib1g-dev libvtk9-dev libosmesa6-dev libgmsh-dev libsuitesparse-dev)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "gfem.sh: installing ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq "${missing[@]}"
}

build() {
  source "$here/tools/compiler-cache.sh"
  cmake -S "$here" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${compiler_cache_args[@]}"
  cmake --build "$build_dir" -j "$jobs"
}

case "${1:-}" in
  demo)
    install_missing
    build
    "$build_dir/app/gfem" run "$here/scenarios/hopper.toml" --out "$here/out/hopper"
    ;;
  test)
    install_missing
    build
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
    ;;
  *)
    echo "usage: tools/gfem.sh demo|test" >&2
    exit 2
    ;;
esac
