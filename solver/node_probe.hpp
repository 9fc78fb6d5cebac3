#pragma once
// A mesh node, or a named set of them, whose history a run writes to its own
// table ([[probe]], docs/scenarios.md "Output"): probe_node_<mesh>_<n>.csv
// for a node, probe_set_<mesh>_<set>.csv for a node set. The scenario reader
// picks the nodes, the run output writes their rows.
#include <cstdint>
#include <string>
#include <vector>

#include "solver/vec3.hpp"

namespace gfem {

struct NodeProbe {
  std::string mesh;             // the [[shell_mesh]] or [[solid_mesh]] name
  std::uint32_t mesh_node = 0;  // a node probe: its index among that mesh's nodes (the n of the file name)
  std::uint32_t node = 0;       // a node probe: its NodeStore index
  Vec3 start = Vec3::Zero();    // m, its place in the scenario: displacements are measured from it
  // A set probe: the set's name and its NodeStore indices (sorted), with
  // their places in the scenario; empty for a node probe.
  std::string node_set;
  std::vector<std::uint32_t> set_nodes;
  std::vector<Vec3> set_starts;

  bool is_set() const { return !set_nodes.empty(); }
  std::string file_name() const {
    return is_set() ? "probe_set_" + mesh + "_" + node_set + ".csv"
                    : "probe_node_" + mesh + "_" + std::to_string(mesh_node) + ".csv";
  }
};

}  // namespace gfem
