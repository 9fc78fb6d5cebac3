#include "solver/structure/modal_solve.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>
#include <numeric>
#include <vector>

#include "solver/elements/element_kinds.hpp"
#include "solver/structure/modal_stiffness.hpp"
#include "solver/structure/stiffness_assembly.hpp"

namespace gfem {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// y = (A - sigma I)^-1 x for A = M^-1/2 K M^-1/2, as
// M^1/2 (K - sigma M)^-1 M^1/2 x: one sparse LDL^T of K - sigma M, no
// scaled copy of K. The operator interface of Spectra's SymEigsShiftSolver.
class ShiftInvertOperator {
 public:
  using Scalar = double;
  ShiftInvertOperator(const SparseMatrix& stiffness, const Eigen::VectorXd& mass)
      : stiffness_(stiffness), mass_(mass), root_mass_(mass.cwiseSqrt()) {}
  Eigen::Index rows() const { return stiffness_.rows(); }
  Eigen::Index cols() const { return stiffness_.cols(); }
  void set_shift(double sigma) {
    std::vector<Eigen::Triplet<double>> diagonal;
    diagonal.reserve(static_cast<std::size_t>(rows()));
    for (Eigen::Index u = 0; u < rows(); ++u) diagonal.emplace_back(u, u, sigma * mass_[u]);
    SparseMatrix shift(rows(), cols());
    shift.setFromTriplets(diagonal.begin(), diagonal.end());
    factor_.compute(SparseMatrix(stiffness_ - shift));
    if (factor_.info() != Eigen::Success)
      throw ModalSolveError(fmt::format("modal analysis: K - sigma M (sigma = {:.6g} 1/s2, {} unknowns) cannot be "
                                        "factorised: a shift on an eigenvalue, or a non-finite stiffness",
                                        sigma, rows()));
  }
  void perform_op(const double* in, double* out) const {
    const Eigen::Map<const Eigen::VectorXd> x(in, rows());
    Eigen::Map<Eigen::VectorXd>(out, rows()) = root_mass_.cwiseProduct(factor_.solve(root_mass_.cwiseProduct(x)));
  }

 private:
  const SparseMatrix& stiffness_;
  const Eigen::VectorXd& mass_;
  Eigen::VectorXd root_mass_;
  Eigen::SimplicialLDLT<SparseMatrix> factor_;
};

double target_omega_squared(const ModalRequest& request) {
  const double omega = 2.0 * std::numbers::pi * request.shift_hz;
  return omega * omega;
}

// The shift, a little below the target: 1e-8 of the largest K_ii / M_ii (a
// lower bound on omega_max^2) keeps K - sigma M positive definite for a
// free body at zero target, and far enough from its rigid modes that the
// factorisation loses no more than 8 digits on them.
double shift_below(const SparseMatrix& stiffness, const Eigen::VectorXd& mass, const ModalRequest& request) {
  const double scale = stiffness.diagonal().cwiseQuotient(mass).cwiseAbs().maxCoeff();
  return target_omega_squared(request) - 1e-8 * scale;
}

// Columns of (values, vectors) of A = M^-1/2 K M^-1/2 taken back to the
// generalised problem: ascending, phi = M^-1/2 psi, largest entry positive.
ModalModes to_modes(const Eigen::VectorXd& values, const Eigen::MatrixXd& vectors, const Eigen::VectorXd& mass,
                    std::string method) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(values.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return values[a] < values[b]; });
  ModalModes modes;
  modes.method = std::move(method);
  modes.omega_squared.resize(values.size());
  modes.shapes.resize(vectors.rows(), values.size());
  const Eigen::VectorXd inverse_root_mass = mass.cwiseSqrt().cwiseInverse();
  for (std::size_t m = 0; m < order.size(); ++m) {
    const auto column = static_cast<Eigen::Index>(m);
    modes.omega_squared[column] = values[order[m]];
    Eigen::VectorXd phi = inverse_root_mass.cwiseProduct(vectors.col(order[m]));
    Eigen::Index largest = 0;
    phi.cwiseAbs().maxCoeff(&largest);
    modes.shapes.col(column) = phi[largest] < 0.0 ? Eigen::VectorXd(-phi) : phi;
  }
  return modes;
}

ModalModes dense_modes(const SparseMatrix& stiffness, const Eigen::VectorXd& mass, const ModalRequest& request) {
  const Eigen::VectorXd inverse_root_mass = mass.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd a = inverse_root_mass.asDiagonal() * Eigen::MatrixXd(stiffness) * inverse_root_mass.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(a);
  if (solver.info() != Eigen::Success)
    throw ModalSolveError(fmt::format("modal analysis: the dense eigensolver did not converge on {} unknowns", a.rows()));
  // The requested number nearest the target (all of them when asked for as many).
  const double target = target_omega_squared(request);
  std::vector<Eigen::Index> nearest(static_cast<std::size_t>(a.rows()));
  std::iota(nearest.begin(), nearest.end(), Eigen::Index{0});
  std::stable_sort(nearest.begin(), nearest.end(), [&](Eigen::Index x, Eigen::Index y) {
    return std::abs(solver.eigenvalues()[x] - target) < std::abs(solver.eigenvalues()[y] - target);
  });
  nearest.resize(std::min(nearest.size(), static_cast<std::size_t>(request.modes)));
  Eigen::VectorXd values(static_cast<Eigen::Index>(nearest.size()));
  Eigen::MatrixXd vectors(a.rows(), values.size());
  for (std::size_t m = 0; m < nearest.size(); ++m) {
    values[static_cast<Eigen::Index>(m)] = solver.eigenvalues()[nearest[m]];
    vectors.col(static_cast<Eigen::Index>(m)) = solver.eigenvectors().col(nearest[m]);
  }
  return to_modes(values, vectors, mass, fmt::format("dense symmetric eigensolver ({} unknowns)", a.rows()));
}

ModalModes lanczos_modes(const SparseMatrix& stiffness, const Eigen::VectorXd& mass, const ModalRequest& request) {
  const Eigen::Index n = stiffness.rows(), wanted = request.modes;
  const Eigen::Index subspace = std::min(n, std::max(2 * wanted + 1, wanted + 20));
  // Spectra keeps the subspace's basis, n x subspace doubles.
  constexpr double kLargestBasisBytes = 4.0 * 1024 * 1024 * 1024;
  if (8.0 * static_cast<double>(n) * static_cast<double>(subspace) > kLargestBasisBytes)
    throw ModalSolveError(fmt::format("modal analysis: {} modes of {} unknowns need a Lanczos basis of {:.1f} GB "
                                      "(n x {} values); ask for fewer modes, or for those near a shift_hz",
                                      wanted, n, 8.0 * double(n) * double(subspace) / 1e9, subspace));
  const double sigma = shift_below(stiffness, mass, request);
  ShiftInvertOperator op(stiffness, mass);
  Spectra::SymEigsShiftSolver<ShiftInvertOperator> solver(op, wanted, subspace, sigma);
  solver.init();
  constexpr double kTolerance = 1e-10;  // Spectra's relative residual of each Ritz value
  const Eigen::Index converged = solver.compute(Spectra::SortRule::LargestMagn, request.max_restarts, kTolerance);
  if (solver.info() != Spectra::CompInfo::Successful || converged < wanted)
    throw ModalSolveError(fmt::format(
        "modal analysis: Spectra's shift-invert Lanczos did not converge: {} of {} modes after {} restarts "
        "({} unknowns, subspace {}, shift {:.6g} 1/s2); ask for fewer modes or another shift_hz",
        converged, wanted, solver.num_iterations(), n, subspace, sigma));
  return to_modes(solver.eigenvalues(), solver.eigenvectors(), mass,
                  fmt::format("shift-invert Lanczos (Spectra) about {:.6g} 1/s2, {} unknowns, subspace {}, {} restarts",
                              sigma, n, subspace, solver.num_iterations()));
}

}  // namespace

ModalModes solve_modes(const SparseMatrix& stiffness, const Eigen::VectorXd& mass, const ModalRequest& request) {
  const Eigen::Index n = stiffness.rows();
  if (n == 0) throw ModalSolveError("modal analysis: the model has no unknowns (no elements, or every DOF supported)");
  if (request.modes < 1) throw ModalSolveError(fmt::format("modal analysis: {} modes asked for", request.modes));
  if (!(request.shift_hz >= 0.0) || !std::isfinite(request.shift_hz))
    throw ModalSolveError(fmt::format("modal analysis: shift_hz = {} (must be finite and >= 0)", request.shift_hz));
  for (Eigen::Index u = 0; u < n; ++u)
    if (!(mass[u] > 0.0))
      throw ModalSolveError(fmt::format("modal analysis: unknown {} has mass {} (every unknown needs a mass)", u, mass[u]));
  if (n < 2 * static_cast<Eigen::Index>(request.modes) + 20) return dense_modes(stiffness, mass, request);
  return lanczos_modes(stiffness, mass, request);
}

double signed_omega_rad_s(double omega_squared) { return std::copysign(std::sqrt(std::abs(omega_squared)), omega_squared); }

double signed_frequency_hz(double omega_squared) { return signed_omega_rad_s(omega_squared) / (2.0 * std::numbers::pi); }

namespace {

// r_d of each translation direction over the unknowns (a row of zeros: a rotation).
Eigen::MatrixX3d rigid_translations(const StructuralDofs& dofs) {
  Eigen::MatrixX3d r = Eigen::MatrixX3d::Zero(dofs.count(), 3);
  for (int u = 0; u < dofs.count(); ++u) {
    const int axis = dofs.full_of[static_cast<std::size_t>(u)] % kNodeDofs;
    if (axis < 3) r(u, axis) = 1.0;
  }
  return r;
}

double element_node_mass(const Model& model) {
  std::vector<bool> counted(model.nodes.size(), false);
  double total = 0.0;
  for_each_element_kind([&]<class Kind>() {
    for (const auto& corners : model.elements.of<Kind>().nodes)
      for (std::uint32_t node : corners)
        if (!counted[node]) {
          counted[node] = true;
          total += model.nodes.mass[node];
        }
  });
  return total;
}

}  // namespace

ModalAnalysis modal_analysis(const Model& model, const ModalRequest& request) {
  ModalAnalysis analysis;
  analysis.dofs = structural_dofs(model);
  const SparseMatrix stiffness = modal_stiffness(model, analysis.dofs);
  const Eigen::VectorXd mass = lumped_mass(model, analysis.dofs);
  analysis.modes = solve_modes(stiffness, mass, request);
  const Eigen::MatrixX3d r = rigid_translations(analysis.dofs);
  const Eigen::MatrixXd& phi = analysis.modes.shapes;
  analysis.participation = phi.transpose() * mass.asDiagonal() * r;
  analysis.mobile_mass = (r.transpose() * mass.asDiagonal() * r).diagonal();
  analysis.element_mass_kg = element_node_mass(model);
  const Eigen::VectorXd rotational = (r.rowwise().sum().array() == 0.0).cast<double>();
  analysis.rotational_share = phi.cwiseAbs2().transpose() * rotational.cwiseProduct(mass);
  return analysis;
}

}  // namespace gfem
