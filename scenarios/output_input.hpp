#pragma once
// [output]: PNG frames and VTK XML files, and how frames look (docs/scenarios.md).
#include <toml++/toml.h>

#include <string>

#include "scenarios/scenario.hpp"

namespace gfem {

// Reads the optional [output] table into out.output (defaults without it);
// times are checked against out.run, so [run] is read first.
void read_output(const toml::table& root, const std::string& file, Scenario& out);

// [output] of a static analysis: frames_every or frame_times ask for one
// picture of the solution (static.png), with the frames' look keys and
// deformation_scale; the time-history keys are ignored with a warning.
void read_static_output(const toml::table& root, const std::string& file, Scenario& out);

}  // namespace gfem
