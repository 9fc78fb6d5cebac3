#pragma once
// The stiffness and the lumped mass of a model's finite elements for the
// static and modal analyses: every element kind's own stiffness
// (Kind::stiffness, the same element the explicit kernel steps) summed over
// the node store's DOFs.
#include <Eigen/Core>
#include <Eigen/Sparse>

#include <vector>

#include "solver/model.hpp"
#include "solver/structure/structural_dofs.hpp"

namespace gfem {

// K over every full DOF (6 per node; rows of DOFs no element carries are
// empty), on the nodes' present positions. N/m, N, N m per rad. Throws
// std::invalid_argument (the kind's message) for a degenerate element.
Eigen::SparseMatrix<double> assemble_stiffness(const Model& model);

// The rows and columns of the unknowns (the supports' DOFs eliminated, u = 0).
Eigen::SparseMatrix<double> unknowns_block(const Eigen::SparseMatrix<double>& full, const StructuralDofs& dofs);

// The same block assembled straight from the elements, without the full K
// (half the work and memory of unknowns_block(assemble_stiffness(model))).
Eigen::SparseMatrix<double> assemble_unknowns_stiffness(const Model& model, const StructuralDofs& dofs);

// Appends an element matrix k (its DOFs corner by corner, per_corner of
// each) to `entries` over the unknowns, the supported DOFs left out; column
// by column, the order every assembly sums them in.
template <class ElementMatrix, class Corners>
void add_unknowns_entries(const ElementMatrix& k, const Corners& corners, int per_corner, const StructuralDofs& dofs,
                          std::vector<Eigen::Triplet<double>>& entries) {
  constexpr int element_dofs = ElementMatrix::RowsAtCompileTime;
  static_assert(element_dofs > 0, "an element matrix of a fixed size");
  int unknown[element_dofs];
  for (int a = 0; a < element_dofs; ++a)
    unknown[a] = dofs.unknown_of[static_cast<std::size_t>(kNodeDofs * corners[a / per_corner] + a % per_corner)];
  for (int b = 0; b < element_dofs; ++b)
    if (unknown[b] >= 0)
      for (int a = 0; a < element_dofs; ++a)
        if (unknown[a] >= 0) entries.emplace_back(unknown[a], unknown[b], k(a, b));
}

// K_full u on every full DOF, element by element (the reactions of a static
// solution need it only where the unknowns' block has no rows).
Eigen::VectorXd stiffness_times(const Model& model, const Eigen::VectorXd& full_displacement);

// The lumped mass of each unknown: the node's mass (kg) for translations,
// its rotary inertia (kg m2) for rotations, as the explicit run uses them.
Eigen::VectorXd lumped_mass(const Model& model, const StructuralDofs& dofs);

}  // namespace gfem
