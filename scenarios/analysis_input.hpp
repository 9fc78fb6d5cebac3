#pragma once
// [analysis]: which analysis a scenario asks for (scenarios/analysis_settings.hpp).
#include <toml++/toml.h>

#include <string>

#include "scenarios/scenario.hpp"

namespace gfem {

// Reads the optional [analysis] table into out.analysis (a dynamic run
// without it). Read before [run]: a static or modal scenario needs no dt.
void read_analysis(const toml::table& root, const std::string& file, Scenario& out);

// A static or modal scenario with spheres is refused (ScenarioError at the
// first sphere entry, naming every one): contact is not part of K.
void refuse_structural_spheres(const Scenario& scenario);

// A nonlinear static scenario (geometry = "nonlinear") with a shell mesh or
// an updated_lagrangian solid is refused (ScenarioError at the first such
// mesh): they are rate forms, with no internal force R(u).
void refuse_nonlinear_rate_forms(const Scenario& scenario);

}  // namespace gfem
