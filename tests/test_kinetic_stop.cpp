// [run] stop_when_kinetic_below (tasks/kinetic_watch.hpp): the rule on its
// own, and a damped plate relaxation that stops itself at Timoshenko's
// deflection, the same bits after a restart.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "solver/elements/shell_kind.hpp"
#include "solver/elements/shell_stiffness.hpp"
#include "support/program.hpp"
#include "support/scenarios.hpp"
#include "support/shell.hpp"
#include "tasks/kinetic_watch.hpp"

namespace {

using namespace gfem_test;
using Catch::Matchers::Contains;

// Rows of kinetic energy (J) every 1 s from t = 0; the row at which the
// rule stops, or -1.
int stopping_row(const std::vector<double>& kinetic_j, double fraction) {
  gfem::KineticWatch watch;
  for (std::size_t n = 0; n < kinetic_j.size(); ++n)
    if (gfem::watch_kinetic_energy(watch, fraction, kinetic_j[n], static_cast<double>(n))) return static_cast<int>(n);
  return -1;
}

}  // namespace

TEST_CASE("kinetic watch: a run at rest under a load does not stop before it has moved", "[run][kinetic_stop]") {
  CHECK(stopping_row({0.0, 0.0, 0.0, 0.0}, 0.01) == -1);  // a peak of 0 makes no row quiet
  // The motion peaks at t_p = 2 s; rows 3 on are quiet; the rule waits 2 t_p = 4 s from row 3.
  CHECK(stopping_row({0.0, 1.0, 4.0, 0.001, 0.001, 0.001, 0.001, 0.001, 0.001}, 0.01) == 7);
}

TEST_CASE("kinetic watch: a loud row ends the quiet streak, a new peak moves t_p", "[run][kinetic_stop]") {
  // Quiet from 3, loud again at 5 (a swing's crest), quiet from 6: stops at 6 + 2 t_p = 10.
  CHECK(stopping_row({0.0, 1.0, 4.0, 0.001, 0.001, 0.5, 0.001, 0.001, 0.001, 0.001, 0.001, 0.001}, 0.01) == 10);
  // A run that starts moving has its peak at t = 0: it stops at its first quiet row.
  CHECK(stopping_row({5.0, 2.0, 0.04, 0.01}, 0.01) == 2);
}

namespace {

// A simply supported square steel plate, a = 1 m, t = 0.01 m, 16 x 16
// elements, pinned on its boundary, under q = 1000 Pa from rest, mass
// damping alpha = omega_1 (half of critical for its first mode), probed at
// its centre. end_time is far beyond the relaxation.
constexpr double kSide = 1.0, kThickness = 0.01, kPressure = 1000.0, kFraction = 1e-4;
const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};

double first_plate_frequency() {  // rad/s, omega_11 = 2 pi^2 / a^2 sqrt(D / (rho t))
  return 2.0 * std::numbers::pi * std::numbers::pi / (kSide * kSide) *
         std::sqrt(gfem::test::plate_rigidity(kSteel, kThickness) / (kSteel.density * kThickness));
}

std::string plate_toml() {
  return fmt::format(R"([run]
dt = 7e-6
end_time = 0.5
probe_every = 5e-4
mass_damping = {}
stop_when_kinetic_below = {}

[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = 7800.0

[[shell_mesh]]
name = "plate"
shape = "plate"
material = "steel"
thickness = {}
element_size = 0.0625
corner = [0.0, 0.0, 0.0]
edge_a = [1.0, 0.0, 0.0]
edge_b = [0.0, 1.0, 0.0]

[[shell_mesh.support]]
node_set = "boundary"
fix = "pinned"

[[shell_mesh.load]]
pressure = {}

[[probe]]
mesh = "plate"
position = [0.5, 0.5, 0.0]
)",
                     first_plate_frequency(), kFraction, kThickness, kPressure);
}

// The plate's static centre deflection K u = F on the scenario's own mesh
// and supports (the same element, solver/elements/shell_stiffness.hpp).
double static_centre_deflection(const gfem::Scenario& s, std::uint32_t centre) {
  const auto& shells = gfem::shell_elements(s.model);
  gfem::ShellCornerLoads loads;
  loads.resize(shells.size());
  gfem::shell_pressure_loads(shells, s.model.nodes, kPressure, 0, shells.size(), loads);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * static_cast<Eigen::Index>(s.model.nodes.size()));
  for (std::size_t e = 0; e < shells.size(); ++e)
    for (int i = 0; i < 4; ++i) f.segment<3>(6 * shells.nodes[e][i]) += loads.force[e][i];
  const Eigen::VectorXd u = gfem::shell_static_solve(gfem::shell_stiffness(shells, s.model.materials, s.model.nodes),
                                                     s.model.nodes, f);
  return u[6 * centre + 2];
}

}  // namespace

TEST_CASE("stop_when_kinetic_below: a damped plate relaxation stops itself at its static deflection",
          "[shell][run][kinetic_stop][cli]") {
  const TempDir dir("kinetic_stop");
  write_file(dir / "plate.toml", plate_toml());
  const gfem::Scenario s = gfem::test::scenario_from(plate_toml());
  REQUIRE(s.probed_nodes.size() == 1);
  const double w_static = static_centre_deflection(s, s.probed_nodes[0].node);
  const double timoshenko = 0.00406 * kPressure * std::pow(kSide, 4) / gfem::test::plate_rigidity(kSteel, kThickness);

  const Result r = gfem_test::gfem(dir, "run plate.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("settled: the kinetic energy"));
  CHECK_THAT(r.out, Contains("done steps="));
  const auto rows = lines_of(read_file(dir / "out" / s.probed_nodes[0].file_name()));
  REQUIRE(rows.size() > 2);
  const std::vector<double> last = fields_of(rows.back());
  const double t_end = last[0], w_end = last[6];  // t, x, y, z, ux, uy, uz
  // The residual motion: its kinetic energy crests at most f times the peak,
  // and the peak is at most the mode's energy 1/2 k w_s^2 about the end
  // state (from rest under a step load, undamped, it is equal), so the
  // residual amplitude is at most sqrt(f) w_s: 1 % for f = 1e-4.
  const double relaxed = std::sqrt(kFraction);
  INFO("w at t = " << t_end << " s: " << w_end << " m; K u = F: " << w_static << " m (" << w_end / w_static - 1.0
                   << "); Timoshenko " << timoshenko << " m (K u = F off by " << w_static / timoshenko - 1.0 << ")");
  CHECK(t_end < 0.25);  // it stopped, long before end_time
  CHECK(std::abs(w_end / w_static - 1.0) < relaxed);
  // The 16 x 16 mesh's static answer is within 3 % of Timoshenko's
  // (tests/test_shell_validation.cpp), the relaxation adds sqrt(f).
  CHECK(std::abs(w_end / timoshenko - 1.0) < 0.03 + relaxed);
}

TEST_CASE("stop_when_kinetic_below: a resumed relaxation stops at the same step in the same bits",
          "[shell][run][kinetic_stop][checkpoint][cli]") {
  const TempDir dir("kinetic_stop_restart");
  write_file(dir / "plate.toml", plate_toml());
  const Result whole = gfem_test::gfem(dir, "run plate.toml --out whole --threads 1");
  REQUIRE(whole.status == 0);
  // Stopped by a signal-free checkpoint midway: --until ends the first part
  // at 0.01 s (before the peak's quiet span) with a checkpoint there.
  const Result first = gfem_test::gfem(dir, "run plate.toml --out parts --threads 1 --until 0.01 --checkpoint-every 0.01");
  REQUIRE(first.status == 0);
  const Result rest = gfem_test::gfem(dir, "run plate.toml --out parts --threads 2 --restart parts/checkpoint.gfem");
  INFO("whole: " << whole.out << "\nrest: " << rest.out << rest.err);
  REQUIRE(rest.status == 0);
  auto hash = [](const std::string& out) { return out.substr(out.find("state_hash=")); };
  CHECK(hash(rest.out) == hash(whole.out));
  CHECK(read_file(dir / "parts" / "series.csv") == read_file(dir / "whole" / "series.csv"));
}
