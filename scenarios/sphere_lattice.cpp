#include "scenarios/sphere_lattice.hpp"

#include <cmath>
#include <cstdint>

namespace gfem {

namespace {

// Calls row(y, z, x0, count) for each row of the lattice: `count` centres at
// x0, x0 + a, ... Cheap per row, so counting does not need the centres.
template <class Row>
void for_each_row(Lattice lattice, double r, double gap, const Vec3& lower, const Vec3& upper, Row&& row) {
  const double a = 2.0 * r + gap;
  // Round-off must not drop a sphere that touches the box exactly.
  const double slack = 1e-9 * a;
  const Vec3 lo = lower + Vec3::Constant(r - slack);
  const Vec3 hi = upper - Vec3::Constant(r - slack);
  if ((hi - lo).minCoeff() < 0.0) return;
  auto along_x = [&](double x0) { return x0 > hi.x() ? 0.0 : std::floor((hi.x() - x0) / a) + 1.0; };

  if (lattice == Lattice::cubic) {
    const double rows_y = std::floor((hi.y() - lo.y()) / a) + 1.0, layers = std::floor((hi.z() - lo.z()) / a) + 1.0;
    for (double k = 0; k < layers; ++k)
      for (double j = 0; j < rows_y; ++j) row(lo.y() + a * j, lo.z() + a * k, lo.x(), along_x(lo.x()));
    return;
  }
  const double row_pitch = a * std::sqrt(3.0) / 2.0;
  const double layer_pitch = a * std::sqrt(2.0 / 3.0);
  for (std::int64_t layer = 0; lo.z() + static_cast<double>(layer) * layer_pitch <= hi.z(); ++layer) {
    const double z = lo.z() + static_cast<double>(layer) * layer_pitch;
    const bool b_layer = layer % 2 == 1;
    // B sites sit over the centroids of A triangles.
    const double y0 = lo.y() + (b_layer ? a * std::sqrt(3.0) / 6.0 : 0.0);
    for (std::int64_t k = 0; y0 + static_cast<double>(k) * row_pitch <= hi.y(); ++k) {
      const double shift = std::fmod((k % 2 == 1 ? 0.5 * a : 0.0) + (b_layer ? 0.5 * a : 0.0), a);
      row(y0 + static_cast<double>(k) * row_pitch, z, lo.x() + shift, along_x(lo.x() + shift));
    }
  }
}

}  // namespace

double lattice_count(Lattice lattice, double r, double gap, const Vec3& lower, const Vec3& upper) {
  // Past about 1e9 spheres nobody needs the exact count, and counting row by
  // row would take a while: the box over the lattice pitches bounds it above.
  const double a = 2.0 * r + gap;
  const Vec3 extent = (upper - lower - Vec3::Constant(2.0 * r)).cwiseMax(0.0);
  const double bound = (extent.x() / a + 2.0) * (extent.y() / (a * std::sqrt(0.75)) + 2.0) *
                       (extent.z() / (a * std::sqrt(2.0 / 3.0)) + 2.0);
  if (bound > 1e9) return bound;
  double total = 0.0;
  for_each_row(lattice, r, gap, lower, upper, [&](double, double, double, double count) { total += count; });
  return total;
}

std::vector<Vec3> lattice_centres(Lattice lattice, double r, double gap, const Vec3& lower, const Vec3& upper) {
  const double a = 2.0 * r + gap;
  std::vector<Vec3> centres;
  for_each_row(lattice, r, gap, lower, upper, [&](double y, double z, double x0, double count) {
    for (double i = 0; i < count; ++i) centres.emplace_back(x0 + i * a, y, z);
  });
  return centres;
}

}  // namespace gfem
