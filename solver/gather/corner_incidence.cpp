#include "solver/gather/corner_incidence.hpp"

#include <algorithm>

#include "solver/core/csr.hpp"

namespace gfem {

void build_corner_incidence(CornerIncidence& incidence, const std::vector<std::array<std::uint32_t, 4>>& element_nodes,
                            std::size_t node_count) {
  build_csr(incidence.start, incidence.entry, node_count, [&](auto&& emit) {
    for (std::uint32_t e = 0; e < element_nodes.size(); ++e)
      for (std::uint32_t k = 0; k < 4; ++k) emit(element_nodes[e][k], 4 * e + k);
  });
}

void add_corner_loads(NodeStore& nodes, const CornerIncidence& incidence, const ShellCornerLoads& loads,
                      std::size_t begin, std::size_t end) {
  for (std::size_t v = begin; v < end; ++v) {
    for (std::uint32_t i = incidence.start[v]; i < incidence.start[v + 1]; ++i) {
      const std::uint32_t e = incidence.entry[i] >> 2, k = incidence.entry[i] & 3u;
      nodes.force[v] += loads.force[e][k];
      nodes.torque[v] += loads.moment[e][k];
    }
  }
}

void add_point_loads(NodeStore& nodes, const std::vector<Model::PointLoad>& loads, std::size_t begin, std::size_t end) {
  auto it = std::lower_bound(loads.begin(), loads.end(), begin,
                             [](const Model::PointLoad& l, std::size_t v) { return l.node < v; });
  for (; it != loads.end() && it->node < end; ++it) {
    nodes.force[it->node] += it->force;
    nodes.torque[it->node] += it->moment;
  }
}

}  // namespace gfem
