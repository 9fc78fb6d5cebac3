#include "solver/contact/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

#include "solver/contact/contact_law_lanes.hpp"
#include "solver/contact/contact_law_table.hpp"
#include "solver/contact/contact_response.hpp"
#include "solver/contact/jkr.hpp"
#include "solver/contact/overlap_volume.hpp"
#include "solver/contact/restitution.hpp"

namespace gfem {

ContactLaw make_contact_law(ContactLaw law, const Material& a, const Material& b) {
  const NormalLawDescriptor& d = describe(law.normal);
  if (law.tangential_stiffness_ratio && d.tangential_stiffness_ratio == KeyUse::refused)
    throw std::invalid_argument("make_contact_law: the " + std::string(d.name) +
                                " law has no tangential_stiffness_ratio");
  if (law.normal_damping && d.normal_damping == KeyUse::refused)
    throw std::invalid_argument("make_contact_law: the " + std::string(d.name) + " law has no normal_damping");
  law.effective_young = effective_young(a, b);
  law.effective_shear = effective_shear(a, b);
  switch (d.damping) {
    case DampingCalibration::linear_ratio:
      law.damping_coefficient = 2.0 * linear_damping_ratio(law.restitution);
      break;
    case DampingCalibration::tsuji_alpha:
      law.damping_coefficient = tsuji_alpha(law.restitution);
      break;
    case DampingCalibration::bisection:
      // The overdamped limit has no closed form, so e below 1e-3 is taken as 1e-3.
      law.damping_coefficient =
          power_law_damping_for_restitution(d.force_exponent, std::max(law.restitution, 1e-3));
      break;
  }
  return law;
}

void contact::no_lane_form(NormalModel model) {
  const std::string_view name = describe(model).name;
  std::fprintf(stderr, "gfem: internal error: the %.*s law reached a path it has no form for\n",
               static_cast<int>(name.size()), name.data());
  std::abort();
}

namespace {

// The Winkler law (elastic foundation: F = k V, the overlap volume), which
// has no lane form.
contact::Normal<double> winkler_normal(const ContactLaw& law, const NormalGeometry& g) {
  contact::Normal<double> out;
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
  out.root_delta = std::sqrt(g.delta);
  const double k_power = k * std::numbers::pi * g.r_eff;  // F ~ k_power delta^2
  const double damping = law.damping_coefficient * std::sqrt(g.m_eff * k_power * g.delta);
  out.force += damping * g.delta_rate;
  if (law.clip_attraction && out.force < 0.0) out.force = 0.0;
  out.friction_load = std::max(out.force, 0.0);
  return out;
}

// The JKR law (jkr.hpp) in place of the Hertz spring: the Hertz law's
// quantities at the JKR contact radius a, where Hertz has sqrt(R* delta).
// Its dashpot is Tsuji's on the Hertz stiffness at a, 4/3 E* a (or the
// given C_n); its reported stiffness, for the tangential ratio and the epsd
// rolling spring, is the Hertz tangent 2 E* a, an upper bound of JKR's
// dF/d(delta) (negative near the break). The Coulomb bound reads
// |F + 2 F_pulloff| of the elastic force, as LAMMPS' granular jkr does: a
// contact under tension still holds a tangential force.
contact::Normal<double> jkr_normal(const ContactLaw& law, const NormalGeometry& g) {
  const JkrParameters p{law.cohesion.work_of_adhesion, law.effective_young, g.r_eff};
  const JkrState s = jkr_state(p, g.delta);
  contact::Normal<double> out;
  out.elastic_energy = s.energy;
  out.stiffness = 2.0 * law.effective_young * s.contact_radius;
  out.root_delta = s.contact_radius / std::sqrt(g.r_eff);  // sqrt(R*) root_delta = a: Mindlin's 8 G* a
  out.friction_load = std::abs(s.force + 2.0 * jkr_pull_off_force(p));
  const double damping = law.normal_damping ? *law.normal_damping
                                            : law.damping_coefficient *
                                                  std::sqrt(g.m_eff * 4.0 / 3.0 * law.effective_young * s.contact_radius);
  out.force = s.force + damping * g.delta_rate;
  return out;
}

contact::Normal<double> any_normal(const ContactLaw& law, const NormalGeometry& g) {
  if (law.cohesion.model == CohesionModel::jkr) return jkr_normal(law, g);  // with hertz only (the reader)
  switch (law.normal) {
    case NormalModel::hooke:
    case NormalModel::hertz: return contact::normal_law(law, g.delta, g.delta_rate, g.r_eff, g.m_eff);
    case NormalModel::winkler: return winkler_normal(law, g);
  }
  __builtin_unreachable();  // not an enumerator
}

using contact::eigen;
using contact::of;

}  // namespace

NormalResponse normal_response(const ContactLaw& law, const NormalGeometry& g) {
  const contact::Normal<double> n = any_normal(law, g);
  return {n.force, n.elastic_energy, n.stiffness};
}

double tangential_stiffness(const ContactLaw& law, double r_eff, double delta) {
  if (law.cohesion.model == CohesionModel::jkr) {  // at the JKR contact radius, as jkr_normal has it
    const double a = jkr_state({law.cohesion.work_of_adhesion, law.effective_young, r_eff}, delta).contact_radius;
    return contact::tangential_law_stiffness(law, r_eff, a / std::sqrt(r_eff));
  }
  return contact::tangential_law_stiffness(law, r_eff, std::sqrt(delta));
}

Vec3 corotate_tangential(const TangentialHistory& history, const Vec3& normal,
                         double twist_angle) {
  const contact::History<double> h{of(history.force), of(history.normal)};
  if (contact::has_common_path(h, of(normal), twist_angle))
    return eigen(contact::corotate_common(h, of(normal), twist_angle));
  // The general rotation: a normal that turned by more than about 150
  // degrees in one step (Eigen's construction of the smallest rotation), or
  // a fast twist (libm's sine and cosine).
  const double length_squared = history.force.squaredNorm();
  if (length_squared == 0.0 || history.normal.isZero()) return Vec3::Zero();
  const Vec3 tilted = Eigen::Quaterniond::FromTwoVectors(history.normal, normal) * history.force;
  const double s = std::sin(twist_angle), co = std::cos(twist_angle);
  Vec3 rotated = co * tilted + s * normal.cross(tilted) + ((1.0 - co) * normal.dot(tilted)) * normal;
  rotated -= rotated.dot(normal) * normal;  // remove round-off out of the plane
  const double rotated_squared = rotated.squaredNorm();
  if (rotated_squared == 0.0) return Vec3::Zero();
  return rotated * std::sqrt(length_squared / rotated_squared);
}

Vec3 tangential_force(const Vec3& corotated_force, const Vec3& slip_increment, double kt,
                      double coulomb_bound) {
  return eigen(contact::coulomb(of(corotated_force), of(slip_increment), kt, coulomb_bound));
}

// The law applied to one touching pair (solver/contact/contact_response.hpp); here,
// in the law's own file, so that the compiler inlines the law into it.
double respond(const ContactLaw& law, const ContactKinematics& k, double dt,
               TangentialHistory& history, ForceRecord& record) {
  const contact::Kinematics<double> kin{of(k.normal), k.overlap, k.lever_first, k.lever_second,
                                        of(k.relative_velocity), k.twist_rate, k.r_eff, k.m_eff};
  const double normal_speed = dot(kin.relative_velocity, kin.normal);  // > 0 approaching
  const contact::Normal<double> normal = any_normal(law, {k.overlap, normal_speed, k.r_eff, k.m_eff, k.r1, k.r2});
  const Vec3 corotated =
      law.friction > 0.0 ? corotate_tangential(history, k.normal, k.twist_rate * dt) : Vec3::Zero();
  const contact::Outcome<double> out = contact::respond_with(law, kin, normal_speed, normal, dt, of(corotated));
  history.force = eigen(out.history.force);
  history.normal = eigen(out.history.normal);
  record.force = eigen(out.force);
  // Cohesion pulls the first body towards the second beside the normal law,
  // as LIGGGHTS adds it: the Coulomb bound and the rolling couple read the
  // normal law's force alone (docs/scenarios.md, "Cohesion").
  const CohesionResponse cohesion = cohesion_response(law.cohesion, k.r1, k.r2, k.overlap);
  record.force += cohesion.force * k.normal;
  record.torque_first = eigen(out.torque_first);
  record.torque_second = eigen(out.torque_second);
  record.elastic_energy = out.elastic_energy + cohesion.energy;
  record.touching = true;
  return out.normal_force;
}

double respond_rolling(const ContactLaw& law, const ContactKinematics& k, double dt, TangentialHistory& history,
                       Vec3& rolling_spring, ForceRecord& record) {
  const double normal_force = respond(law, k, dt, history, record);
  if (law.rolling.model == RollingModel::none) return normal_force;
  const double normal_stiffness = normal_response(law, {k.overlap, 0.0, k.r_eff, k.m_eff, k.r1, k.r2}).stiffness;
  const RollingContact c{k.normal, k.relative_spin, k.r_eff, normal_force, normal_stiffness, k.spin_inertia,
                         k.rolling_inertia};
  const RollingResponse rolling = rolling_torque(law.rolling, c, dt, rolling_spring);
  record.torque_first += rolling.torque;
  record.torque_second -= rolling.torque;
  record.elastic_energy += rolling.elastic_energy;
  return normal_force;
}

}  // namespace gfem
