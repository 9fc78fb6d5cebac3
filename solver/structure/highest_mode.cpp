#include "solver/structure/highest_mode.hpp"

#include <Spectra/SymEigsSolver.h>
#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "solver/structure/stiffness_assembly.hpp"
#include "solver/structure/structural_dofs.hpp"

namespace gfem {

namespace {

// y = M^-1/2 K M^-1/2 x: Spectra's operator interface for SymEigsSolver.
class ScaledStiffnessProduct {
 public:
  using Scalar = double;
  ScaledStiffnessProduct(const Eigen::SparseMatrix<double>& stiffness, const Eigen::VectorXd& mass)
      : stiffness_(stiffness), inverse_root_mass_(mass.cwiseSqrt().cwiseInverse()) {}
  Eigen::Index rows() const { return stiffness_.rows(); }
  Eigen::Index cols() const { return stiffness_.cols(); }
  void perform_op(const double* in, double* out) const {
    const Eigen::Map<const Eigen::VectorXd> x(in, rows());
    Eigen::Map<Eigen::VectorXd>(out, rows()) =
        inverse_root_mass_.cwiseProduct(stiffness_ * inverse_root_mass_.cwiseProduct(x));
  }

 private:
  const Eigen::SparseMatrix<double>& stiffness_;
  Eigen::VectorXd inverse_root_mass_;
};

}  // namespace

std::optional<HighestMode> highest_mode(const Model& model, int max_unknowns) {
  const StructuralDofs dofs = structural_dofs(model);
  if (dofs.count() < 3 || dofs.count() > max_unknowns) return std::nullopt;
  const Eigen::VectorXd mass = lumped_mass(model, dofs);
  if (!(mass.minCoeff() > 0.0)) return std::nullopt;
  const Eigen::SparseMatrix<double> stiffness = assemble_unknowns_stiffness(model, dofs);
  ScaledStiffnessProduct op(stiffness, mass);
  const Eigen::Index subspace = std::min<Eigen::Index>(dofs.count(), 40);
  Spectra::SymEigsSolver<ScaledStiffnessProduct> solver(op, 1, subspace);
  solver.init();
  // The top of a mesh's spectrum is a cluster (many elements alike): the
  // value converges long before the vector, and a step needs the value.
  constexpr Eigen::Index kMaxRestarts = 2000;
  constexpr double kTolerance = 1e-6;
  solver.compute(Spectra::SortRule::LargestAlge, kMaxRestarts, kTolerance);
  if (solver.info() != Spectra::CompInfo::Successful) return std::nullopt;
  HighestMode mode;
  mode.omega_rad_s = std::sqrt(solver.eigenvalues()[0]);
  mode.unknowns = dofs.count();
  mode.method = fmt::format("Lanczos (Spectra) on M^-1/2 K M^-1/2, {} unknowns, {} restarts", dofs.count(),
                            solver.num_iterations());
  return mode;
}

}  // namespace gfem
