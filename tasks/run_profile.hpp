#pragma once
// Where a run's wall time went (`gfem run --profile`, issue 5): the step
// graph's per-stage timers, the run loop's output work, and the rest.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "tasks/step_graph.hpp"

namespace gfem {

struct RunProfile {
  std::array<double, kStageCount> stage_s{};  // StepGraph::stage_seconds() of the run
  double output_s = 0.0;  // rows, snapshots, checkpoints, the final tables (RunSummary::output_s)
  double wall_s = 0.0;    // the whole run loop (RunSummary::wall_s)
  std::uint64_t steps = 0;
  std::size_t particles = 0;
  std::size_t elements = 0;  // finite elements of every kind: with any, element forces overlap the contact branch
};

// A table, one row per stage, then output, other and total: wall seconds,
// percent of the total, and ns per particle-step ("-" without particles).
// "other" is what no timer covers (the graph's own scheduling, progress
// reports, the loop); element forces run beside bin/detect/contact, so with
// elements the stages overlap and "other" can be negative (the table says so).
std::string format_profile(const RunProfile& p);

}  // namespace gfem
