#include "paths.hpp"

namespace gfem_test {

const char* gfem_executable() { return GFEM_EXECUTABLE; }
const char* gfem_source_dir() { return GFEM_SOURCE_DIR; }

}  // namespace gfem_test
