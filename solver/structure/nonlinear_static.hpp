#pragma once
// The geometrically nonlinear static analysis R(u) = lambda F
// (docs/scenarios.md, "[analysis]"; docs/architecture.md, "Structural
// analyses"): the load in equal steps of the load factor lambda, Newton
// iterations in each on the consistent tangent dR/du. R is the explicit
// kernel's own internal force (tet_internal_forces) at x = X + u, so it is a
// function of u alone only for the total formulations: tetrahedra of
// formulation almansi (and linear, whose R is K u). Shells (a rate form)
// and updated_lagrangian tetrahedra have none and are refused.
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "solver/model.hpp"
#include "solver/structure/nonlinear_static_settings.hpp"
#include "solver/structure/static_solve.hpp"

namespace gfem {

// One Newton iterate: the residual |R(u) - lambda F| / |F| over the unknowns
// before the iteration's correction (iteration 0: the step's first guess,
// the previous step's answer).
struct NewtonIterate {
  int step = 0;  // 1..load_steps
  double load_factor = 0.0;
  int iteration = 0;
  double relative_residual = 0.0;
};
using NewtonObserver = std::function<void(const NewtonIterate&)>;
// How a message names tetrahedron e ("tetrahedron 17 of mesh 'bar'").
using ElementNamer = std::function<std::string(std::size_t element)>;

struct NonlinearStaticSolution : StaticSolution {
  std::vector<NewtonIterate> history;  // every iterate, in order
  double load_factor = 0.0;            // reached: 1 for a converged solution
};

// A run that went wrong (exit 3): Newton did not converge in max_iterations,
// an element inverted, the tangent became singular, or the residual is not
// finite. The message names the load factor reached (the last converged
// step's) and where it failed.
class NonlinearStaticFailure : public std::runtime_error {
 public:
  NonlinearStaticFailure(const std::string& what, double load_factor_reached)
      : std::runtime_error(what), load_factor_reached(load_factor_reached) {}
  double load_factor_reached;
};

// Why the model has no R(u) (shells, updated_lagrangian tetrahedra), or ""
// when it has one.
std::string nonlinear_static_refusal(const Model& model);

// Solves R(u) = F in settings.load_steps steps of lambda. Throws
// StaticModelError as solve_static does (an unsupported part, a mechanism
// of the initial tangent, no R(u)), NonlinearStaticFailure when the
// iterations fail. The reaction is R(u) - F on supported carried DOFs.
NonlinearStaticSolution solve_nonlinear_static(const Model& model, const NonlinearStaticSettings& settings,
                                               const PartNamer& name_part = {}, const NewtonObserver& observe = {},
                                               const ElementNamer& name_element = {});

// The full-DOF internal force R(u) of every tetrahedron (N; the kernel's
// force at x = X + u, sign turned: the force the elements exert back), and
// the tally of elements that failed. Sets each element's stress.
Eigen::VectorXd tet_internal_force(const Model& model, TetElements& tets, const Eigen::VectorXd& displacement,
                                   ElementTally& tally);

// Each tetrahedron's state (stress) at the full-DOF displacement: the
// kernel's almansi (or linear) stress at x = X + u.
void set_nonlinear_states(Model& model, const Eigen::VectorXd& displacement);

}  // namespace gfem
