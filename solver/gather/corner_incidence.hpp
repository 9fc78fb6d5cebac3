#pragma once
// CSR map from each node to the element corners on it (element * corners +
// corner), for the gather of element corner loads in a fixed order
// (docs/architecture.md rule 1, the MFEM way: elements write private
// records, the map sums them). One map per element kind.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "solver/core/csr.hpp"
#include "solver/elements/element_kind.hpp"
#include "solver/model.hpp"
#include "solver/node_store.hpp"

namespace gfem {

struct CornerIncidence {
  std::vector<std::uint32_t> start;  // per node, + 1 sentinel
  std::vector<std::uint32_t> entry;  // element * corners + corner, ascending per node
};

template <std::size_t Corners>
void build_corner_incidence(CornerIncidence& incidence,
                            const std::vector<std::array<std::uint32_t, Corners>>& element_nodes,
                            std::size_t node_count) {
  build_csr(incidence.start, incidence.entry, node_count, [&](auto&& emit) {
    for (std::uint32_t e = 0; e < element_nodes.size(); ++e)
      for (std::uint32_t k = 0; k < Corners; ++k) emit(element_nodes[e][k], static_cast<std::uint32_t>(Corners * e + k));
  });
}

// Adds the corner loads to nodes [begin, end): force, and torque where the
// kind has moments (after the contact gather has written them).
template <std::size_t Corners>
void add_corner_loads(NodeStore& nodes, const CornerIncidence& incidence, const CornerLoads<Corners>& loads,
                      std::size_t begin, std::size_t end) {
  const bool moments = !loads.moment.empty();
  for (std::size_t v = begin; v < end; ++v) {
    for (std::uint32_t i = incidence.start[v]; i < incidence.start[v + 1]; ++i) {
      const std::uint32_t e = incidence.entry[i] / Corners, k = incidence.entry[i] % Corners;
      nodes.force[v] += loads.force[e][k];
      if (moments) nodes.torque[v] += loads.moment[e][k];
    }
  }
}

// Adds the constant point loads on nodes [begin, end) (loads sorted by node).
void add_point_loads(NodeStore& nodes, const std::vector<Model::PointLoad>& loads, std::size_t begin, std::size_t end);

}  // namespace gfem
