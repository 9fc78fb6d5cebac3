#include "scenarios/triangle_walls.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace gfem {

namespace {

using Face = std::array<Vec3, 4>;

void require_positive(double value, const char* what) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(std::string(what) + " must be finite and positive");
}

// Faces to triangles, corners that are the same point (to the bit: the
// generators build shared corners from the same numbers) made one point.
TriangleMesh triangulate(const std::vector<Face>& faces) {
  TriangleMesh mesh;
  auto point = [&](const Vec3& x) {
    const auto it = std::find(mesh.points.begin(), mesh.points.end(), x);
    if (it != mesh.points.end()) return static_cast<std::uint32_t>(it - mesh.points.begin());
    mesh.points.push_back(x);
    return static_cast<std::uint32_t>(mesh.points.size() - 1);
  };
  for (const Face& f : faces) {
    const std::uint32_t a = point(f[0]), b = point(f[1]), c = point(f[2]), d = point(f[3]);
    mesh.triangles.push_back({a, b, c});
    mesh.triangles.push_back({a, c, d});
  }
  return mesh;
}

// The corners of the square (rectangle) of widths wx, wy centred at `centre`,
// counter-clockwise seen from +z, from (-x, -y).
std::array<Vec3, 4> rectangle(const Vec3& centre, double wx, double wy) {
  const double hx = 0.5 * wx, hy = 0.5 * wy;
  return {centre + Vec3(-hx, -hy, 0.0), centre + Vec3(hx, -hy, 0.0), centre + Vec3(hx, hy, 0.0),
          centre + Vec3(-hx, hy, 0.0)};
}

// The four faces between a lower and an upper ring of corners.
void add_sides(const std::array<Vec3, 4>& lower, const std::array<Vec3, 4>& upper, std::vector<Face>& faces) {
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t next = (i + 1) % 4;
    faces.push_back({lower[i], lower[next], upper[next], upper[i]});
  }
}

}  // namespace

TriangleMesh triangulated_plate(const Vec3& corner, const Vec3& edge_a_m, const Vec3& edge_b_m) {
  if (!(edge_a_m.cross(edge_b_m).norm() > 1e-12 * edge_a_m.norm() * edge_b_m.norm()))
    throw std::invalid_argument("plate: edge_a and edge_b are parallel");
  return triangulate({{corner, corner + edge_a_m, corner + edge_a_m + edge_b_m, corner + edge_b_m}});
}

TriangleMesh triangulated_open_box(const Vec3& floor_centre, double width_x_m, double width_y_m, double height_m) {
  require_positive(width_x_m, "width_x");
  require_positive(width_y_m, "width_y");
  require_positive(height_m, "height");
  const auto floor = rectangle(floor_centre, width_x_m, width_y_m);
  const auto top = rectangle(floor_centre + Vec3(0.0, 0.0, height_m), width_x_m, width_y_m);
  std::vector<Face> faces{{floor[0], floor[1], floor[2], floor[3]}};
  add_sides(floor, top, faces);
  return triangulate(faces);
}

TriangleMesh triangulated_hopper(const Vec3& outlet_centre, double top_width_m, double outlet_width_m,
                                 double height_m) {
  require_positive(top_width_m, "top_width");
  require_positive(outlet_width_m, "outlet_width");
  require_positive(height_m, "height");
  if (top_width_m < outlet_width_m) throw std::invalid_argument("hopper: the top is narrower than the outlet");
  std::vector<Face> faces;
  add_sides(rectangle(outlet_centre, outlet_width_m, outlet_width_m),
            rectangle(outlet_centre + Vec3(0.0, 0.0, height_m), top_width_m, top_width_m), faces);
  return triangulate(faces);
}

}  // namespace gfem
