#pragma once
// Small-displacement linear stiffness of a shell mesh and a static solve,
// built from the same strain operator and material matrix as the explicit
// kernel (shell_quad.hpp). DOF 6 node + k: k = 0-2 translations, 3-5 rotations
// (global frame), the NodeStore's DofMask bits.
#include <vector>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include "solver/material.hpp"
#include "solver/node_store.hpp"
#include "solver/elements/shell_elements.hpp"

namespace gfem {

// Default drilling regulariser of the static solve: k_d = 1e-6 G t A on each
// corner's theta_z - (membrane in-plane rotation), local frame, on top of the
// element's own drilling stiffness (one point, mean theta_z: it leaves three
// corner drilling modes per element free, which a flat mesh does not tie
// together). Zero work in rigid motion, only there to make K non-singular;
// the explicit kernel does not need it (rotary inertia), pass 0 to compare
// with the kernel (docs/shells.md).
inline constexpr double kShellDrillingFraction = 1e-6;

// One element's K on the positions in nodes, global frame (24 x 24, DOF
// 6 a + k for corner a). Throws std::invalid_argument for a degenerate or
// non-convex element.
Eigen::Matrix<double, 24, 24> shell_element_stiffness(const ShellElements& shells, std::size_t element,
                                                      const std::vector<Material>& materials, const NodeStore& nodes,
                                                      double drilling_fraction = kShellDrillingFraction);

// The drilling regulariser alone, k_d = drilling_fraction G t A on each
// corner's theta_z - omega, global frame (24 x 24): what the modal analysis
// adds on top of the static one's (solver/structure/modal_stiffness.hpp).
// Zero for a degenerate element (shell_element_stiffness names it).
Eigen::Matrix<double, 24, 24> shell_drilling_regulariser(const ShellElements& shells, std::size_t element,
                                                         const std::vector<Material>& materials,
                                                         const NodeStore& nodes, double drilling_fraction);

// K of a shell mesh on the positions in nodes (6 n x 6 n, N/m, N, N m per rad).
Eigen::SparseMatrix<double> shell_stiffness(const ShellElements& shells, const std::vector<Material>& materials,
                                            const NodeStore& nodes,
                                            double drilling_fraction = kShellDrillingFraction);

// Solves K u = F on the free DOFs (DofMask of nodes; fixed DOFs get u = 0)
// with SimplicialLDLT. Throws std::runtime_error naming the problem if the
// factorisation fails or a pivot is not positive (a mechanism).
Eigen::VectorXd shell_static_solve(const Eigen::SparseMatrix<double>& stiffness, const NodeStore& nodes,
                                   const Eigen::VectorXd& load);

}  // namespace gfem
