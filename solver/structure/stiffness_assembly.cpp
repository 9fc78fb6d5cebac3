#include "solver/structure/stiffness_assembly.hpp"

#include <array>
#include <vector>

#include "solver/elements/element_kinds.hpp"

namespace gfem {

Eigen::SparseMatrix<double> assemble_stiffness(const Model& model) {
  std::vector<Eigen::Triplet<double>> entries;
  for_each_element_kind([&]<class Kind>() {
    const auto& arrays = model.elements.of<Kind>();
    constexpr int per_corner = Kind::rotational ? 6 : 3;
    constexpr int element_dofs = static_cast<int>(Kind::corners) * per_corner;
    entries.reserve(entries.size() + arrays.size() * element_dofs * element_dofs);
    for (std::size_t e = 0; e < arrays.size(); ++e) {
      const ElementStiffness<Kind::corners, Kind::rotational> k = Kind::stiffness(arrays, e, model.materials, model.nodes);
      const auto& corner = arrays.nodes[e];
      for (int a = 0; a < element_dofs; ++a)
        for (int b = 0; b < element_dofs; ++b)
          entries.emplace_back(kNodeDofs * static_cast<int>(corner[a / per_corner]) + a % per_corner,
                               kNodeDofs * static_cast<int>(corner[b / per_corner]) + b % per_corner, k(a, b));
    }
  });
  const auto dofs = static_cast<Eigen::Index>(kNodeDofs * model.nodes.size());
  Eigen::SparseMatrix<double> stiffness(dofs, dofs);
  stiffness.setFromTriplets(entries.begin(), entries.end());
  return stiffness;
}

Eigen::SparseMatrix<double> assemble_unknowns_stiffness(const Model& model, const StructuralDofs& dofs) {
  std::vector<Eigen::Triplet<double>> entries;
  for_each_element_kind([&]<class Kind>() {
    const auto& arrays = model.elements.of<Kind>();
    constexpr int per_corner = Kind::rotational ? 6 : 3;
    constexpr int element_dofs = static_cast<int>(Kind::corners) * per_corner;
    entries.reserve(entries.size() + arrays.size() * element_dofs * element_dofs);
    for (std::size_t e = 0; e < arrays.size(); ++e)
      add_unknowns_entries(Kind::stiffness(arrays, e, model.materials, model.nodes), arrays.nodes[e], per_corner, dofs,
                           entries);
  });
  Eigen::SparseMatrix<double> block(dofs.count(), dofs.count());
  block.setFromTriplets(entries.begin(), entries.end());
  return block;
}

Eigen::VectorXd stiffness_times(const Model& model, const Eigen::VectorXd& u) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(u.size());
  for_each_element_kind([&]<class Kind>() {
    const auto& arrays = model.elements.of<Kind>();
    constexpr int per_corner = Kind::rotational ? 6 : 3;
    for (std::size_t e = 0; e < arrays.size(); ++e) {
      ElementDisplacement<Kind::corners, Kind::rotational> local;
      for (std::size_t a = 0; a < Kind::corners; ++a)
        local.template segment<per_corner>(per_corner * static_cast<Eigen::Index>(a)) =
            u.segment<per_corner>(kNodeDofs * static_cast<Eigen::Index>(arrays.nodes[e][a]));
      const ElementDisplacement<Kind::corners, Kind::rotational> f =
          Kind::stiffness(arrays, e, model.materials, model.nodes) * local;
      for (std::size_t a = 0; a < Kind::corners; ++a)
        out.segment<per_corner>(kNodeDofs * static_cast<Eigen::Index>(arrays.nodes[e][a])) +=
            f.template segment<per_corner>(per_corner * static_cast<Eigen::Index>(a));
    }
  });
  return out;
}

Eigen::SparseMatrix<double> unknowns_block(const Eigen::SparseMatrix<double>& full, const StructuralDofs& dofs) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(full.nonZeros()));
  for (Eigen::Index col = 0; col < full.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(full, col); it; ++it) {
      const int row = dofs.unknown_of[static_cast<std::size_t>(it.row())];
      const int column = dofs.unknown_of[static_cast<std::size_t>(it.col())];
      if (row >= 0 && column >= 0) entries.emplace_back(row, column, it.value());
    }
  Eigen::SparseMatrix<double> block(dofs.count(), dofs.count());
  block.setFromTriplets(entries.begin(), entries.end());
  return block;
}

Eigen::VectorXd lumped_mass(const Model& model, const StructuralDofs& dofs) {
  Eigen::VectorXd mass(dofs.count());
  for (int u = 0; u < dofs.count(); ++u) {
    const int full = dofs.full_of[static_cast<std::size_t>(u)];
    const auto node = static_cast<std::size_t>(full / kNodeDofs);
    mass[u] = full % kNodeDofs < 3 ? model.nodes.mass[node] : model.nodes.rotary_inertia[node];
  }
  return mass;
}

}  // namespace gfem
