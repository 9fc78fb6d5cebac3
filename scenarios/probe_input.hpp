#pragma once
// [[probe]]: mesh nodes whose history the run writes, each to its own
// probe_node_<mesh>_<n>.csv (docs/scenarios.md, "Output").
#include <toml++/toml.h>

#include <string>

#include "scenarios/scenario.hpp"

namespace gfem {

// Reads every [[probe]] into out.probed_nodes, in file order. The meshes are
// read first (out.walls): a probe names one of them and a node of it, by
// index or by the position nearest to it. Refuses an unknown mesh, a node
// out of range and a node probed twice, naming file, line and column.
void read_node_probes(const toml::table& root, const std::string& file, Scenario& out);

}  // namespace gfem
