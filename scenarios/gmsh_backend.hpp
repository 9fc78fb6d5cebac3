#pragma once
// Gmsh for gfem's scenarios: the module of scenarios/gmsh/ (which alone
// links the Gmsh SDK and owns its process-wide state), loaded on first use.
#include <stdexcept>
#include <utility>

#include "scenarios/gmsh/gmsh_module.hpp"

namespace gfem {

// Gmsh failed, or its module could not be loaded (the message says which).
class GmshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The module, loaded (dlopen) on the first call, kept for the process.
// Throws GmshError when it cannot be loaded.
const GmshModule& gmsh_module();

// Runs a call into the module, its failures as GmshError.
template <class Call>
auto gmsh_call(Call&& call) {
  const GmshModule& module = gmsh_module();
  try {
    return std::forward<Call>(call)(module);
  } catch (const std::runtime_error& e) {
    throw GmshError(e.what());
  }
}

}  // namespace gfem
