#include "solver/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

Vec3 corotate_tangential(const TangentialHistory& history, const Vec3& normal,
                         double twist_angle) {
  const double length = history.force.norm();
  if (length == 0.0 || history.normal.isZero()) return Vec3::Zero();
  const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(history.normal, normal);
  const Eigen::AngleAxisd twist(twist_angle, normal);
  Vec3 rotated = twist * (tilt * history.force);
  rotated -= rotated.dot(normal) * normal;  // remove round-off out of the plane
  const double rotated_length = rotated.norm();
  if (rotated_length == 0.0) return Vec3::Zero();
  return rotated * (length / rotated_length);
}

Vec3 tangential_force(const Vec3& corotated_force, const Vec3& slip_increment, double kt,
                      double coulomb_bound) {
  const Vec3 trial = corotated_force - kt * slip_increment;
  const double trial_length = trial.norm();
  if (trial_length <= coulomb_bound) return trial;
  return trial * (coulomb_bound / trial_length);
}

}  // namespace gfem
