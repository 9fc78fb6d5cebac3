#pragma once
// Runs a simulation to its end time, writing output at the probe interval,
// and stops cleanly at the first failed step (DESIGN.md rule 6).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tasks/simulation.hpp"

namespace gfem {

struct RunPlan {
  double end_time = 0.0;       // s
  double probe_every = 0.0;    // s; 0: every step
  std::vector<std::uint32_t> probed_spheres;
  std::optional<std::filesystem::path> output_dir;  // empty: write nothing
};

struct RunProgress {
  std::uint64_t step = 0;
  std::uint64_t total_steps = 0;
  double wall_s = 0.0;
};

struct RunSummary {
  std::uint64_t steps = 0;
  std::size_t particles = 0;
  double wall_s = 0.0;
  double particle_steps_per_s = 0.0;
  std::uint64_t state_hash = 0;
  std::uint64_t rebuilds = 0;
  bool failed = false;
  std::string failure;  // what went wrong, when failed
};

// Steps of dt that reach end_time (the last step may overshoot by < dt).
std::uint64_t steps_to_reach(double end_time, double dt);

RunSummary run_to_end(Simulation& sim, const RunPlan& plan,
                      const std::function<void(const RunProgress&)>& on_progress = {});

}  // namespace gfem
