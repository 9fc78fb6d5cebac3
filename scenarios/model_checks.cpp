#include "scenarios/model_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "solver/elements/shell_quad.hpp"
#include "solver/integration/stable_time_step.hpp"

namespace gfem {

const char* out_of_range_word(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return "infinite";
  if (value == 0.0) return "zero";
  return "negative";
}

namespace {

constexpr DofMask kRotationsFixed = 0x38;

// What is wrong with node v's mass or inertia, or empty.
std::string node_defect(const NodeStore& nodes, std::uint32_t v) {
  const double m = nodes.mass[v], j = nodes.rotary_inertia[v];
  if (!finite_positive(m)) return fmt::format("node {} has a mass of {} kg ({})", v, m, out_of_range_word(m));
  // A node whose rotations are all fixed (a rigid wall's) needs no inertia.
  const bool needs_inertia = (nodes.fixed[v] & kRotationsFixed) != kRotationsFixed;
  if (!std::isfinite(j) || j < 0.0 || (needs_inertia && j == 0.0))
    return fmt::format("node {} has a rotary inertia of {} kg m2 ({})", v, j, out_of_range_word(j));
  return {};
}

void check_spheres(const Scenario& s, std::vector<bool>& claimed) {
  const Model& model = s.model;
  for (const SphereSource& src : s.sphere_sources)
    for (std::uint32_t i = src.first_sphere; i < src.first_sphere + src.count; ++i) {
      const std::uint32_t v = model.spheres.node[i];
      claimed[v] = true;
      const double r = model.spheres.radius[i];
      const Material& m = model.materials[model.spheres.material[i]];
      std::string defect = node_defect(model.nodes, v);
      const double step = rayleigh_time_step(r, m.density, m.shear_modulus(), m.poisson);
      if (defect.empty() && !finite_positive(step))
        defect = fmt::format("its Rayleigh time step is {} s ({})", step, out_of_range_word(step));
      if (!defect.empty())
        throw ScenarioError(src.radius_where,
                            fmt::format("{}.radius: sphere {} of radius {} m and material '{}' (density {} kg/m3): "
                                        "{}; the radius is out of the range this material can take",
                                        src.entry, i, r, m.name, m.density, defect));
    }
}

// What is wrong with facet f or the elements of `wall`, or empty.
std::string surface_defect(const Model& model, const WallSource& wall) {
  const auto& x = model.nodes.position;
  for (std::uint32_t f = wall.first_facet; f < wall.first_facet + wall.facet_count; ++f) {
    const auto& c = model.facets.nodes[f];
    const double area = model.facets.is_triangle(f) ? 0.5 * (x[c[1]] - x[c[0]]).cross(x[c[2]] - x[c[0]]).norm()
                                                    : 0.5 * (x[c[2]] - x[c[0]]).cross(x[c[3]] - x[c[1]]).norm();
    if (!finite_positive(area))
      return fmt::format("facet {} has an area of {} m2 ({})", f - wall.first_facet, area, out_of_range_word(area));
    // A solid's facets are its faces (half thickness 0); a wall's lie half its thickness off them.
    const double h = model.facets.half_thickness[f];
    const bool solid_face = wall.element_kind == kind_index<TetKind> && h == 0.0;
    if (!solid_face && !finite_positive(h))
      return fmt::format("facet {} has a half thickness of {} m ({})", f - wall.first_facet, h, out_of_range_word(h));
  }
  std::string defect;
  for_each_element_kind([&]<class Kind>() {
    if (wall.element_kind != kind_index<Kind> || !defect.empty()) return;
    for (std::uint32_t e = wall.first_element; e < wall.first_element + wall.element_count && defect.empty(); ++e) {
      const double step = Kind::stable_step(model.elements.of<Kind>(), e, model.materials, model.nodes);
      if (!finite_positive(step))
        defect = fmt::format("{} {} has a stable step of {} s ({})", Kind::name, e - wall.first_element, step,
                             out_of_range_word(step));
    }
  });
  return defect;
}

void check_walls(const Scenario& s, std::vector<bool>& claimed) {
  const Model& model = s.model;
  for (const WallSource& wall : s.walls) {
    std::string defect = surface_defect(model, wall);
    for (std::uint32_t v = wall.first_node; v < wall.first_node + wall.node_count; ++v) {
      claimed[v] = true;
      if (defect.empty()) defect = node_defect(model.nodes, v);
    }
    if (!defect.empty())
      throw ScenarioError(wall.size_where.line > 0 ? wall.size_where : wall.where,
                          fmt::format("{}.{}: wall '{}': {}; the mesh's size or thickness is out of the range "
                                      "its material can take",
                                      wall.entry, wall.size_key.empty() ? "thickness" : wall.size_key, wall.name, defect));
  }
}

}  // namespace

void check_model_quantities(const Scenario& s) {
  std::vector<bool> claimed(s.model.nodes.size(), false);
  check_spheres(s, claimed);
  check_walls(s, claimed);
  for (std::uint32_t v = 0; v < s.model.nodes.size(); ++v) {
    if (claimed[v]) continue;
    const std::string defect = node_defect(s.model.nodes, v);
    if (!defect.empty()) throw ScenarioError({s.file, 0, 0}, fmt::format("the model's {}", defect));
  }
}

}  // namespace gfem
