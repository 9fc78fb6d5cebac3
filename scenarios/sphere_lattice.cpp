#include "scenarios/sphere_lattice.hpp"

#include <cmath>

namespace gfem {

std::vector<Vec3> lattice_centres(Lattice lattice, double r, double gap, const Vec3& lower, const Vec3& upper) {
  const double a = 2.0 * r + gap;
  // Round-off must not drop a sphere that touches the box exactly.
  const double slack = 1e-9 * a;
  const Vec3 lo = lower + Vec3::Constant(r - slack);
  const Vec3 hi = upper - Vec3::Constant(r - slack);
  std::vector<Vec3> centres;
  if ((hi - lo).minCoeff() < 0.0) return centres;

  if (lattice == Lattice::cubic) {
    const auto count = [&](int k) { return static_cast<int>(std::floor((hi[k] - lo[k]) / a)) + 1; };
    for (int k = 0; k < count(2); ++k)
      for (int j = 0; j < count(1); ++j)
        for (int i = 0; i < count(0); ++i) centres.push_back(lo + a * Vec3(i, j, k));
    return centres;
  }
  const double row_pitch = a * std::sqrt(3.0) / 2.0;
  const double layer_pitch = a * std::sqrt(2.0 / 3.0);
  for (int layer = 0;; ++layer) {
    const double z = lo.z() + layer * layer_pitch;
    if (z > hi.z()) break;
    const bool b_layer = layer % 2 == 1;
    // B sites sit over the centroids of A triangles.
    const double y0 = lo.y() + (b_layer ? a * std::sqrt(3.0) / 6.0 : 0.0);
    for (int row = 0;; ++row) {
      const double y = y0 + row * row_pitch;
      if (y > hi.y()) break;
      const double shift = std::fmod((row % 2 == 1 ? 0.5 * a : 0.0) + (b_layer ? 0.5 * a : 0.0), a);
      for (int i = 0; lo.x() + shift + i * a <= hi.x(); ++i) centres.emplace_back(lo.x() + shift + i * a, y, z);
    }
  }
  return centres;
}

}  // namespace gfem
