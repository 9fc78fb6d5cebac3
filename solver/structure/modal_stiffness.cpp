#include "solver/structure/modal_stiffness.hpp"

#include <array>
#include <vector>

#include "solver/elements/shell_kind.hpp"
#include "solver/elements/shell_stiffness.hpp"
#include "solver/structure/stiffness_assembly.hpp"
#include "solver/structure/structural_dofs.hpp"

namespace gfem {

Eigen::SparseMatrix<double> modal_stiffness(const Model& model, const StructuralDofs& dofs) {
  Eigen::SparseMatrix<double> stiffness = assemble_unknowns_stiffness(model, dofs);
  const ShellElements& shells = shell_elements(model);
  if (shells.size() == 0) return stiffness;
  const double extra = kShellModalDrillingFraction - kShellDrillingFraction;  // on top of the static one's
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(shells.size() * 24 * 24);
  for (std::size_t e = 0; e < shells.size(); ++e) {
    const Eigen::Matrix<double, 24, 24> k = shell_drilling_regulariser(shells, e, model.materials, model.nodes, extra);
    const auto& corner = shells.nodes[e];
    std::array<int, 24> unknown;
    for (int a = 0; a < 24; ++a) unknown[a] = dofs.unknown_of[kNodeDofs * corner[a / 6] + a % 6];
    for (int a = 0; a < 24; ++a)
      for (int b = 0; b < 24; ++b)
        if (unknown[a] >= 0 && unknown[b] >= 0) entries.emplace_back(unknown[a], unknown[b], k(a, b));
  }
  Eigen::SparseMatrix<double> drilling(stiffness.rows(), stiffness.cols());
  drilling.setFromTriplets(entries.begin(), entries.end());
  return stiffness + drilling;
}

}  // namespace gfem
