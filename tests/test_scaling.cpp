// Thread scaling (issue 5): the benchmark scenarios, made small, give the
// same bits on 1, 2 and 4 threads when run by the run driver, as `gfem run`
// runs them. The speedup itself is measured by bench/compare.sh, not here:
// CI machines are shared and noisy. test_determinism.cpp holds the
// contract's first test (a frictional pile between planes, stepped by hand);
// these add the run driver, the dense bed of bench/ and walls of facets.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "support/scenarios.hpp"
#include "support/paths.hpp"

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// scenarios/dense.toml (the bed of the LIGGGHTS peer run) with its block cut
// to a corner of the box: 523 touching spheres in 6 layers
// that settle against the floor and two walls.
std::string small_dense_bed() {
  std::string toml = read_text(std::string(gfem_test::gfem_source_dir()) + "/scenarios/dense.toml");
  const std::string full = "max = [0.24, 0.24, 0.225]";
  const std::size_t at = toml.find(full);
  REQUIRE(at != std::string::npos);
  toml.replace(at, full.size(), "max = [-0.04, -0.04, 0.105]");
  return toml;
}

struct Case {
  std::string name;
  std::string toml;
  double end_time;  // s
};

}  // namespace

TEST_CASE("the benchmark scenarios, made small, give the same state_hash on 1, 2 and 4 threads", "[scaling]") {
  const Case c = GENERATE(values<Case>({
      {"dense bed", small_dense_bed(), 0.015},
      {"grains in a shell bin", gfem::test::pile_in_shell_bin_toml(), 0.05},
      {"grains in a rigid facet bin", gfem::test::pile_in_shell_bin_toml(true), 0.05},
  }));
  CAPTURE(c.name);
  const gfem::Scenario scenario = gfem::test::scenario_from(c.toml);
  const gfem::RunSummary serial = gfem::test::run_on_threads(scenario, 1, c.end_time);
  REQUIRE_FALSE(serial.failed);
  INFO("particles " << serial.particles << ", steps " << serial.steps << ", rebuilds " << serial.rebuilds);
  REQUIRE(serial.particles > 100);
  REQUIRE(serial.rebuilds > 1);  // the lists are rebuilt and history carried across
  for (const int threads : {2, 4}) {
    CAPTURE(threads);
    const gfem::RunSummary r = gfem::test::run_on_threads(scenario, threads, c.end_time);
    REQUIRE_FALSE(r.failed);
    CHECK(r.steps == serial.steps);
    CHECK(fmt::format("{:016x}", r.state_hash) == fmt::format("{:016x}", serial.state_hash));
  }
}
