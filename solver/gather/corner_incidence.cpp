#include "solver/gather/corner_incidence.hpp"

#include <algorithm>

namespace gfem {

void add_point_loads(NodeStore& nodes, const std::vector<Model::PointLoad>& loads, std::size_t begin, std::size_t end) {
  auto it = std::lower_bound(loads.begin(), loads.end(), begin,
                             [](const Model::PointLoad& l, std::size_t v) { return l.node < v; });
  for (; it != loads.end() && it->node < end; ++it) {
    nodes.force[it->node] += it->force;
    nodes.torque[it->node] += it->moment;
  }
}

}  // namespace gfem
