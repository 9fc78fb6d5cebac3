#include "scenarios/solid_shapes.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "scenarios/gmsh_backend.hpp"

namespace gfem {

namespace {

// Gmsh's Delaunay mesher makes about this many tetrahedra per target edge
// cubed of volume (a regular tetrahedron of edge h has h^3 / 8.49; measured
// 5.2 to 8.0 on the tests' cylinders and spheres): used to refuse a size that
// asks for too many elements before meshing.
constexpr double kTetsPerEdgeCubed = 8.5;

void check_size(double length_m, const char* what) {
  if (!(length_m > 0.0) || !std::isfinite(length_m))
    throw std::invalid_argument(fmt::format("{} must be a finite length > 0 m, not {}", what, length_m));
}

void check_count(double volume_m3, double target_size_m, std::size_t max_tets) {
  const double estimate = kTetsPerEdgeCubed * volume_m3 / (target_size_m * target_size_m * target_size_m);
  if (!(estimate <= double(max_tets)))
    throw std::invalid_argument(fmt::format("makes about {:.3g} tetrahedra, more than {}", estimate, max_tets));
}

SolidMesh mesh_of(GmshTetrahedra t) {
  SolidMesh mesh;
  mesh.points = std::move(t.points);
  mesh.tets = std::move(t.tets);
  return mesh;
}

// Points within a millionth of an element of a surface count as on it: Gmsh
// puts boundary nodes on the exact surface up to round-off.
template <class Distance>
std::vector<std::uint32_t> points_where(const std::vector<Vec3>& points, double tolerance_m, Distance&& distance) {
  std::vector<std::uint32_t> set;
  for (std::size_t p = 0; p < points.size(); ++p)
    if (std::abs(distance(points[p])) <= tolerance_m) set.push_back(static_cast<std::uint32_t>(p));
  return set;
}

}  // namespace

SolidMesh tetrahedral_cylinder(const Vec3& base_m, const Vec3& axis_m, double radius_m, double target_size_m,
                               std::size_t max_tets) {
  const double length = axis_m.norm();
  check_size(length, "the axis's length");
  check_size(radius_m, "the radius");
  check_size(target_size_m, "the element size");
  check_count(std::numbers::pi * radius_m * radius_m * length, target_size_m, max_tets);
  SolidMesh mesh =
      mesh_of(gmsh_call([&](const GmshModule& g) { return g.cylinder(base_m, axis_m, radius_m, target_size_m); }));
  const Vec3 along = axis_m / length;
  const double tolerance = 1e-6 * target_size_m;
  mesh.node_sets["bottom"] = points_where(mesh.points, tolerance, [&](const Vec3& x) { return (x - base_m).dot(along); });
  mesh.node_sets["top"] =
      points_where(mesh.points, tolerance, [&](const Vec3& x) { return (x - base_m).dot(along) - length; });
  mesh.node_sets["side"] = points_where(mesh.points, tolerance, [&](const Vec3& x) {
    const Vec3 r = x - base_m;
    return (r - r.dot(along) * along).norm() - radius_m;
  });
  finish_generated_mesh(mesh);
  return mesh;
}

SolidMesh tetrahedral_sphere(const Vec3& centre_m, double radius_m, double target_size_m, std::size_t max_tets) {
  check_size(radius_m, "the radius");
  check_size(target_size_m, "the element size");
  check_count(4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m, target_size_m, max_tets);
  SolidMesh mesh = mesh_of(gmsh_call([&](const GmshModule& g) { return g.sphere(centre_m, radius_m, target_size_m); }));
  mesh.node_sets["surface"] =
      points_where(mesh.points, 1e-6 * target_size_m, [&](const Vec3& x) { return (x - centre_m).norm() - radius_m; });
  finish_generated_mesh(mesh);
  return mesh;
}

}  // namespace gfem
