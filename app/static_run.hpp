#pragma once
// `gfem run` on a scenario with [analysis] type = "static" (docs/scenarios.md,
// "[analysis]"): K u = F, then nodes.csv, the kinds' element tables and the
// deformed mesh as VTK files, in an output folder kept as a dynamic run's is.
#include <filesystem>
#include <string>

#include "scenarios/scenario.hpp"
#include "solver/structure/static_solve.hpp"

namespace gfem {

// Exit status: 0, 2 (the model has no unique answer: an unsupported part, a
// mechanism, a degenerate element), 3 (the solve or its reaction check failed).
int run_static_analysis(const std::string& file, const Scenario& scenario, const std::filesystem::path& out_dir,
                        SparseSolver solver);

}  // namespace gfem
