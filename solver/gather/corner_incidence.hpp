#pragma once
// CSR map from each node to the element corners on it (element * 4 +
// corner), for the gather of element corner loads in a fixed order
// (docs/architecture.md rule 1, the MFEM way: elements write private
// records, the map sums them).
#include <array>
#include <cstdint>
#include <vector>

#include "solver/model.hpp"
#include "solver/node_store.hpp"
#include "solver/elements/shell_quad.hpp"

namespace gfem {

struct CornerIncidence {
  std::vector<std::uint32_t> start;  // per node, + 1 sentinel
  std::vector<std::uint32_t> entry;  // element * 4 + corner, ascending per node
};

void build_corner_incidence(CornerIncidence& incidence, const std::vector<std::array<std::uint32_t, 4>>& element_nodes,
                            std::size_t node_count);

// Adds the corner loads to nodes [begin, end): force and torque (after the
// contact gather has written them).
void add_corner_loads(NodeStore& nodes, const CornerIncidence& incidence, const ShellCornerLoads& loads,
                      std::size_t begin, std::size_t end);

// Adds the constant point loads on nodes [begin, end) (loads sorted by node).
void add_point_loads(NodeStore& nodes, const std::vector<Model::PointLoad>& loads, std::size_t begin, std::size_t end);

}  // namespace gfem
