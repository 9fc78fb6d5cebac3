#include "scenarios/solid_quality.hpp"

#include <fmt/format.h>

#include <cmath>

#include "solver/elements/tet/tet_geometry.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "solver/elements/tet/tet_stress.hpp"

namespace gfem {

WorstTet worst_tetrahedron(const Model& model, const WallSource& wall) {
  const TetElements& tets = solid_elements(model);
  WorstTet worst;
  std::array<Vec3, 4> worst_x{};
  for (std::uint32_t e = wall.first_element; e < wall.first_element + wall.element_count; ++e) {
    std::array<Vec3, 4> x;
    for (int a = 0; a < 4; ++a) x[a] = model.nodes.position[tets.nodes[e][a]];
    const double ratio = tet_aspect_ratio(x);
    if (ratio > worst.aspect_ratio || e == wall.first_element) {
      worst.aspect_ratio = ratio;
      worst.element = e - wall.first_element;
      worst_x = x;
    }
  }
  if (wall.element_count == 0) return worst;
  const std::uint32_t e = wall.first_element + worst.element;
  worst.stable_step_s = TetKind::stable_step(tets, e, model.materials, model.nodes);
  double longest = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (worst_x[a] - worst_x[b]).norm());
  // A regular tetrahedron of edge L has all altitudes sqrt(2/3) L: its
  // stable length 1 / sqrt(sum 1/h_a^2) is sqrt(2/3) L / 2.
  const double regular_length = std::sqrt(2.0 / 3.0) * longest / 2.0;
  const double length = tet_stable_length(worst_x);
  worst.step_shrink = length > 0.0 ? regular_length / length : INFINITY;
  return worst;
}

std::string aspect_ratio_warning(const WallSource& wall, const WorstTet& worst) {
  if (!(worst.aspect_ratio > kTetAspectWarning)) return {};
  return located_message(
      wall.where, "warning",
      fmt::format("{}: solid '{}': tetrahedron {} has an aspect ratio of {:.3g} (longest edge / smallest altitude; "
                  "above {:.0f}): its stable step, {:.3g} s, is {:.3g} times smaller than a regular tetrahedron's "
                  "with the same longest edge, and dt must stay below 0.9 of the smallest step: remesh it to take a "
                  "larger dt",
                  wall.entry, wall.name, worst.element, worst.aspect_ratio, kTetAspectWarning, worst.stable_step_s,
                  worst.step_shrink));
}

}  // namespace gfem
