#include "solver/structure/sparse_factor.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <limits>

namespace gfem {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Eigen keeps CHOLMOD's factor protected; its diagonal is read as Eigen's
// own logDeterminant reads it.
class CholmodFactor final : public SparseFactor, private Eigen::CholmodSupernodalLLT<SparseMatrix> {
 public:
  CholmodFactor() { cholmod().print = 0; }  // a breakdown is reported by the caller, naming DOFs
  bool factor(const SparseMatrix& k) override {
    compute(k);
    return info() == Eigen::Success;
  }
  Eigen::VectorXd pivots() const override {
    const cholmod_factor& f = *m_cholmodFactor;
    const auto n = static_cast<Eigen::Index>(f.n);
    Eigen::VectorXd permuted = Eigen::VectorXd::Zero(n);
    const auto* x = static_cast<const double*>(f.x);
    if (f.is_super) {
      const auto* super = static_cast<const int*>(f.super);
      const auto* pi = static_cast<const int*>(f.pi);
      const auto* px = static_cast<const int*>(f.px);
      for (std::size_t s = 0; s < f.nsuper; ++s) {
        const int rows = pi[s + 1] - pi[s];
        for (int c = 0; c < super[s + 1] - super[s]; ++c) permuted[super[s] + c] = x[px[s] + c * (rows + 1)];
      }
    } else {
      const auto* p = static_cast<const int*>(f.p);
      for (Eigen::Index j = 0; j < n; ++j) permuted[j] = x[p[j]];
    }
    // Columns from the one the factorisation stopped at hold no pivot.
    for (auto j = static_cast<Eigen::Index>(f.minor); j < n; ++j) permuted[j] = 0.0;
    const auto* perm = static_cast<const int*>(f.Perm);
    Eigen::VectorXd out(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = f.is_ll ? permuted[j] * permuted[j] : permuted[j];
      out[perm ? perm[j] : j] = d;
    }
    return out;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& f) const override {
    return Eigen::CholmodSupernodalLLT<SparseMatrix>::solve(f);
  }
};

class LdltFactor final : public SparseFactor {
 public:
  bool factor(const SparseMatrix& k) override {
    ldlt_.compute(k);
    if (ldlt_.info() != Eigen::Success) return false;
    const Eigen::VectorXd d = pivots();
    return (d.array() > 0.0).all();
  }
  Eigen::VectorXd pivots() const override {
    const Eigen::VectorXd permuted = ldlt_.vectorD();
    // P A P^T = L D L^T: row i of P A P^T is row perm[i]^-1 of A.
    const auto& p = ldlt_.permutationP().indices();
    Eigen::VectorXd out(permuted.size());
    for (Eigen::Index j = 0; j < permuted.size(); ++j) out[j] = permuted[p[j]];
    return out;
  }
  Eigen::VectorXd solve(const Eigen::VectorXd& f) const override { return ldlt_.solve(f); }

 private:
  Eigen::SimplicialLDLT<SparseMatrix> ldlt_;
};

}  // namespace

std::unique_ptr<SparseFactor> make_sparse_factor(SparseSolver solver) {
  switch (solver) {
    case SparseSolver::cholmod: return std::make_unique<CholmodFactor>();
    case SparseSolver::simplicial_ldlt: return std::make_unique<LdltFactor>();
  }
  return nullptr;
}

}  // namespace gfem
