#include "solver/contact/restitution.hpp"

#include <cmath>
#include <numbers>

namespace gfem {

namespace {
double damping_fraction(double restitution) {
  if (restitution <= 0.0) return 1.0;
  const double log_e = std::log(restitution);
  return -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}
}  // namespace

double linear_damping_ratio(double restitution) { return damping_fraction(restitution); }

double tsuji_alpha(double restitution) {
  return std::sqrt(5.0) * damping_fraction(restitution);
}

double power_law_restitution(double exponent, double damping_coefficient) {
  const double damping_exponent = 0.5 * (exponent - 1.0);
  auto acceleration = [&](double x, double v) {
    const double xp = x > 0.0 ? x : 0.0;
    return -std::pow(xp, exponent) - damping_coefficient * std::pow(xp, damping_exponent) * v;
  };
  // The undamped contact lasts a few time units for any exponent near 1..2.
  const double h = 2e-4;
  const double give_up_time = 200.0;
  double x = 0.0, v = 1.0;
  for (double t = 0.0; t < give_up_time; t += h) {
    const double k1x = v, k1v = acceleration(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, v + h * k3v);
    const double x_next = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double v_next = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (x_next <= 0.0) {
      // Interpolate the exit speed linearly in x over the last step.
      const double s = x / (x - x_next);
      return -(v + s * (v_next - v));
    }
    x = x_next;
    v = v_next;
  }
  return 0.0;
}

double power_law_damping_for_restitution(double exponent, double restitution) {
  if (restitution >= 1.0) return 0.0;
  double low = 0.0, high = 1.0;
  while (power_law_restitution(exponent, high) > restitution && high < 1e3) high *= 2.0;
  for (int i = 0; i < 60 && high - low > 1e-10 * high; ++i) {
    const double mid = 0.5 * (low + high);
    (power_law_restitution(exponent, mid) > restitution ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

}  // namespace gfem
