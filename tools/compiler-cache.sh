# Sourced by the build scripts: use ccache when it is installed, so that a
# second build of the same sources (another build folder, another clone of
# the repository, CI after a local run) reuses the objects of the first.
# CCACHE_BASEDIR makes the paths on the compile lines relative to the clone
# and CCACHE_NOHASHDIR leaves the working directory out of the hash, so a
# clone in another place hits the cache too; the price is that the debug
# information of a reused object names the folder it was first built in.
# GFEM_CCACHE=0 turns it off. Sets compiler_cache_args for cmake.
compiler_cache_args=()
if [ "${GFEM_CCACHE:-1}" != 0 ] && command -v ccache > /dev/null; then
  export CCACHE_BASEDIR="$here" CCACHE_NOHASHDIR=true
  compiler_cache_args=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
