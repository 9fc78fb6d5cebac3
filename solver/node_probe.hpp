#pragma once
// A mesh node whose history a run writes to its own table,
// probe_node_<mesh>_<n>.csv ([[probe]], docs/scenarios.md "Output"): the
// scenario reader picks the node, the run output writes its rows.
#include <cstdint>
#include <string>

#include "solver/vec3.hpp"

namespace gfem {

struct NodeProbe {
  std::string mesh;             // the [[shell_mesh]] or [[solid_mesh]] name
  std::uint32_t mesh_node = 0;  // its index among that mesh's nodes (the n of the file name)
  std::uint32_t node = 0;       // NodeStore index
  Vec3 start = Vec3::Zero();    // m, its place in the scenario: displacements are measured from it

  std::string file_name() const { return "probe_node_" + mesh + "_" + std::to_string(mesh_node) + ".csv"; }
};

}  // namespace gfem
