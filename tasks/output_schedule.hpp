#pragma once
// The steps at which a run hands out snapshots (frames, VTK files): every
// `every_s` seconds of simulated time and at chosen times. A snapshot is the
// synchronised state of a step n (central_difference.hpp), the same instant
// as a series.csv row, at t = n dt.
#include <cstdint>
#include <vector>

namespace gfem {

// Sorted and without repeats. `every_s` (0: none) is rounded to whole
// steps, max(1, round(every_s / dt)), counted from step 0; a time t maps to
// step round(t / dt). A run of last_step steps synchronises steps
// 0 .. last_step - 1, so a step past that (the end time itself) is taken at
// last_step - 1.
std::vector<std::uint64_t> scheduled_steps(double every_s, const std::vector<double>& times_s, double dt_s,
                                           std::uint64_t last_step);

}  // namespace gfem
