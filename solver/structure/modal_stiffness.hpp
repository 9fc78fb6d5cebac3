#pragma once
// The stiffness of the modal analysis: the static one (assemble_stiffness)
// with the shells' corner drilling modes held harder, so that they leave the
// low end of the spectrum to the physical modes (docs/shells.md, "Modal
// analysis and the corner drilling modes").
#include <Eigen/Sparse>

#include "solver/model.hpp"
#include "solver/structure/structural_dofs.hpp"

namespace gfem {

// k_d / (G t A) of the modal analysis's drilling regulariser, on each shell
// corner's theta_z - omega (the static solve's is kShellDrillingFraction =
// 1e-6). With rotary inertia m (A/8 + t^2/12) per node the corner drilling
// modes sit near omega^2 = 32 f G / (rho A) instead of near 0, far above the
// bending modes; the energy it adds to a smooth (physical) mode is of order
// f (h / L)^2 of its membrane energy, and none on a flat plate's bending.
inline constexpr double kShellModalDrillingFraction = 1e-3;

// K of the unknowns, as assemble_unknowns_stiffness, plus the shells'
// regulariser raised from kShellDrillingFraction to
// kShellModalDrillingFraction. Throws std::invalid_argument for a
// degenerate element (the kind's message).
Eigen::SparseMatrix<double> modal_stiffness(const Model& model, const StructuralDofs& dofs);

}  // namespace gfem
