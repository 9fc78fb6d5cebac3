#pragma once
// `gfem run` of a scenario with [analysis] type = "modal" (docs/scenarios.md,
// "Modal analysis"): tasks/modal_analysis.hpp with the VTK mode shapes where
// the build has them, its failures told as exit codes.
#include <filesystem>
#include <string>

#include "scenarios/scenario.hpp"

namespace gfem {

// 0 when solved and written; 2 for a model that cannot be posed (a
// degenerate element); 3 when the eigensolver fails (the folder is left
// as it was) or a file cannot be written. A folder another run holds
// throws OutputLockError (exit 1 from main).
int run_modal(const std::string& file, const Scenario& scenario, const std::filesystem::path& out_dir);

}  // namespace gfem
