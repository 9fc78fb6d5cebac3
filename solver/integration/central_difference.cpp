#include "solver/integration/central_difference.hpp"

#include <algorithm>
#include <cmath>

namespace gfem {

bool update_nodes(NodeStore& nodes, const UpdateParameters& p, std::size_t begin, std::size_t end) {
  return update_nodes_checked(nodes, p, begin, end) == kAllNodesFinite;
}

std::size_t update_nodes_checked(NodeStore& nodes, const UpdateParameters& p, std::size_t begin, std::size_t end) {
  const double keep = 1.0 - 0.5 * p.mass_damping * p.dt;
  const double scale = p.half_kick ? 1.0 : 1.0 / (1.0 + 0.5 * p.mass_damping * p.dt);
  const double kick = p.half_kick ? 0.5 * p.dt : p.dt;  // s
  std::size_t first_non_finite = kAllNodesFinite;
  for (std::size_t v = begin; v < end; ++v) {
    const DofMask fixed = nodes.fixed[v];
    // One division per node, not one per component; new values are built
    // whole: storing components one by one and reading them back as a pair
    // stalls on store forwarding.
    const auto advance = [&](double rate, double change, int bit) {
      return (fixed & (1u << bit)) ? 0.0 : scale * (keep * rate + kick * change);
    };
    const double inverse_mass = 1.0 / nodes.mass[v];
    const Vec3& f = nodes.force[v];
    const Vec3& u = nodes.velocity[v];
    const Vec3 velocity(advance(u.x(), inverse_mass * f.x() + p.gravity.x(), 0),
                        advance(u.y(), inverse_mass * f.y() + p.gravity.y(), 1),
                        advance(u.z(), inverse_mass * f.z() + p.gravity.z(), 2));
    const Vec3 position = nodes.position[v] + p.dt * velocity;

    Vec3 spin = nodes.angular_velocity[v];
    const bool spins = nodes.rotary_inertia[v] > 0.0;
    if (spins) {
      const double inverse_inertia = 1.0 / nodes.rotary_inertia[v];
      const Vec3& t = nodes.torque[v];
      spin = Vec3(advance(spin.x(), inverse_inertia * t.x(), 3), advance(spin.y(), inverse_inertia * t.y(), 4),
                  advance(spin.z(), inverse_inertia * t.z(), 5));
    }
    // A NaN or infinity in any of them makes the sum one. Such a node keeps
    // its state of step n, so that the failure can say where it was.
    if (!std::isfinite(position.sum() + velocity.sum() + spin.sum())) [[unlikely]] {
      first_non_finite = std::min(first_non_finite, v);
      continue;
    }
    nodes.velocity[v] = velocity;
    nodes.position[v] = position;
    if (spins) nodes.angular_velocity[v] = spin;
  }
  return first_non_finite;
}

}  // namespace gfem

namespace gfem {

void synchronise(const NodeStore& nodes, const UpdateParameters& p, SynchronisedState& out) {
  const double half_dt = 0.5 * p.dt;
  const double unkeep = 1.0 / (1.0 - 0.5 * p.mass_damping * p.dt);
  const std::size_t n = nodes.size();
  out.position.resize(n);
  out.velocity.resize(n);
  out.angular_velocity.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const DofMask fixed = nodes.fixed[v];
    const Vec3 a = nodes.force[v] / nodes.mass[v] + p.gravity;
    const double inertia = nodes.rotary_inertia[v];
    const Vec3 alpha = inertia > 0.0 ? Vec3(nodes.torque[v] / inertia) : Vec3::Zero();
    out.position[v] = nodes.position[v] - p.dt * nodes.velocity[v];
    for (int k = 0; k < 3; ++k) {
      out.velocity[v][k] = (fixed & (1u << k)) ? 0.0 : (nodes.velocity[v][k] - half_dt * a[k]) * unkeep;
      out.angular_velocity[v][k] = (fixed & (1u << (k + 3))) || inertia == 0.0
                                       ? nodes.angular_velocity[v][k]
                                       : (nodes.angular_velocity[v][k] - half_dt * alpha[k]) * unkeep;
    }
  }
}

}  // namespace gfem
