// Snapshot schedules: which steps a run hands out for frames and VTK files.
#include <catch2/catch.hpp>

#include <cmath>

#include "tasks/output_schedule.hpp"

using gfem::scheduled_steps;

TEST_CASE("chosen times map to the nearest step, the end time to the last synchronised step", "[output]") {
  // The paper's frames: 0, 0.5, 1.0 and 1.5 s of a 1.5 s run at dt = 1e-5 s.
  const double dt = 1e-5;
  const std::uint64_t last_step = 150000;
  const auto steps = scheduled_steps(0.0, {0.0, 0.5, 1.0, 1.5}, dt, last_step);
  REQUIRE(steps.size() == 4);
  CHECK(steps[0] == 0);
  CHECK(steps[1] == 50000);
  CHECK(steps[2] == 100000);
  // Step 150000 would need one more step; the run's last synchronised state is step 149999.
  CHECK(steps[3] == last_step - 1);
}

TEST_CASE("a period is counted in whole steps from step 0", "[output]") {
  const double dt = 1e-3;
  const std::uint64_t last_step = 10;
  const double every = GENERATE(2e-3, 2.2e-3, 1.8e-3);  // all round to 2 steps
  CAPTURE(every);
  const auto steps = scheduled_steps(every, {}, dt, last_step);
  // 0, 2, 4, 6, 8, and 10 (the end) taken at step 9.
  const std::vector<std::uint64_t> expected{0, 2, 4, 6, 8, 9};
  CHECK(steps == expected);
}

TEST_CASE("a period shorter than a step gives every step", "[output]") {
  const auto steps = scheduled_steps(1e-9, {}, 1e-3, 4);
  const std::vector<std::uint64_t> expected{0, 1, 2, 3};
  CHECK(steps == expected);
}

TEST_CASE("times and a period merge into one sorted schedule without repeats", "[output]") {
  const auto steps = scheduled_steps(0.5, {0.25, 0.5, 0.75}, 0.05, 20);
  const std::vector<std::uint64_t> expected{0, 5, 10, 15, 19};
  CHECK(steps == expected);
}

TEST_CASE("nothing asked, or a run of no steps, schedules nothing", "[output]") {
  CHECK(scheduled_steps(0.0, {}, 1e-3, 100).empty());
  CHECK(scheduled_steps(1e-3, {0.0}, 1e-3, 0).empty());
}
