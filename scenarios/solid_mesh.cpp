#include "scenarios/solid_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <tuple>

#include "scenarios/shell_mesh.hpp"

namespace gfem {

std::vector<std::array<std::uint32_t, 4>> freudenthal_tetrahedra(std::size_t nx, std::size_t ny, std::size_t nz) {
  const auto node = [&](const std::array<std::size_t, 3>& at) {
    return static_cast<std::uint32_t>(at[0] + (nx + 1) * (at[1] + (ny + 1) * at[2]));
  };
  std::vector<std::array<std::uint32_t, 4>> tets;
  tets.reserve(6 * nx * ny * nz);
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        std::array<int, 3> axes{0, 1, 2};
        do {  // one tetrahedron per order of the three axes along the diagonal
          std::array<std::size_t, 3> at{i, j, k};
          std::array<std::uint32_t, 4> corner;
          corner[0] = node(at);
          for (int s = 0; s < 3; ++s) {
            ++at[axes[s]];
            corner[s + 1] = node(at);
          }
          tets.push_back(corner);
        } while (std::next_permutation(axes.begin(), axes.end()));
      }
  return tets;
}

std::vector<BoundaryFace> boundary_faces(const std::vector<std::array<std::uint32_t, 4>>& tets) {
  // Each face by its sorted corners, with the element and face it came from:
  // sorted, a face that appears once is on the boundary.
  using Face = std::tuple<std::array<std::uint32_t, 3>, std::uint32_t, std::uint8_t>;
  std::vector<Face> faces;
  faces.reserve(4 * tets.size());
  for (std::size_t e = 0; e < tets.size(); ++e)
    for (std::uint8_t opposite = 0; opposite < 4; ++opposite) {
      std::array<std::uint32_t, 3> key;
      for (int a = 0, n = 0; a < 4; ++a)
        if (a != opposite) key[n++] = tets[e][a];
      std::sort(key.begin(), key.end());
      faces.emplace_back(key, static_cast<std::uint32_t>(e), opposite);
    }
  std::sort(faces.begin(), faces.end());
  std::vector<BoundaryFace> once;
  for (std::size_t f = 0; f < faces.size();) {
    std::size_t g = f + 1;
    while (g < faces.size() && std::get<0>(faces[g]) == std::get<0>(faces[f])) ++g;
    if (g == f + 1) once.push_back({std::get<1>(faces[f]), std::get<2>(faces[f])});
    f = g;
  }
  // Element order: the same mesh, the same facets.
  std::sort(once.begin(), once.end(), [](const BoundaryFace& a, const BoundaryFace& b) {
    return std::tie(a.element, a.opposite) < std::tie(b.element, b.opposite);
  });
  return once;
}

std::vector<std::array<std::uint32_t, 3>> boundary_triangles(const std::vector<Vec3>& points,
                                                             const std::vector<std::array<std::uint32_t, 4>>& tets) {
  const std::vector<BoundaryFace> once = boundary_faces(tets);
  std::vector<std::array<std::uint32_t, 3>> boundary;
  boundary.reserve(once.size());
  for (const auto& [e, opposite] : once) {
    std::array<std::uint32_t, 3> t;
    for (int a = 0, n = 0; a < 4; ++a)
      if (a != opposite) t[n++] = tets[e][a];
    // Outward: the normal (x1 - x0) x (x2 - x0) points away from the corner opposite.
    const Vec3 normal = (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]);
    if (normal.dot(points[tets[e][opposite]] - points[t[0]]) > 0.0) std::swap(t[1], t[2]);
    boundary.push_back(t);
  }
  return boundary;
}

void set_boundary(SolidMesh& mesh) {
  mesh.boundary = boundary_triangles(mesh.points, mesh.tets);
  mesh.boundary_face = boundary_faces(mesh.tets);
}

void finish_generated_mesh(SolidMesh& mesh) {
  const auto& x = mesh.points;
  for (auto& t : mesh.tets)
    if ((x[t[1]] - x[t[0]]).dot((x[t[2]] - x[t[0]]).cross(x[t[3]] - x[t[0]])) < 0.0) std::swap(t[2], t[3]);
  constexpr std::uint32_t kUnused = ~std::uint32_t{0};
  std::vector<std::uint32_t> renumbered(mesh.points.size(), kUnused);
  std::vector<Vec3> kept;
  // Kept points in their old order, so that the numbering follows the mesher's.
  for (const auto& t : mesh.tets)
    for (const std::uint32_t p : t) renumbered[p] = 0;
  for (std::size_t p = 0; p < mesh.points.size(); ++p)
    if (renumbered[p] != kUnused) {
      renumbered[p] = static_cast<std::uint32_t>(kept.size());
      kept.push_back(mesh.points[p]);
    }
  for (auto& t : mesh.tets)
    for (std::uint32_t& p : t) p = renumbered[p];
  for (auto it = mesh.node_sets.begin(); it != mesh.node_sets.end();) {
    std::vector<std::uint32_t> set;
    for (const std::uint32_t p : it->second)
      if (renumbered[p] != kUnused) set.push_back(renumbered[p]);
    it->second = std::move(set);
    it = it->second.empty() ? mesh.node_sets.erase(it) : std::next(it);
  }
  mesh.points = std::move(kept);
  set_boundary(mesh);
}

SolidMesh tetrahedral_box(const Vec3& corner, const Vec3& size_m, double target_size_m, std::size_t max_tets) {
  std::array<std::size_t, 3> n{};
  for (int d = 0; d < 3; ++d) n[d] = edge_divisions(size_m[d], target_size_m);
  const double count = 6.0 * double(n[0]) * double(n[1]) * double(n[2]);
  if (count > double(max_tets))
    throw std::invalid_argument(fmt::format("makes {:.0f} tetrahedra ({} x {} x {} cells of 6), more than {}", count,
                                            n[0], n[1], n[2], max_tets));
  SolidMesh mesh;
  mesh.points.reserve((n[0] + 1) * (n[1] + 1) * (n[2] + 1));
  for (std::size_t k = 0; k <= n[2]; ++k)
    for (std::size_t j = 0; j <= n[1]; ++j)
      for (std::size_t i = 0; i <= n[0]; ++i) {
        const std::array<std::size_t, 3> at{i, j, k};
        Vec3 x;
        for (int d = 0; d < 3; ++d)  // the far face exactly at corner + size
          x[d] = at[d] == n[d] ? corner[d] + size_m[d] : corner[d] + size_m[d] * double(at[d]) / double(n[d]);
        mesh.points.push_back(x);
        constexpr const char* lower[3] = {"x0", "y0", "z0"};
        constexpr const char* upper[3] = {"x1", "y1", "z1"};
        const auto index = static_cast<std::uint32_t>(mesh.points.size() - 1);
        for (int d = 0; d < 3; ++d) {
          if (at[d] == 0) mesh.node_sets[lower[d]].push_back(index);
          if (at[d] == n[d]) mesh.node_sets[upper[d]].push_back(index);
        }
      }
  mesh.tets = freudenthal_tetrahedra(n[0], n[1], n[2]);
  for (auto& t : mesh.tets) {
    const auto& x = mesh.points;
    if ((x[t[1]] - x[t[0]]).dot((x[t[2]] - x[t[0]]).cross(x[t[3]] - x[t[0]])) < 0.0) std::swap(t[2], t[3]);
  }
  set_boundary(mesh);
  return mesh;
}

}  // namespace gfem
