// Shells inside the real step: a scenario file, the flow graph, the gather
// of corner loads and the central difference with mass damping (dynamic
// relaxation) must bring a loaded plate to Timoshenko's deflection, as the
// serial kernel tests do for the element alone (test_shell_validation.cpp).
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "support/scenarios.hpp"

namespace {

// A 1 m square steel plate, 10 mm thick, 16 x 16 elements, under a uniform
// pressure q along +z, edges pinned or clamped.
std::string loaded_plate(const std::string& fix, double q_pa, double alpha_per_s) {
  return fmt::format(R"(
[run]
dt = 8e-6
end_time = 0.12
mass_damping = {}

[[material]]
name = "steel"
young = 2.1e11
poisson = 0.3
density = 7860.0

[[shell_mesh]]
name = "plate"
shape = "plate"
material = "steel"
thickness = 0.01
element_size = 0.0625
corner = [0.0, 0.0, 0.0]
edge_a = [1.0, 0.0, 0.0]
edge_b = [0.0, 1.0, 0.0]

[[shell_mesh.support]]
node_set = "boundary"
fix = "{}"

[[shell_mesh.load]]
pressure = {}
)",
                     alpha_per_s, fix, q_pa);
}

}  // namespace

TEST_CASE("a plate under pressure relaxes to Timoshenko's deflection in the running step", "[shell][validation]") {
  // Timoshenko & Woinowsky-Krieger: w = alpha q a^4 / D at the centre.
  const auto [fix, alpha] = GENERATE(table<std::string, double>({{"x y z", 0.00406}, {"clamped", 0.00126}}));
  CAPTURE(fix);
  const double E = 2.1e11, nu = 0.3, t = 0.01, a = 1.0, rho = 7860.0, q = 1000.0;
  const double D = E * t * t * t / (12.0 * (1.0 - nu * nu));
  // Damp the fundamental mode about critically: alpha_d = 2 omega_11, with
  // omega_11 = 2 pi^2 / a^2 sqrt(D / (rho t)) for the simply supported plate.
  const double omega = 2.0 * M_PI * M_PI / (a * a) * std::sqrt(D / (rho * t));
  gfem::Scenario s = gfem::test::scenario_from(loaded_plate(fix, q, 2.0 * omega));
  REQUIRE(gfem::shell_elements(s.model).size() == 256);
  std::uint32_t centre = 0;
  for (std::uint32_t v = 0; v < s.model.nodes.size(); ++v)
    if ((s.model.nodes.position[v] - gfem::Vec3(0.5, 0.5, 0.0)).norm() < 1e-9) centre = v;
  REQUIRE((s.model.nodes.position[centre] - gfem::Vec3(0.5, 0.5, 0.0)).norm() < 1e-9);
  gfem::Simulation sim = gfem::test::simulation_from(std::move(s));
  gfem::RunPlan plan;
  plan.end_time = 0.12;
  const gfem::RunSummary r = gfem::run_to_end(sim, plan);
  REQUIRE_FALSE(r.failed);
  const double w = sim.model().nodes.position[centre].z();
  const double expected = alpha * q * a * a * a * a / D;
  CAPTURE(w, expected, w / expected - 1.0);
  CHECK(w == Approx(expected).epsilon(0.03));
  // At rest: the velocity is gone to a part in a thousand of w per period.
  CHECK(sim.model().nodes.velocity[centre].norm() < 1e-3 * expected * omega);
}

TEST_CASE("a run with shells ends with shells.csv, one row per element", "[shell]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("gfem_shells_{}", ::getpid());
  std::filesystem::remove_all(dir);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(loaded_plate("clamped", 1000.0, 600.0)));
  gfem::RunPlan plan;
  plan.end_time = 0.01;
  plan.output_dir = dir;
  REQUIRE_FALSE(gfem::run_to_end(sim, plan).failed);
  std::ifstream in(dir / "shells.csv");
  std::string header, line;
  std::getline(in, header);
  CHECK(header.rfind("element,cx,cy,cz,nxx", 0) == 0);
  std::size_t rows = 0;
  double largest_von_mises = 0.0;
  while (std::getline(in, line)) {
    ++rows;
    const double top = std::stod(line.substr(line.rfind(',') + 1));
    largest_von_mises = std::max(largest_von_mises, top);
  }
  CHECK(rows == 256);
  CHECK(largest_von_mises > 0.0);  // the pressure bends the plate
  CHECK_FALSE(std::filesystem::exists(dir / "shells.csv.tmp"));
  std::filesystem::remove_all(dir);
}

// Nothing in a plate alone can touch anything: its contact lists, empty,
// are built once, not at every step it moves (with no spheres its skin is
// 0, and half of 0 is exceeded by any motion).
TEST_CASE("a shell plate alone builds its contact lists once", "[shell][detection]") {
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(loaded_plate("pinned", 1000.0, 0.0)));
  for (int step = 0; step < 200; ++step) sim.step();
  const auto w = std::abs(sim.model().nodes.position[sim.model().nodes.size() / 2].z());
  CAPTURE(w);
  REQUIRE(w > 0.0);  // the plate moved
  CHECK(sim.contacts().rebuild_count == 1);
}
