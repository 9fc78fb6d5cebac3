#pragma once
// The linear static analysis K u = F (docs/architecture.md, "Structural
// analyses"): the load of the model as it stands, the stiffness of its
// unknowns, a sparse Cholesky factorisation, and the checks that keep a
// singular model from giving a garbage answer: unsupported parts first
// (exact, from the connectivity), then the factorisation's pivots, then the
// residual.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solver/model.hpp"
#include "solver/structure/structural_dofs.hpp"

namespace gfem {

// The load on every full DOF (6 per node; N, N m): point loads and moments,
// gravity on the lumped masses of element nodes, and each kind's own surface
// loads (Kind::pressure_loads) on the nodes' present positions.
Eigen::VectorXd static_load(const Model& model);

// A connected set of finite elements (sharing nodes) none of whose nodes has
// a support: it can move as a rigid body.
struct UnsupportedPart {
  std::uint32_t first_node = 0;  // its lowest node index
  std::uint32_t node_count = 0;
};
std::vector<UnsupportedPart> unsupported_parts(const Model& model);
// How a message names a part ("mesh 'liner' (1200 nodes)"); without one,
// by its lowest node and its node count.
using PartNamer = std::function<std::string(const UnsupportedPart&)>;

// The model cannot be solved as it is supported (bad input, exit 2): an
// unsupported part, or free DOFs the supports leave as a mechanism. The
// message names them.
class StaticModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class SparseSolver { cholmod, simplicial_ldlt };
const char* solver_name(SparseSolver solver);
SparseSolver default_sparse_solver();  // the faster on the hopper's shells (bench/RESULTS.md)

struct StaticSolution {
  Eigen::VectorXd displacement;  // per full DOF (m, rad); 0 on supported and uncarried DOFs
  Eigen::VectorXd load;          // per full DOF, F (N, N m)
  Eigen::VectorXd reaction;      // per full DOF, K u - F on supported carried DOFs, else 0 (N, N m)
  int unknowns = 0;
  SparseSolver solver = SparseSolver::cholmod;
  double relative_residual = 0.0;  // |K u - F| / |F| over the unknowns
  double assemble_s = 0.0, factor_s = 0.0, solve_s = 0.0;  // wall seconds
};

// Largest |K u - F| / |F| a solution may leave (a failed solve beyond it).
inline constexpr double kStaticResidualLimit = 1e-8;

// Solves K u = F for the model's unknowns. Throws StaticModelError for a
// model that has no unique answer (naming every unsupported part by name_part), std::invalid_argument (the kind's
// message) for a degenerate element, std::runtime_error when the residual
// is above kStaticResidualLimit.
StaticSolution solve_static(const Model& model, SparseSolver solver = default_sparse_solver(),
                            const PartNamer& name_part = {});

// Each element's state (Kind::linear_state) from the full-DOF displacement
// of a static solution, on the nodes' present (undeformed) positions.
void set_linear_states(Model& model, const Eigen::VectorXd& displacement);

}  // namespace gfem
