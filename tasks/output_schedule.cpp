#include "tasks/output_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace gfem {

std::vector<std::uint64_t> scheduled_steps(double every_s, const std::vector<double>& times_s, double dt_s,
                                           std::uint64_t last_step) {
  std::vector<std::uint64_t> steps;
  if (last_step == 0) return steps;
  const std::uint64_t final_step = last_step - 1;
  if (every_s > 0.0) {
    const auto stride = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(every_s / dt_s)));
    for (std::uint64_t n = 0; n <= last_step; n += stride) steps.push_back(std::min(n, final_step));
  }
  for (const double t : times_s)
    steps.push_back(std::min(static_cast<std::uint64_t>(std::llround(std::max(t, 0.0) / dt_s)), final_step));
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  return steps;
}

}  // namespace gfem
