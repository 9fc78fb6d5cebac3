#pragma once
// Time-step estimates for explicit DEM.
#include <cmath>
#include <numbers>

namespace gfem {

// The central-difference limit 2 / omega of an undamped mode, shortened by
// stiffness-proportional damping beta (s) whose damping force lags half a
// step (it reads v(n-1/2)): with xi = beta omega / 2 the limit is
// (2 / omega) (sqrt(1 + xi^2) - xi) (Belytschko, Liu & Moran, sec. 6.2).
// undamped_step_s is 2 / omega; beta = 0 returns it unchanged.
inline double damped_stable_step(double undamped_step_s, double stiffness_damping_s) {
  if (stiffness_damping_s == 0.0) return undamped_step_s;
  const double xi = stiffness_damping_s / undamped_step_s;  // beta omega / 2 with omega = 2 / step
  return undamped_step_s / (std::sqrt(1.0 + xi * xi) + xi);  // = sqrt(1 + xi^2) - xi, without the cancellation
}

// Rayleigh wave step of a sphere: pi R sqrt(rho/G) / (0.1631 nu + 0.8766) (s).
inline double rayleigh_time_step(double radius_m, double density, double shear_modulus, double poisson) {
  return std::numbers::pi * radius_m * std::sqrt(density / shear_modulus) / (0.1631 * poisson + 0.8766);
}

// Hertz elastic impact at relative normal speed v (Johnson ch. 11).
struct HertzImpact {
  double max_overlap;   // m
  double max_force;     // N
  double contact_time;  // s
};
inline HertzImpact hertz_impact(double m_eff, double r_eff, double e_eff, double speed) {
  HertzImpact h;
  h.max_overlap = std::pow(15.0 * m_eff * speed * speed / (16.0 * e_eff * std::sqrt(r_eff)), 0.4);
  h.max_force = 4.0 / 3.0 * e_eff * std::sqrt(r_eff) * std::pow(h.max_overlap, 1.5);
  h.contact_time = 2.94328 * h.max_overlap / speed;
  return h;
}

// Linear spring-dashpot contact duration pi / (omega0 sqrt(1 - zeta^2)) (s);
// infinite at critical damping.
inline double linear_contact_time(double m_eff, double stiffness, double zeta) {
  if (zeta >= 1.0) return INFINITY;
  return std::numbers::pi / (std::sqrt(stiffness / m_eff) * std::sqrt(1.0 - zeta * zeta));
}

}  // namespace gfem
