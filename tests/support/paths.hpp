#pragma once
// Where the tests find the program they run and the repository's files.
// Functions, not macros: the paths are compiled into paths.cpp alone, so the
// other test files' compile lines carry no absolute path, and a compiler
// cache (ccache, tools/gfem.sh) reuses their objects across clones.
namespace gfem_test {

const char* gfem_executable();  // the gfem program of this build
const char* gfem_source_dir();  // the repository's root

}  // namespace gfem_test
