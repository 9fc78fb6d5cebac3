#pragma once
// What [analysis] geometry = "nonlinear" may set (docs/scenarios.md,
// "[analysis]"). Plain data, shared by the scenario reader and the solver.
namespace gfem {

struct NonlinearStaticSettings {
  int load_steps = 10;       // equal steps of the load factor to 1
  double tolerance = 1e-8;   // converged when |R(u) - lambda F| / |F| <= this
  int max_iterations = 20;   // Newton corrections per step before it has failed
};

}  // namespace gfem
