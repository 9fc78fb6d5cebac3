#include "solver/central_difference.hpp"

namespace gfem {

bool update_nodes(NodeStore& nodes, const UpdateParameters& p, std::size_t begin, std::size_t end) {
  const double keep = 1.0 - 0.5 * p.mass_damping * p.dt;
  const double scale = 1.0 / (1.0 + 0.5 * p.mass_damping * p.dt);
  bool finite = true;
  for (std::size_t v = begin; v < end; ++v) {
    const DofMask fixed = nodes.fixed[v];
    const Vec3 acceleration = nodes.force[v] / nodes.mass[v] + p.gravity;
    Vec3& velocity = nodes.velocity[v];
    for (int k = 0; k < 3; ++k)
      velocity[k] = (fixed & (1u << k)) ? 0.0 : scale * (keep * velocity[k] + p.dt * acceleration[k]);
    nodes.position[v] += p.dt * velocity;

    Vec3& spin = nodes.angular_velocity[v];
    if (nodes.rotary_inertia[v] > 0.0) {
      const Vec3 angular_acceleration = nodes.torque[v] / nodes.rotary_inertia[v];
      for (int k = 0; k < 3; ++k)
        spin[k] = (fixed & (1u << (k + 3))) ? 0.0 : scale * (keep * spin[k] + p.dt * angular_acceleration[k]);
    }
    finite = finite && nodes.position[v].allFinite() && velocity.allFinite() && spin.allFinite();
  }
  return finite;
}

}  // namespace gfem

namespace gfem {

void synchronise(const NodeStore& nodes, const UpdateParameters& p, SynchronisedState& out) {
  const double keep = 1.0 - 0.5 * p.mass_damping * p.dt;
  const double scale = 1.0 / (1.0 + 0.5 * p.mass_damping * p.dt);
  const std::size_t n = nodes.size();
  out.position.resize(n);
  out.velocity.resize(n);
  out.angular_velocity.resize(n);
  // Inverts v(n+1/2) = scale (keep v(n-1/2) + dt a(n)) per component.
  auto previous_half = [&](double after, double acceleration, bool fixed) {
    return fixed ? 0.0 : (after / scale - p.dt * acceleration) / keep;
  };
  for (std::size_t v = 0; v < n; ++v) {
    const DofMask fixed = nodes.fixed[v];
    const Vec3 a = nodes.force[v] / nodes.mass[v] + p.gravity;
    out.position[v] = nodes.position[v] - p.dt * nodes.velocity[v];
    for (int k = 0; k < 3; ++k) {
      const double after = nodes.velocity[v][k];
      out.velocity[v][k] = 0.5 * (after + previous_half(after, a[k], fixed & (1u << k)));
      const double spin_after = nodes.angular_velocity[v][k];
      const double alpha = nodes.rotary_inertia[v] > 0.0 ? nodes.torque[v][k] / nodes.rotary_inertia[v] : 0.0;
      out.angular_velocity[v][k] =
          nodes.rotary_inertia[v] > 0.0
              ? 0.5 * (spin_after + previous_half(spin_after, alpha, fixed & (1u << (k + 3))))
              : spin_after;
    }
  }
}

}  // namespace gfem
