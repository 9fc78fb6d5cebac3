// Plate and open box generators, and the node selections. The hopper, which
// needs graded rows, lives in shell_mesh_hopper.cpp.
#include "scenarios/shell_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gfem {

namespace {

// A mesh past this many points is a mistyped size, not a model to build.
constexpr double max_points = 5e7;

void require_positive(double value, const char* what) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument(std::string(what) + " must be finite and positive");
}

void require_feasible(double point_count) {
  if (point_count > max_points)
    throw std::invalid_argument("shell mesh: the target size asks for more than 5e7 points");
}

std::vector<std::uint32_t> sorted_unique(std::vector<std::uint32_t> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace

std::uint32_t edge_divisions(double length_m, double target_size_m) {
  require_positive(length_m, "edge length");
  require_positive(target_size_m, "target element size");
  // A length that is an exact multiple of the size, give or take round-off,
  // must not gain a sliver division.
  const double count = std::max(1.0, std::ceil(length_m / target_size_m * (1.0 - 1e-12)));
  require_feasible(count);
  return static_cast<std::uint32_t>(count);
}

ShellMesh rectangular_plate(const Vec3& corner, const Vec3& edge_a_m, const Vec3& edge_b_m, double target_size_m) {
  const std::uint32_t na = edge_divisions(edge_a_m.norm(), target_size_m);
  const std::uint32_t nb = edge_divisions(edge_b_m.norm(), target_size_m);
  require_feasible((na + 1.0) * (nb + 1.0));
  if (edge_a_m.cross(edge_b_m).norm() <= 1e-12 * edge_a_m.norm() * edge_b_m.norm())
    throw std::invalid_argument("rectangular_plate: edge_a and edge_b are parallel");

  ShellMesh mesh;
  auto id = [&](std::uint32_t i, std::uint32_t j) { return j * (na + 1) + i; };
  mesh.points.reserve(static_cast<std::size_t>(na + 1) * (nb + 1));
  for (std::uint32_t j = 0; j <= nb; ++j)
    for (std::uint32_t i = 0; i <= na; ++i)
      mesh.points.push_back(corner + edge_a_m * (static_cast<double>(i) / na) + edge_b_m * (static_cast<double>(j) / nb));
  // Counter-clockwise in (a, b): the normal is along a x b.
  for (std::uint32_t j = 0; j < nb; ++j)
    for (std::uint32_t i = 0; i < na; ++i) mesh.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});

  auto& sets = mesh.node_sets;
  for (std::uint32_t i = 0; i <= na; ++i) {
    sets["edge_a0"].push_back(id(i, 0));
    sets["edge_a1"].push_back(id(i, nb));
  }
  for (std::uint32_t j = 0; j <= nb; ++j) {
    sets["edge_b0"].push_back(id(0, j));
    sets["edge_b1"].push_back(id(na, j));
  }
  sets["corners"] = {id(0, 0), id(na, 0), id(0, nb), id(na, nb)};
  std::vector<std::uint32_t> boundary;
  for (const char* edge : {"edge_a0", "edge_a1", "edge_b0", "edge_b1"})
    boundary.insert(boundary.end(), sets[edge].begin(), sets[edge].end());
  sets["boundary"] = std::move(boundary);
  for (auto& [name, ids] : sets) ids = sorted_unique(std::move(ids));
  return mesh;
}

ShellMesh open_box(const Vec3& floor_centre, double width_x_m, double width_y_m, double height_m,
                   double target_size_m) {
  const std::uint32_t nx = edge_divisions(width_x_m, target_size_m);
  const std::uint32_t ny = edge_divisions(width_y_m, target_size_m);
  const std::uint32_t nz = edge_divisions(height_m, target_size_m);
  require_feasible((nx + 1.0) * (ny + 1.0) + 2.0 * (nx + ny) * nz);

  // Nodes live on the box's lattice (i, j, k); a node on a corner edge is met
  // by two faces and must become one point, so each face asks the lattice.
  ShellMesh mesh;
  std::map<std::array<std::uint32_t, 3>, std::uint32_t> lattice;
  const Vec3 origin = floor_centre - Vec3(0.5 * width_x_m, 0.5 * width_y_m, 0.0);
  auto node = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    const auto [it, added] = lattice.try_emplace({i, j, k}, static_cast<std::uint32_t>(mesh.points.size()));
    if (added)
      mesh.points.push_back(origin + Vec3(width_x_m * i / nx, width_y_m * j / ny, height_m * k / nz));
    return it->second;
  };
  // Corners of a cell listed counter-clockwise seen from the inside.
  auto quad = [&](std::array<std::uint32_t, 3> a, std::array<std::uint32_t, 3> b, std::array<std::uint32_t, 3> c,
                  std::array<std::uint32_t, 3> d) {
    mesh.quads.push_back(
        {node(a[0], a[1], a[2]), node(b[0], b[1], b[2]), node(c[0], c[1], c[2]), node(d[0], d[1], d[2])});
  };

  // Floor, normal +z (up, into the box).
  for (std::uint32_t j = 0; j < ny; ++j)
    for (std::uint32_t i = 0; i < nx; ++i) quad({i, j, 0}, {i + 1, j, 0}, {i + 1, j + 1, 0}, {i, j + 1, 0});
  for (std::uint32_t k = 0; k < nz; ++k) {
    // Walls at y = min (normal +y) and y = max (normal -y): x then z, or z then x.
    for (std::uint32_t i = 0; i < nx; ++i) {
      quad({i, 0, k}, {i, 0, k + 1}, {i + 1, 0, k + 1}, {i + 1, 0, k});
      quad({i, ny, k}, {i + 1, ny, k}, {i + 1, ny, k + 1}, {i, ny, k + 1});
    }
    // Walls at x = min (normal +x) and x = max (normal -x).
    for (std::uint32_t j = 0; j < ny; ++j) {
      quad({0, j, k}, {0, j + 1, k}, {0, j + 1, k + 1}, {0, j, k + 1});
      quad({nx, j, k}, {nx, j, k + 1}, {nx, j + 1, k + 1}, {nx, j + 1, k});
    }
  }

  auto& sets = mesh.node_sets;
  for (const auto& [ijk, id] : lattice) {
    const auto [i, j, k] = ijk;
    const bool on_wall = i == 0 || i == nx || j == 0 || j == ny;
    if (k == 0) sets["floor"].push_back(id);
    if (k == 0 && on_wall) sets["floor_edges"].push_back(id);
    if (k == nz) sets["top_rim"].push_back(id);
    if (on_wall) sets["walls"].push_back(id);
  }
  for (auto& [name, ids] : sets) ids = sorted_unique(std::move(ids));
  return mesh;
}

std::vector<std::uint32_t> nodes_inside_box(const ShellMesh& mesh, const Vec3& lower, const Vec3& upper) {
  std::vector<std::uint32_t> inside;
  for (std::uint32_t i = 0; i < mesh.points.size(); ++i) {
    const Vec3& p = mesh.points[i];
    if ((p.array() >= lower.array()).all() && (p.array() <= upper.array()).all()) inside.push_back(i);
  }
  return inside;
}

std::uint32_t nearest_node(const ShellMesh& mesh, const Vec3& point) {
  if (mesh.points.empty()) throw std::invalid_argument("nearest_node: the mesh has no points");
  std::uint32_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < mesh.points.size(); ++i) {
    const double distance = (mesh.points[i] - point).squaredNorm();
    // Strictly closer only: an equally close later point keeps the lower index.
    if (distance < best_distance) {
      best = i;
      best_distance = distance;
    }
  }
  return best;
}

}  // namespace gfem
