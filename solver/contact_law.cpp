#include "solver/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/contact_response.hpp"
#include "solver/overlap_volume.hpp"
#include "solver/restitution.hpp"

namespace gfem {

ContactLaw make_contact_law(ContactLaw law, const Material& a, const Material& b) {
  law.effective_young = effective_young(a, b);
  law.effective_shear = effective_shear(a, b);
  switch (law.normal) {
    case NormalModel::hooke:
      law.damping_coefficient = 2.0 * linear_damping_ratio(law.restitution);
      break;
    case NormalModel::hertz:
      law.damping_coefficient = tsuji_alpha(law.restitution);
      break;
    case NormalModel::winkler:
      // V ~ pi R* delta^2 for small overlaps: a power law of exponent 2. Its
      // overdamped limit has no closed form, so e below 1e-3 is taken as 1e-3.
      law.damping_coefficient = power_law_damping_for_restitution(2.0, std::max(law.restitution, 1e-3));
      break;
  }
  return law;
}

NormalResponse normal_response(const ContactLaw& law, const NormalGeometry& g) {
  NormalResponse out;
  double damping = 0.0;  // N s/m
  switch (law.normal) {
    case NormalModel::hooke: {
      const double k = law.stiffness;
      out.force = k * g.delta;
      out.elastic_energy = 0.5 * k * g.delta * g.delta;
      out.stiffness = k;
      damping = law.damping_coefficient * std::sqrt(g.m_eff * k);
      break;
    }
    case NormalModel::hertz: {
      const double k_hertz = 4.0 / 3.0 * law.effective_young * std::sqrt(g.r_eff);
      const double root_delta = std::sqrt(g.delta);
      out.force = k_hertz * g.delta * root_delta;
      out.elastic_energy = 0.4 * out.force * g.delta;
      out.stiffness = 1.5 * k_hertz * root_delta;
      damping = law.damping_coefficient * std::sqrt(g.m_eff * k_hertz * root_delta);
      break;
    }
    case NormalModel::winkler: {
      const double k = law.stiffness;
      double volume, area;  // m3, m2: area of the overlap's mid-section = dV/d(delta)
      if (g.r2 > 0.0) {
        const double d = g.r1 + g.r2 - g.delta;
        volume = sphere_lens_volume(g.r1, g.r2, d);
        // dV/d(delta) is the area of the lens' circle of intersection.
        const double a2 = g.r1 * g.r1 - std::pow((d * d - g.r2 * g.r2 + g.r1 * g.r1) / (2 * d), 2);
        area = std::numbers::pi * std::max(a2, 0.0);
      } else {
        volume = sphere_cap_volume(g.r1, g.delta);
        area = std::numbers::pi * g.delta * (2.0 * g.r1 - g.delta);
      }
      out.force = k * volume;
      // The integral of k V over the overlap: exact for a cap (a wall); for a
      // lens the small-overlap V = pi R* delta^2, off by O(delta / R).
      const double d3 = g.delta * g.delta * g.delta;
      out.elastic_energy = g.r2 > 0.0 ? k * std::numbers::pi * g.r_eff * d3 / 3.0
                                      : k * std::numbers::pi * (g.r1 * d3 / 3.0 - d3 * g.delta / 12.0);
      out.stiffness = k * area;
      const double k_power = k * std::numbers::pi * g.r_eff;  // F ~ k_power delta^2
      damping = law.damping_coefficient * std::sqrt(g.m_eff * k_power * g.delta);
      break;
    }
  }
  out.force += damping * g.delta_rate;
  if (law.clip_attraction && out.force < 0.0) out.force = 0.0;
  return out;
}

double tangential_stiffness(const ContactLaw& law, double r_eff, double delta) {
  if (law.tangential_stiffness) return *law.tangential_stiffness;
  if (law.tangential_stiffness_ratio) {
    const double normal_tangent = law.normal == NormalModel::hooke
                                      ? law.stiffness
                                      : 2.0 * law.effective_young * std::sqrt(r_eff * delta);  // d/d delta of 4/3 E* sqrt(R) delta^1.5
    return *law.tangential_stiffness_ratio * normal_tangent;
  }
  return 8.0 * law.effective_shear * std::sqrt(r_eff * delta);
}

namespace {

// sin and cos of the small angles a step turns a contact through (|omega dt|
// is about 1e-4 rad): their series to the terms that keep double precision
// below 1e-2 rad (the first dropped terms are 2e-16 and 2.5e-21 relative
// there), libm's above. Saves the sincos call that dominated the co-rotation.
void sin_cos(double angle, double& s, double& c) {
  if (std::abs(angle) < 1e-2) {
    const double a2 = angle * angle;
    s = angle * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0));
    c = 1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0));
    return;
  }
  s = std::sin(angle);
  c = std::cos(angle);
}

}  // namespace

Vec3 corotate_tangential(const TangentialHistory& history, const Vec3& normal,
                         double twist_angle) {
  const double length_squared = history.force.squaredNorm();
  if (length_squared == 0.0 || history.normal.isZero()) return Vec3::Zero();
  // The smallest rotation taking the old normal a onto the new one b
  // (Rodrigues, no trigonometry): with k = a x b and c = a . b,
  //   R v = c v + k x v + k (k . v) / (1 + c).
  // A normal that turned by more than about 150 degrees in one step is no
  // contact worth the shortcut; Eigen's general construction handles it.
  const Vec3& a = history.normal;
  const double c = a.dot(normal);
  Vec3 tilted;
  if (c > -0.85) {
    const Vec3 k = a.cross(normal);
    const Vec3& f = history.force;
    tilted = c * f + k.cross(f) + k * (k.dot(f) / (1.0 + c));
  } else {
    tilted = Eigen::Quaterniond::FromTwoVectors(a, normal) * history.force;
  }
  // Then the twist about the (unit) new normal, Rodrigues again.
  double s, co;
  sin_cos(twist_angle, s, co);
  Vec3 rotated = co * tilted + s * normal.cross(tilted) + ((1.0 - co) * normal.dot(tilted)) * normal;
  rotated -= rotated.dot(normal) * normal;  // remove round-off out of the plane
  // Back to the stored length: one square root (the kernel waits on each).
  const double rotated_squared = rotated.squaredNorm();
  if (rotated_squared == 0.0) return Vec3::Zero();
  return rotated * std::sqrt(length_squared / rotated_squared);
}

Vec3 tangential_force(const Vec3& corotated_force, const Vec3& slip_increment, double kt,
                      double coulomb_bound) {
  const Vec3 trial = corotated_force - kt * slip_increment;
  const double trial_squared = trial.squaredNorm();
  if (trial_squared <= coulomb_bound * coulomb_bound) return trial;  // sticking: no square root
  return trial * (coulomb_bound / std::sqrt(trial_squared));
}

// The law applied to one touching pair (solver/contact_response.hpp); here,
// in the law's own file, so that the compiler inlines the law into it.
double respond(const ContactLaw& law, const ContactKinematics& k, double dt,
               TangentialHistory& history, ForceRecord& record) {
  const double normal_speed = k.relative_velocity.dot(k.normal);  // > 0 approaching
  const NormalResponse normal =
      normal_response(law, {k.overlap, normal_speed, k.r_eff, k.m_eff, k.r1, k.r2});

  Vec3 tangential = Vec3::Zero();
  double tangential_energy = 0.0;
  if (law.friction > 0.0) {
    const double kt = tangential_stiffness(law, k.r_eff, k.overlap);
    const Vec3 slip_velocity = k.relative_velocity - normal_speed * k.normal;
    const Vec3 corotated = corotate_tangential(history, k.normal, k.twist_rate * dt);
    const double bound = law.friction * std::max(normal.force, 0.0);
    tangential = tangential_force(corotated, slip_velocity * dt, kt, bound);
    if (kt > 0.0) tangential_energy = 0.5 * tangential.squaredNorm() / kt;
  }
  history.force = tangential;
  history.normal = k.normal;

  record.force = -normal.force * k.normal + tangential;
  record.torque_first = (k.lever_first * k.normal).cross(tangential);
  record.torque_second = (k.lever_second * k.normal).cross(tangential);
  record.elastic_energy = normal.elastic_energy + tangential_energy;
  record.touching = true;
  return normal.force;
}

}  // namespace gfem
