#include "solver/elements/tet/tet_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gfem {

double tet_smallest_altitude(const std::array<Vec3, 4>& x) {
  const double six_volume = std::abs((x[1] - x[0]).dot((x[2] - x[0]).cross(x[3] - x[0])));
  double largest_face = 0.0;  // twice the area
  for (int a = 0; a < 4; ++a) {
    const Vec3& p = x[(a + 1) % 4];
    largest_face = std::max(largest_face, (x[(a + 2) % 4] - p).cross(x[(a + 3) % 4] - p).norm());
  }
  return largest_face > 0.0 ? six_volume / largest_face : 0.0;
}

double tet_aspect_ratio(const std::array<Vec3, 4>& x) {
  double longest = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (x[b] - x[a]).norm());
  const double h = tet_smallest_altitude(x);
  return h > 0.0 ? longest / h : std::numeric_limits<double>::infinity();
}

double tet_stable_length(const std::array<Vec3, 4>& x) {
  const TetShape s = tet_shape(x);
  if (!(std::abs(s.volume) > 0.0)) return 0.0;
  double sum = 0.0;
  for (const Vec3& g : s.gradient) sum += g.squaredNorm();
  return std::isfinite(sum) ? 1.0 / std::sqrt(sum) : 0.0;
}

}  // namespace gfem
