#include "solver/wall_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gfem {

double WallMotion::elapsed(double t_s) const { return std::clamp(t_s, start, stop) - start; }

namespace {

// The segment of the history that holds tau: [times[k-1], times[k]] (k = 0:
// from (0, 0) to the first point), or times.size() past the last.
std::size_t history_segment(const std::vector<double>& times, double tau) {
  return static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), tau) - times.begin());
}

Vec3 history_displacement(const WallMotion& m, double tau) {
  const std::size_t k = history_segment(m.times, tau);
  if (k == m.times.size()) return m.displacements.back();
  const double t0 = k == 0 ? 0.0 : m.times[k - 1];
  const Vec3 u0 = k == 0 ? Vec3::Zero() : m.displacements[k - 1];
  return u0 + ((tau - t0) / (m.times[k] - t0)) * (m.displacements[k] - u0);
}

Vec3 history_velocity(const WallMotion& m, double tau) {
  const std::size_t k = history_segment(m.times, tau);
  if (k == m.times.size()) return Vec3::Zero();
  const double t0 = k == 0 ? 0.0 : m.times[k - 1];
  const Vec3 u0 = k == 0 ? Vec3::Zero() : m.displacements[k - 1];
  return (m.displacements[k] - u0) / (m.times[k] - t0);
}

}  // namespace

WallMotion::Placement WallMotion::placement(double t_s) const {
  const double tau = elapsed(t_s);
  Placement p;
  switch (kind) {
    case MotionKind::translate: p.shift = tau * velocity; break;
    case MotionKind::rotate:
      p.centre = axis_point;
      p.angle = angular_velocity * tau;
      p.rotation = Eigen::AngleAxisd(p.angle, axis).toRotationMatrix();
      break;
    case MotionKind::vibrate: {
      // Measured from the place given, so that the wall does not jump at start.
      const double omega = 2.0 * std::numbers::pi * frequency;  // rad/s
      p.shift = amplitude * (std::sin(omega * tau + phase) - std::sin(phase)) * direction;
      break;
    }
    case MotionKind::history: p.shift = history_displacement(*this, tau); break;
  }
  return p;
}

Vec3 WallMotion::Placement::place(const Vec3& reference) const {
  // No rotation: the reference plus the shift, so that a wall before its
  // start (shift 0) keeps the bits it was given.
  if (angle == 0.0) return reference + shift;
  return centre + rotation * (reference - centre) + shift;
}

Vec3 WallMotion::velocity_at(double t_s, const Vec3& x) const {
  if (!(start <= t_s && t_s < stop)) return Vec3::Zero();
  switch (kind) {
    case MotionKind::translate: return velocity;
    case MotionKind::rotate: return angular_velocity * axis.cross(x - axis_point);
    case MotionKind::vibrate: {
      const double omega = 2.0 * std::numbers::pi * frequency;
      return amplitude * omega * std::cos(omega * elapsed(t_s) + phase) * direction;
    }
    case MotionKind::history: return history_velocity(*this, elapsed(t_s));
  }
  return Vec3::Zero();
}

Vec3 WallMotion::spin_at(double t_s) const {
  if (kind != MotionKind::rotate || !(start <= t_s && t_s < stop)) return Vec3::Zero();
  return angular_velocity * axis;
}

double WallMotion::largest_speed(double reach_m) const {
  switch (kind) {
    case MotionKind::translate: return velocity.norm();
    case MotionKind::rotate: return std::abs(angular_velocity) * reach_m;
    case MotionKind::vibrate: return std::abs(amplitude) * 2.0 * std::numbers::pi * frequency;
    case MotionKind::history: {
      double fastest = 0.0;
      for (std::size_t k = 0; k < times.size(); ++k) {  // each segment's slope, from (0, 0) to the first
        const double t0 = k == 0 ? 0.0 : times[k - 1];
        const Vec3 u0 = k == 0 ? Vec3::Zero() : displacements[k - 1];
        fastest = std::max(fastest, (displacements[k] - u0).norm() / (times[k] - t0));
      }
      return fastest;
    }
  }
  return 0.0;
}

namespace {

// Only the DOFs of the mask: a support that drives x alone leaves y and z
// to the integrator.
void set_driven(Vec3& value, const Vec3& driven, DofMask dofs, int first_bit) {
  for (int k = 0; k < 3; ++k)
    if (dofs & (1u << (first_bit + k))) value[k] = driven[k];
}

}  // namespace

void place_moving_walls(const WallMotions& motions, double t_from_s, double t_to_s, NodeStore& nodes,
                        std::vector<Plane>& planes) {
  const double inverse_dt = 1.0 / (t_to_s - t_from_s);  // 1/s
  for (const MovingNodes& set : motions.node_sets) {
    const WallMotion::Placement from = set.motion.placement(t_from_s), to = set.motion.placement(t_to_s);
    const Vec3 spin = ((to.angle - from.angle) * inverse_dt) * set.motion.axis;
    for (std::size_t k = 0; k < set.nodes.size(); ++k) {
      const std::uint32_t v = set.nodes[k];
      const Vec3 x = to.place(set.reference[k]);
      set_driven(nodes.velocity[v], (x - from.place(set.reference[k])) * inverse_dt, set.dofs, 0);
      set_driven(nodes.position[v], x, set.dofs, 0);
      set_driven(nodes.angular_velocity[v], spin, set.dofs, 3);
    }
  }
  for (const MovingPlane& m : motions.planes) {
    const WallMotion::Placement from = m.motion.placement(t_from_s), to = m.motion.placement(t_to_s);
    Plane& p = planes[m.plane];
    p.point = to.place(m.reference.point);
    p.normal = to.rotation * m.reference.normal;
    p.velocity = (p.point - from.place(m.reference.point)) * inverse_dt;
    p.spin = ((to.angle - from.angle) * inverse_dt) * m.motion.axis;
    p.moving = true;
  }
}

void start_moving_walls(const WallMotions& motions, NodeStore& nodes, std::vector<Plane>& planes) {
  for (const MovingNodes& set : motions.node_sets)
    for (std::size_t k = 0; k < set.nodes.size(); ++k) {
      const std::uint32_t v = set.nodes[k];
      set_driven(nodes.position[v], set.reference[k], set.dofs, 0);
      set_driven(nodes.velocity[v], set.motion.velocity_at(0.0, set.reference[k]), set.dofs, 0);
      set_driven(nodes.angular_velocity[v], set.motion.spin_at(0.0), set.dofs, 3);
    }
  for (const MovingPlane& m : motions.planes) {
    Plane& p = planes[m.plane];
    p.point = m.reference.point;
    p.normal = m.reference.normal;
    p.velocity = m.motion.velocity_at(0.0, p.point);
    p.spin = m.motion.spin_at(0.0);
    p.moving = true;
  }
}

}  // namespace gfem
