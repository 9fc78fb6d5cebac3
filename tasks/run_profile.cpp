#include "tasks/run_profile.hpp"

#include <fmt/format.h>

namespace gfem {

std::string format_profile(const RunProfile& p) {
  const double particle_steps = static_cast<double>(p.particles) * static_cast<double>(p.steps);
  auto row = [&](std::string_view name, double seconds) {
    const double percent = p.wall_s > 0.0 ? 100.0 * seconds / p.wall_s : 0.0;
    const std::string ns = particle_steps > 0.0 ? fmt::format("{:.1f}", seconds * 1e9 / particle_steps) : "-";
    return fmt::format("  {:<24} {:>10.3f} {:>7.1f} {:>12}\n", name, seconds, percent, ns);
  };
  std::string out = fmt::format("profile: {} steps, {} particles, {:.3f} s wall\n", p.steps, p.particles, p.wall_s);
  out += fmt::format("  {:<24} {:>10} {:>7} {:>12}\n", "stage", "wall s", "%", "ns/p-step");
  double stages = 0.0;
  for (std::size_t k = 0; k < kStageCount; ++k) {
    out += row(stage_name(static_cast<Stage>(k)), p.stage_s[k]);
    stages += p.stage_s[k];
  }
  out += row("step graph (sum)", stages);
  out += row("output", p.output_s);
  const double other = p.wall_s - stages - p.output_s;
  out += row("other", other);
  out += row("total", p.wall_s);
  if (p.elements > 0)
    out += "  (element internal forces run beside bin/detect/contact: the stages overlap in time, so their sum "
           "can exceed the wall time and 'other' can be negative)\n";
  return out;
}

}  // namespace gfem
