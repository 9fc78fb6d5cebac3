#include "solver/structure/structural_dofs.hpp"

#include <string>

#include "solver/elements/element_kinds.hpp"

namespace gfem {

StructuralDofs structural_dofs(const Model& model) {
  const std::size_t nodes = model.nodes.size();
  StructuralDofs dofs;
  dofs.carried.assign(kNodeDofs * nodes, 0);
  for_each_element_kind([&]<class Kind>() {
    const auto& arrays = model.elements.of<Kind>();
    const int per_corner = Kind::rotational ? 6 : 3;
    for (std::size_t e = 0; e < arrays.size(); ++e)
      for (std::uint32_t node : arrays.nodes[e])
        for (int k = 0; k < per_corner; ++k) dofs.carried[kNodeDofs * node + k] = 1;
  });
  dofs.unknown_of.assign(kNodeDofs * nodes, -1);
  for (std::size_t d = 0; d < kNodeDofs * nodes; ++d) {
    const bool fixed = (model.nodes.fixed[d / kNodeDofs] >> (d % kNodeDofs)) & 1u;
    if (!dofs.carried[d] || fixed) continue;
    dofs.unknown_of[d] = dofs.count();
    dofs.full_of.push_back(static_cast<int>(d));
  }
  return dofs;
}

std::string describe_dof(const Model& model, int full_dof) {
  static constexpr const char* kWhat[kNodeDofs] = {"x translation", "y translation", "z translation",
                                                   "rotation about x", "rotation about y", "rotation about z"};
  const auto node = static_cast<std::size_t>(full_dof / kNodeDofs);
  return "node " + std::to_string(node) + " (global id " + std::to_string(model.nodes.id[node]) + "), " +
         kWhat[full_dof % kNodeDofs];
}

}  // namespace gfem
