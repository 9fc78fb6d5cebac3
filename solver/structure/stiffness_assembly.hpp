#pragma once
// The stiffness and the lumped mass of a model's finite elements for the
// static and modal analyses: every element kind's own stiffness
// (Kind::stiffness, the same element the explicit kernel steps) summed over
// the node store's DOFs.
#include <Eigen/Core>
#include <Eigen/Sparse>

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

// K_full u on every full DOF, element by element (the reactions of a static
// solution need it only where the unknowns' block has no rows).
Eigen::VectorXd stiffness_times(const Model& model, const Eigen::VectorXd& full_displacement);

// The lumped mass of each unknown: the node's mass (kg) for translations,
// its rotary inertia (kg m2) for rotations, as the explicit run uses them.
Eigen::VectorXd lumped_mass(const Model& model, const StructuralDofs& dofs);

}  // namespace gfem
