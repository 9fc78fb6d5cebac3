#include "solver/central_difference.hpp"

namespace gfem {

bool update_nodes(NodeStore& nodes, const UpdateParameters& p, std::size_t begin, std::size_t end) {
  const double keep = 1.0 - 0.5 * p.mass_damping * p.dt;
  const double scale = p.half_kick ? 1.0 : 1.0 / (1.0 + 0.5 * p.mass_damping * p.dt);
  const double kick = p.half_kick ? 0.5 * p.dt : p.dt;  // s
  bool finite = true;
  for (std::size_t v = begin; v < end; ++v) {
    const DofMask fixed = nodes.fixed[v];
    const Vec3 acceleration = nodes.force[v] / nodes.mass[v] + p.gravity;
    Vec3& velocity = nodes.velocity[v];
    for (int k = 0; k < 3; ++k)
      velocity[k] = (fixed & (1u << k)) ? 0.0 : scale * (keep * velocity[k] + kick * acceleration[k]);
    nodes.position[v] += p.dt * velocity;

    Vec3& spin = nodes.angular_velocity[v];
    if (nodes.rotary_inertia[v] > 0.0) {
      const Vec3 angular_acceleration = nodes.torque[v] / nodes.rotary_inertia[v];
      for (int k = 0; k < 3; ++k)
        spin[k] = (fixed & (1u << (k + 3))) ? 0.0 : scale * (keep * spin[k] + kick * angular_acceleration[k]);
    }
    finite = finite && nodes.position[v].allFinite() && velocity.allFinite() && spin.allFinite();
  }
  return finite;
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
