#pragma once
// Time-step estimates for explicit DEM.
#include <cmath>
#include <numbers>

namespace gfem {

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
