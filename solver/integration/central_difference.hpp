#pragma once
// Central-difference update of Wang et al. (2006), eq. 23, with mass-
// proportional damping C = alpha M:
//   v(n+1/2) = [(1 - alpha dt/2) v(n-1/2) + dt (F(n)/m + g)] / (1 + alpha dt/2)
//   x(n+1)   = x(n) + dt v(n+1/2)
// and the same for the spin of nodes with rotary inertia (spheres: no
// gyroscopic term, the inertia is isotropic). Fixed DOFs keep zero velocity.
// The first step starts from the given v(0) with a half kick,
//   v(1/2) = (1 - alpha dt/2) v(0) + dt/2 (F(0)/m + g),
// which keeps the scheme second order from t = 0.
#include <cstddef>
#include <limits>
#include <vector>

#include "solver/node_store.hpp"

namespace gfem {

struct UpdateParameters {
  double dt = 0.0;            // s
  Vec3 gravity = Vec3::Zero();  // m/s2
  double mass_damping = 0.0;  // alpha, 1/s
  bool half_kick = false;     // the first step: velocities are v(0), not v(-1/2)
};

// Updates nodes [begin, end); returns false if any updated value is not
// finite (those nodes keep their state of step n: x(n), v(n-1/2)).
bool update_nodes(NodeStore& nodes, const UpdateParameters& p, std::size_t begin, std::size_t end);

// The same, returning the first node of [begin, end) whose update was not
// finite, or kAllNodesFinite.
inline constexpr std::size_t kAllNodesFinite = std::numeric_limits<std::size_t>::max();
std::size_t update_nodes_checked(NodeStore& nodes, const UpdateParameters& p, std::size_t begin, std::size_t end);

}  // namespace gfem

namespace gfem {

// The state at the start of the step just taken, t(n): x(n) = x(n+1) - dt v(n+1/2)
// and v(n) = [v(n+1/2) - dt/2 a(n)] / (1 - alpha dt/2), the mean of v(n-1/2) and
// v(n+1/2) (and v(0) itself after the half kick), recovered from the store
// after update_nodes. Output and energies use these, so that
// position, velocity and the contact force of step n belong to one instant.
struct SynchronisedState {
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
};
void synchronise(const NodeStore& nodes, const UpdateParameters& p, SynchronisedState& out);

}  // namespace gfem
