#pragma once
// Shape of one linear tetrahedron: volume, shape-function gradients, and the
// lengths the stable step and the quality check read (docs/solids.md).
#include <array>

#include "solver/vec3.hpp"

namespace gfem {

struct TetShape {
  double volume = 0.0;           // m3, signed: (x1 - x0) . ((x2 - x0) x (x3 - x0)) / 6
  std::array<Vec3, 4> gradient;  // 1/m, grad N_a (constant); |grad N_a| = 1 / h_a, h_a the altitude of corner a
};
// Gradients are NaN or infinite where the volume is 0. Inline: the kernel
// calls it twice an element and step.
inline TetShape tet_shape(const std::array<Vec3, 4>& x) {
  const Vec3 a = x[1] - x[0], b = x[2] - x[0], c = x[3] - x[0];
  const Vec3 bc = b.cross(c), ca = c.cross(a), ab = a.cross(b);
  const double det = a.dot(bc);  // 6 V
  TetShape s;
  s.volume = det / 6.0;
  // Rows of the inverse of [a b c]: grad N_1..3; grad N_0 closes the sum.
  // One division, not nine: a division costs the kernel as much as ten
  // products (this reorders the rounding, not the formula).
  const double inverse = 1.0 / det;
  s.gradient[1] = bc * inverse;
  s.gradient[2] = ca * inverse;
  s.gradient[3] = ab * inverse;
  s.gradient[0] = -(s.gradient[1] + s.gradient[2] + s.gradient[3]);
  return s;
}

// The smallest altitude, 3 V / largest face area (m; 0 when degenerate).
double tet_smallest_altitude(const std::array<Vec3, 4>& corner_position_m);

// Longest edge / smallest altitude (-; infinite when degenerate): sqrt(3/2)
// = 1.22 for the regular tetrahedron, large for slivers, needles and caps.
double tet_aspect_ratio(const std::array<Vec3, 4>& corner_position_m);

// The stable-step length 1 / sqrt(sum_a |grad N_a|^2) = 1 / sqrt(sum_a 1/h_a^2)
// (m; 0 when degenerate): dt <= this / c_d bounds the element's highest
// frequency for lumped mass (docs/solids.md, "Stable step").
double tet_stable_length(const std::array<Vec3, 4>& corner_position_m);

}  // namespace gfem
