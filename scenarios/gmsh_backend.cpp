#include "scenarios/gmsh_backend.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <string>

namespace gfem {

namespace {

// The module's path, set by the build (scenarios/CMakeLists.txt).
constexpr const char* kModulePath = GFEM_GMSH_MODULE;

const GmshModule* load_module() {
  // RTLD_LOCAL: Gmsh's libraries stay out of the symbol lookup of the rest
  // of gfem. The handle is never closed: Gmsh's libraries register exit
  // handlers of their own.
  void* handle = dlopen(kModulePath, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw GmshError(fmt::format("cannot load gfem's Gmsh module {}: {} (is libgmsh-dev installed? tools/gfem.sh "
                                "installs it)",
                                kModulePath, why ? why : "unknown error"));
  }
  using Entry = const GmshModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "gfem_gmsh_module"));
  if (!entry) throw GmshError(fmt::format("{} has no gfem_gmsh_module", kModulePath));
  return entry();
}

}  // namespace

const GmshModule& gmsh_module() {
  // Loaded once, then only read: a constant of the process, not state.
  static const GmshModule* const module = load_module();
  return *module;
}

}  // namespace gfem
