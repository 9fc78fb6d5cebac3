#include "solver/contact/rolling_resistance.hpp"

#include <algorithm>
#include <cmath>

namespace gfem {

namespace {

// The part of the relative spin that rolls: twisting about the normal is no rolling.
Vec3 rolling_part(const RollingContact& c) { return c.relative_spin - c.relative_spin.dot(c.normal) * c.normal; }

double torque_cap(const RollingLaw& law, const RollingContact& c) {
  return law.friction * c.r_eff * std::max(c.normal_force, 0.0);
}

// CDT. A constant torque flips sign with w_t and would make a sphere that has
// stopped chatter about w_t = 0; so its magnitude is at most I |w_t| / dt,
// the torque that brings the bodies' own spins to rest in one step. I is the
// bodies' own spin_inertia, the smallest inertia the couple acts on (a sphere
// that also rolls carries I + m r^2), so the capped torque never reverses w_t.
RollingResponse constant_torque(const RollingLaw& law, const RollingContact& c, double dt) {
  const Vec3 w = rolling_part(c);
  const double speed = w.norm();  // rad/s
  if (speed == 0.0) return {};
  const double magnitude = std::min(torque_cap(law, c), c.spin_inertia * speed / dt);
  return {(-magnitude / speed) * w, 0.0};
}

// EPSD: the spring's torque of the last step is turned into the current
// tangent plane (its length kept), loaded by -k_r w_t dt and returned to the
// cap; the dashpot acts only while the spring is below the cap (Ai et al.'s
// f = 0 at full mobilisation): the spring never exceeds mu_r R* F_n, spring
// and dashpot together may, below full mobilisation.
RollingResponse epsd(const RollingLaw& law, const RollingContact& c, double dt, Vec3& spring) {
  const double kr = epsd_rolling_stiffness(law, c.normal_stiffness, c.r_eff);
  const double length = spring.norm();
  Vec3 turned = spring - spring.dot(c.normal) * c.normal;
  const double turned_length = turned.norm();
  turned = turned_length > 0.0 ? Vec3((length / turned_length) * turned) : Vec3::Zero();
  const Vec3 w = rolling_part(c);
  Vec3 trial = turned - (kr * dt) * w;
  const double cap = torque_cap(law, c), trial_length = trial.norm();
  RollingResponse out;
  if (trial_length > cap) {
    spring = trial_length > 0.0 ? Vec3((cap / trial_length) * trial) : Vec3::Zero();
    out.torque = spring;
  } else {
    spring = trial;
    const double damping = law.damping_ratio * 2.0 * std::sqrt(c.rolling_inertia * kr);  // N m s
    out.torque = spring - damping * w;
  }
  out.elastic_energy = kr > 0.0 ? 0.5 * spring.squaredNorm() / kr : 0.0;
  return out;
}

}  // namespace

RollingResponse rolling_torque(const RollingLaw& law, const RollingContact& c, double dt, Vec3& spring_torque) {
  switch (law.model) {
    case RollingModel::none: return {};
    case RollingModel::constant_torque: return constant_torque(law, c, dt);
    case RollingModel::epsd: return epsd(law, c, dt, spring_torque);
  }
  __builtin_unreachable();  // not an enumerator
}

}  // namespace gfem
