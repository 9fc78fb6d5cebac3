#pragma once
// [output]: PNG frames and VTK XML files, and how frames look (docs/scenarios.md).
#include <toml++/toml.h>

#include <optional>
#include <string>

#include "scenarios/scenario.hpp"
#include "scenarios/toml_reader.hpp"

namespace gfem {

// Reads the optional [output] table into out.output (defaults without it);
// times are checked against out.run, so [run] is read first.
void read_output(const toml::table& root, const std::string& file, Scenario& out);

// [output] of a static analysis: frames_every or frame_times ask for one
// picture of the solution (static.png), with the frames' look keys and
// deformation_scale; the time-history keys are ignored with a warning.
// A [[plane]]'s, [[shell_mesh]]'s or [[solid_mesh]]'s own `load_point`
// (m), the point of its wall load's moment: it needs [output] wall_loads
// (read first); ignored with a warning in a static or modal analysis.
std::optional<Vec3> read_wall_load_point(const TableReader& t, Scenario& out);

void read_static_output(const toml::table& root, const std::string& file, Scenario& out);

}  // namespace gfem
