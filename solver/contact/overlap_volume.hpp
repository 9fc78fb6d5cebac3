#pragma once
// Overlap volumes for the Winkler law F = k_n V (Wang et al. 2006, eq. 6).
#include <algorithm>
#include <cmath>
#include <numbers>

namespace gfem {

// Volume of the lens shared by two spheres of radii r1, r2 whose centres are
// distance d apart (m3). Zero when apart; the smaller ball when one contains
// the other.
inline double sphere_lens_volume(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  const double r_small = std::min(r1, r2);
  if (d <= std::abs(r1 - r2)) return 4.0 / 3.0 * std::numbers::pi * r_small * r_small * r_small;
  const double overlap = r1 + r2 - d;
  return std::numbers::pi * overlap * overlap *
         (d * d + 2.0 * d * (r1 + r2) - 3.0 * (r1 - r2) * (r1 - r2)) / (12.0 * d);
}

// Volume of the cap a plane cuts from a sphere of radius r to depth h (m3).
inline double sphere_cap_volume(double r, double h) {
  h = std::clamp(h, 0.0, 2.0 * r);
  return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
}

}  // namespace gfem
