#pragma once
// A symmetric positive definite factorisation of the unknowns' stiffness
// that also gives its pivots, so that a mechanism is named instead of solved:
// CHOLMOD's supernodal LL^T (SuiteSparse, through Eigen/CholmodSupport) or
// Eigen's SimplicialLDLT.
#include <memory>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include "solver/structure/static_solve.hpp"

namespace gfem {

class SparseFactor {
 public:
  virtual ~SparseFactor() = default;
  // False when the factorisation broke down (a pivot not positive).
  virtual bool factor(const Eigen::SparseMatrix<double>& k) = 0;
  // Per unknown, in the matrix's own order: its pivot (D of LDL^T, L_ii^2 of
  // LL^T). Where the factorisation broke down, the DOF it stopped at is 0.
  virtual Eigen::VectorXd pivots() const = 0;
  virtual Eigen::VectorXd solve(const Eigen::VectorXd& f) const = 0;
};

std::unique_ptr<SparseFactor> make_sparse_factor(SparseSolver solver);

}  // namespace gfem
