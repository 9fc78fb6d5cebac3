// A sphere whose centre starts inside a solid: the facet check measures
// depths to the boundary faces only, so a sphere further than its radius
// inside would go unnoticed and be pushed out at once by the nearest face's
// normal from the wrong side (or, past half its radius, fail the first step).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "scenarios/scenario_checks.hpp"
#include "solver/detection/cell_grid.hpp"
#include "solver/detection/pair_detection.hpp"
#include "solver/elements/tet/tet_kind.hpp"

namespace gfem {

namespace {

// Whether x lies inside (or on) the right-handed tetrahedron a, b, c, d: on
// the inner side of each of its four faces.
bool inside_tetrahedron(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  auto side = [&](const Vec3& p, const Vec3& q, const Vec3& r) { return (q - p).cross(r - p).dot(x - p); };
  // Faces opposite d, c, b, a, each ordered so that the fourth corner is on its positive side.
  return side(a, b, c) >= 0.0 && side(a, d, b) >= 0.0 && side(a, c, d) >= 0.0 && side(b, d, c) >= 0.0;
}

const WallSource& solid_source(const Scenario& s, std::uint32_t tet) {
  for (const WallSource& w : s.walls)
    if (w.element_kind == kind_index<TetKind> && tet >= w.first_element && tet - w.first_element < w.element_count)
      return w;
  throw std::logic_error(fmt::format("tetrahedron {} belongs to no [[solid_mesh]]", tet));
}

}  // namespace

void check_spheres_outside_solids(const Scenario& scenario) {
  const Model& model = scenario.model;
  const TetElements& tets = solid_elements(model);
  const std::size_t n = model.spheres.size();
  if (n == 0 || tets.size() == 0) return;
  CellGrid grid;
  Bounds bounds;
  for (std::size_t i = 0; i < n; ++i) bounds.include(model.nodes.position[model.spheres.node[i]]);
  plan_grid(grid, bounds, 2.0 * classify_sizes(model.spheres).grid_radius, n);
  assign_cells(grid, model.nodes.position, model.spheres.node, 0, n);
  sort_into_cells(grid);
  const auto& x = model.nodes.position;
  for (std::uint32_t e = 0; e < tets.size(); ++e) {
    const auto& c = tets.nodes[e];
    Bounds box;
    for (const std::uint32_t v : c) box.include(x[v]);
    const auto lo = grid.coordinates(box.lower), hi = grid.coordinates(box.upper);
    for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
          const std::size_t cell = grid.cell_index({i, j, k});
          for (std::uint32_t s = grid.cell_start[cell]; s < grid.cell_start[cell + 1]; ++s) {
            const std::uint32_t sphere = grid.sphere_in_cell[s];
            const Vec3& centre = x[model.spheres.node[sphere]];
            if (!inside_tetrahedron(centre, x[c[0]], x[c[1]], x[c[2]], x[c[3]])) continue;
            const WallSource& w = solid_source(scenario, e);
            const SphereSource& a = sphere_source_of(scenario, sphere);
            throw ScenarioError(a.where, fmt::format("sphere {} ({}) at ({:.6g}, {:.6g}, {:.6g}) m starts inside solid "
                                                   "'{}' ({}, its tetrahedron {}, counted from 0): every sphere "
                                                   "must start outside the solids",
                                                   sphere, a.entry, centre.x(), centre.y(), centre.z(), w.name,
                                                   w.entry, e - w.first_element));
          }
        }
  }
}

}  // namespace gfem
