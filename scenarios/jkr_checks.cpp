#include "scenarios/jkr_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/contact/jkr.hpp"

namespace gfem {

namespace {

// The largest radius of the spheres of each material (0: none).
std::vector<double> largest_radius_by_material(const Model& model) {
  std::vector<double> r(model.materials.size(), 0.0);
  for (std::uint32_t i = 0; i < model.spheres.size(); ++i)
    r[model.spheres.material[i]] = std::max(r[model.spheres.material[i]], model.spheres.radius[i]);
  return r;
}

bool has_material(const std::vector<std::uint16_t>& materials, std::uint16_t m) {
  return std::find(materials.begin(), materials.end(), m) != materials.end();
}

std::vector<std::uint16_t> plane_materials(const Model& model) {
  std::vector<std::uint16_t> m;
  for (const Plane& p : model.planes) m.push_back(p.material);
  return m;
}

}  // namespace

void check_jkr_interactions(const Scenario& scenario, const std::vector<JkrInteraction>& interactions) {
  const Model& model = scenario.model;
  const std::vector<double> largest = largest_radius_by_material(model);
  const std::vector<std::uint16_t> planes = plane_materials(model);
  for (const JkrInteraction& j : interactions) {
    const ContactLaw& law = model.interactions.get(j.materials[0], j.materials[1]);
    for (int k = 0; k < 2; ++k) {
      const std::uint16_t sphere = j.materials[k], wall = j.materials[1 - k];
      if (largest[sphere] > 0.0 && has_material(model.facets.material, wall))
        throw ScenarioError(j.where, fmt::format("cohesion = \"jkr\" acts between spheres and on [[plane]] walls only; "
                                                 "facet walls of material '{}' meet spheres of '{}': give that pair "
                                                 "another cohesion (\"sjkr\" acts on facets)",
                                                 model.materials[wall].name, model.materials[sphere].name));
    }
    // |delta_c| = 3 a_c^2 / R* grows with R* (as R*^1/3): the largest R* bounds it.
    double r_eff = 0.0;
    const double ra = largest[j.materials[0]], rb = largest[j.materials[1]];
    if (ra > 0.0 && rb > 0.0) r_eff = ra * rb / (ra + rb);
    for (int k = 0; k < 2; ++k)
      if (has_material(planes, j.materials[1 - k])) r_eff = std::max(r_eff, largest[j.materials[k]]);
    if (r_eff == 0.0) continue;  // meets nothing
    const double reach = -jkr_separation_overlap({law.cohesion.work_of_adhesion, law.effective_young, r_eff});
    if (!(reach < scenario.run.skin))
      throw ScenarioError(j.where, fmt::format("cohesion = \"jkr\" holds a contact until it is pulled {:.4g} m apart "
                                               "(|delta_c| at R* = {:.4g} m), and [run].skin = {} m does not reach "
                                               "that far: the pair lists would drop it first; set skin above {:.4g} m",
                                               reach, r_eff, scenario.run.skin, reach));
  }
}

}  // namespace gfem
