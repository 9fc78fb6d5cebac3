#include "solver/contact/jkr.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace gfem {

namespace {

constexpr double pi = std::numbers::pi;

// b = sqrt(2 pi w / E*) (m^1/2): delta(a) = a^2 / R* - b sqrt(a).
double adhesion_root(const JkrParameters& p) { return std::sqrt(2.0 * pi * p.work_of_adhesion / p.effective_young); }

// The contact radius at overlap delta on the stable branch (m).
double stable_radius(const JkrParameters& p, double delta) {
  const double b = adhesion_root(p), r = p.r_eff;
  const double u_c = std::cbrt(0.25 * b * r);  // sqrt(a_c): f'(u_c) = 0
  // A start above the root: with s = (R* delta+)^1/4 and q = (b R*)^1/3,
  // (s + q)^4 / R* >= delta+ + b (4 s + q) >= delta + b (s + q), so f >= 0;
  // and q > u_c, on the rising side.
  double u = std::sqrt(std::sqrt(r * std::max(delta, 0.0))) + std::cbrt(b * r);
  for (int i = 0; i < 100; ++i) {
    const double u2 = u * u;
    const double f = u2 * u2 / r - b * u - delta;
    const double slope = 4.0 * u2 * u / r - b;
    if (!(slope > 0.0)) break;  // at u_c: delta is at (or round-off below) delta_c
    const double step = f / slope;
    u -= step;
    if (!(step > 1e-14 * u)) break;  // converged from above (or round-off made f <= 0)
  }
  u = std::max(u, u_c);
  return u * u;
}

// The work of F from first touch to contact radius a (J):
// U(a) = int_0^a F d(delta) = 8 E* a^5 / (15 R*^2) - 2 c a^7/2 / (3 R*) + pi w a^2,
// c = sqrt(8 pi w E*), less its value at first touch, a1^3 = 2 pi w R*^2 / E*,
// where U(a1) = -3/5 pi w a1^2.
double energy_at_radius(const JkrParameters& p, double a) {
  const double e = p.effective_young, r = p.r_eff, w = p.work_of_adhesion;
  const double c = std::sqrt(8.0 * pi * w * e), a32 = a * std::sqrt(a);
  const double a1 = std::cbrt(2.0 * pi * w * r * r / e);
  const double u = 8.0 * e * a * a * a * a * a / (15.0 * r * r) - 2.0 * c * a32 * a * a / (3.0 * r) + pi * w * a * a;
  return u + 0.6 * pi * w * a1 * a1;
}

}  // namespace

double jkr_overlap(const JkrParameters& p, double a) { return a * a / p.r_eff - adhesion_root(p) * std::sqrt(a); }

double jkr_critical_radius(const JkrParameters& p) {
  return std::cbrt(pi * p.work_of_adhesion * p.r_eff * p.r_eff / (8.0 * p.effective_young));
}

double jkr_separation_overlap(const JkrParameters& p) {
  const double a_c = jkr_critical_radius(p);
  return -3.0 * a_c * a_c / p.r_eff;
}

double jkr_pull_off_force(const JkrParameters& p) { return 1.5 * pi * p.work_of_adhesion * p.r_eff; }

double jkr_rest_radius(const JkrParameters& p) {
  return std::cbrt(4.5 * pi * p.work_of_adhesion * p.r_eff * p.r_eff / p.effective_young);
}

JkrState jkr_state(const JkrParameters& p, double delta) {
  const double e = p.effective_young, r = p.r_eff, w = p.work_of_adhesion;
  const double a = stable_radius(p, delta);
  const double c = std::sqrt(8.0 * pi * w * e);  // F = 4 E* a^3 / (3 R*) - c a^3/2
  const double a32 = a * std::sqrt(a);
  JkrState s;
  s.contact_radius = a;
  s.force = 4.0 * e * a * a * a / (3.0 * r) - c * a32;
  // dF/d(delta) = (dF/da) / (d(delta)/da) = 2 E* a (1 - 3 x) / (1 - x), x = (a_c / a)^3/2.
  const double x = c * r / (8.0 * e * a32);
  s.stiffness = 2.0 * e * a * (1.0 - 3.0 * x) / (1.0 - x);
  s.energy = energy_at_radius(p, a);
  return s;
}

double jkr_largest_radius(const JkrParameters& p, double energy) {
  // The energy rises with a beyond a0 (F > 0 there): bracket, then bisect.
  double low = jkr_rest_radius(p), high = 2.0 * low;
  while (energy_at_radius(p, high) < energy) low = high, high *= 2.0;
  for (int i = 0; i < 200 && high - low > 1e-12 * high; ++i) {
    const double mid = 0.5 * (low + high);
    (energy_at_radius(p, mid) < energy ? low : high) = mid;
  }
  return high;
}

}  // namespace gfem
