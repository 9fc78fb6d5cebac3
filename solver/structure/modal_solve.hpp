#pragma once
// Natural modes of a model's finite elements (docs/architecture.md,
// "Structural analyses"; docs/scenarios.md, "Modal analysis"): the lowest
// (or the nearest to a shift) pairs of K phi = omega^2 M phi over the
// unknowns, M the diagonal lumped mass of the dynamic run, K the modal
// stiffness (modal_stiffness.hpp). Spectra's shift-invert Lanczos on the
// symmetric M^-1/2 K M^-1/2, the shift a little below zero (or below
// (2 pi shift_hz)^2), so that a free body's six rigid modes come out as
// they are computed, near 0, and no factorisation meets a singular K.
#include <Eigen/Core>
#include <Eigen/Sparse>
#include <stdexcept>
#include <string>

#include "solver/model.hpp"
#include "solver/structure/structural_dofs.hpp"

namespace gfem {

struct ModalRequest {
  int modes = 10;         // how many pairs
  double shift_hz = 0.0;  // those with omega^2 nearest (2 pi shift_hz)^2; 0: the lowest
  int max_restarts = 1000;  // of the Lanczos iteration, before ModalSolveError
};

// The eigensolver did not converge, or the problem cannot be posed (no
// unknowns, a DOF without mass, a shifted matrix that cannot be factorised).
class ModalSolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ModalModes {
  Eigen::VectorXd omega_squared;  // 1/s2 per mode, ascending, as computed (a rigid mode may come out a hair below 0)
  Eigen::MatrixXd shapes;         // unknowns x modes, mass-normalised: phi^T M phi = 1; largest entry positive
  std::string method;             // how they were found, for the report
};

// K and M over the same unknowns (M > 0 on each). Throws ModalSolveError.
// Below 2 modes + 20 unknowns (where Lanczos's subspace would be the whole
// space) the dense symmetric solver gives them instead.
ModalModes solve_modes(const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass,
                       const ModalRequest& request);

// Frequency of an eigenvalue, signed: -sqrt(-omega^2) / 2 pi for one computed
// below zero (a rigid mode's round-off), so that the table hides nothing.
double signed_frequency_hz(double omega_squared);
double signed_omega_rad_s(double omega_squared);

// The modes of a model and what each carries.
struct ModalAnalysis {
  StructuralDofs dofs;
  ModalModes modes;
  // Gamma_d = phi^T M r_d per mode (column d = x, y, z), r_d the unit rigid
  // translation along d of every unknown: effective mass Gamma_d^2 (kg).
  Eigen::MatrixX3d participation;
  // r_d^T M r_d (kg): the mass that moves along d when the unsupported nodes
  // translate along d, the sum of Gamma_d^2 over all modes.
  Eigen::Vector3d mobile_mass = Eigen::Vector3d::Zero();
  double element_mass_kg = 0.0;  // of every finite-element node, supported or not
  // Per mode, the share of phi^T M phi in the rotations (0..1): a physical
  // shell mode has little; a spurious drilling mode almost all.
  Eigen::VectorXd rotational_share;
};

// Assembles K (modal_stiffness) and M (lumped_mass) on the nodes' present
// positions and solves. Throws ModalSolveError, or std::invalid_argument for
// a degenerate element.
ModalAnalysis modal_analysis(const Model& model, const ModalRequest& request);

}  // namespace gfem
