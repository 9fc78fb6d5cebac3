// Driven supports ([[solid_mesh.support]] with a motion): a tetrahedral bar
// pulled at one end at a constant velocity. Slowly (the waves damped), the
// reaction follows E A v t / L; suddenly, the stress wave E v / c reaches
// the far end at t = L / c, c = sqrt(E / rho).
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>

#include "support/input.hpp"
#include "support/scenarios.hpp"

namespace {

using gfem::Vec3;

// A bar 0.5 x 0.05 x 0.05 m along x of E 1e7 Pa, rho 1000 kg/m3, nu 0 (a
// rod: no lateral strain, the wave speed c = sqrt(E / rho) = 100 m/s), on
// rollers at x = 0 (and y0, z0), its x = L face driven along x at v. The
// linear (small-strain) formulation: the rate forms carry the logarithmic
// strain, E ln(1 + v t / L), 1e-3 less at the 2e-3 stretch reached here.
constexpr double kYoung = 1e7, kDensity = 1000.0, kLength = 0.5, kArea = 0.05 * 0.05;  // Pa, kg/m3, m, m2
constexpr double kPull = 0.01;  // m/s

std::string pulled_bar(double mass_damping, double element_size, const std::string& end_time) {
  return fmt::format(R"([run]
dt = 2e-5
end_time = {}
gravity = [0.0, 0.0, 0.0]
mass_damping = {}

[[material]]
name = "rubber"
young = {}
poisson = 0.0
density = {}

[[solid_mesh]]
name = "bar"
shape = "box"
material = "rubber"
formulation = "linear"
corner = [0.0, 0.0, 0.0]
size = [{}, 0.05, 0.05]
element_size = {}

[[solid_mesh.support]]
node_set = "x0"
fix = "x"

[[solid_mesh.support]]
node_set = "y0"
fix = "y"

[[solid_mesh.support]]
node_set = "z0"
fix = "z"

[[solid_mesh.support]]
node_set = "x1"
fix = "x"
motion = {{ kind = "translate", velocity = [{}, 0.0, 0.0] }}
)", end_time, mass_damping, kYoung, kDensity, kLength, element_size, kPull);
}

// N: the x force the elements put on the nodes whose x is `at` (m) as given.
double end_force(const gfem::Simulation& sim, const std::vector<Vec3>& given, double at) {
  double sum = 0.0;
  for (std::size_t v = 0; v < given.size(); ++v)
    if (given[v].x() == at) sum += sim.model().nodes.force[v].x();
  return sum;
}

}  // namespace

TEST_CASE("a bar pulled slowly at one end carries E A v t / L", "[moving_walls][solid][support]") {
  // Mass damping alpha (1/s) damps the waves (e^-(alpha t / 2): e^-10 by the
  // end) and drags on the bar's nodes, moving at v x / L, with alpha m v x / L.
  // Lumped on the N + 1 stations x_i = i h (rho A h each inside the bar: the
  // six tetrahedra of a cell put half of its mass on either face), the
  // tension T between stations grows by the drag of each inner one, and
  // the stretches T h / (E A) add up to v t: at the fixed end
  //   T_0 = E A v t / L - alpha rho A v L (N^2 - 1) / (6 N^2),
  // at the pulled end alpha rho A v L (N - 1) / (2 N) more (the driven end's
  // own mass drags on nothing: it moves by the formula). As N grows these
  // tend to the bar's continuous balance, -1/6 and +1/3 of alpha rho A v L.
  constexpr double kAlpha = 200.0, kEnd = 0.1, kElement = 0.05;
  const double stations = kLength / kElement;  // N
  const gfem::Scenario s = gfem::test::input::accepted(pulled_bar(kAlpha, kElement, "0.1"));
  REQUIRE(s.model.motions.node_sets.size() == 1);
  REQUIRE(s.model.motions.node_sets[0].nodes.size() == 4);  // 2 x 2 on the x = L face
  const std::vector<Vec3> given = s.model.nodes.position;
  gfem::Simulation sim = gfem::test::simulation_from(s);
  while (sim.time() < kEnd - 0.5 * sim.dt()) sim.step();
  const double t = sim.time() - sim.dt();  // s, of the forces of the last step
  const double stretch = kYoung * kArea * kPull * t / kLength;  // N
  const double drag = kAlpha * kDensity * kArea * kPull * kLength;  // N
  const double fixed = stretch - drag * (stations * stations - 1.0) / (6.0 * stations * stations);
  const double pulled = fixed + drag * (stations - 1.0) / (2.0 * stations);
  const double reaction_pulled = -end_force(sim, given, kLength), reaction_fixed = end_force(sim, given, 0.0);
  CAPTURE(t, stretch, pulled, reaction_pulled, fixed, reaction_fixed);
  CHECK(reaction_pulled == Approx(pulled).epsilon(1e-4));
  CHECK(reaction_fixed == Approx(fixed).epsilon(1e-4));
  // The pulled end is where the motion puts it, to round-off.
  for (const std::uint32_t v : s.model.motions.node_sets[0].nodes)
    CHECK(sim.model().nodes.position[v].x() == Approx(kLength + kPull * sim.time()).epsilon(1e-14));
}

TEST_CASE("a bar pulled suddenly at one end feels it at the other at t = L / c", "[moving_walls][solid][support]") {
  // The pulled end starts at v at once: a step of stress rho c v = E v / c
  // runs down the bar and doubles as it reflects from the fixed end, whose
  // reaction goes from 0 to 2 E A v / c as the front arrives.
  const double c = std::sqrt(kYoung / kDensity);  // m/s
  const double arrival = kLength / c;              // s
  const double front = kYoung * kArea * kPull / c;  // N
  const gfem::Scenario s = gfem::test::input::accepted(pulled_bar(0.0, 0.025, "0.0075"));
  const std::vector<Vec3> given = s.model.nodes.position;
  gfem::Simulation sim = gfem::test::simulation_from(s);
  double first_half = -1.0;         // s: the fixed end's reaction first past E A v / c
  double quiet = 0.0;               // N: the largest there before 0.8 L / c
  double pulled_sum = 0.0;          // N s over [0.2, 1.8] L / c at the pulled end
  double pulled_time = 0.0;         // s
  while (sim.time() < 1.5 * arrival) {
    sim.step();
    const double t = sim.time() - sim.dt();
    const double at_fixed = end_force(sim, given, 0.0);
    if (t < 0.8 * arrival) quiet = std::max(quiet, std::abs(at_fixed));
    if (first_half < 0.0 && at_fixed > front) first_half = t;
    if (t > 0.2 * arrival && t < 1.4 * arrival) {
      pulled_sum += -end_force(sim, given, kLength) * sim.dt();
      pulled_time += sim.dt();
    }
  }
  CAPTURE(arrival, first_half, quiet, front, pulled_sum / pulled_time);
  CHECK(first_half == Approx(arrival).epsilon(0.05));
  CHECK(quiet < 0.05 * front);
  CHECK(pulled_sum / pulled_time == Approx(front).epsilon(0.05));
}

TEST_CASE("a support given a displacement history follows it, linear between its points",
          "[moving_walls][solid][support][input]") {
  // 0.1 mm in 1 ms, held to 2 ms, back to 0 at 4 ms; the chord velocity of
  // each step is the segment's slope.
  std::string text = pulled_bar(0.0, 0.05, "0.005");
  text = gfem::test::input::with(
      text, "motion = { kind = \"translate\", velocity = [0.01, 0.0, 0.0] }",
      "motion = { kind = \"history\", times = [0.001, 0.002, 0.004], displacements = [[1e-4, 0.0, 0.0], "
      "[1e-4, 0.0, 0.0], [0.0, 0.0, 0.0]] }");
  const gfem::Scenario s = gfem::test::input::accepted(text);
  const gfem::MovingNodes& end = s.model.motions.node_sets.at(0);
  gfem::Simulation sim = gfem::test::simulation_from(s);
  const auto expected = [](double t) {  // m, by hand
    if (t <= 0.001) return 1e-4 * t / 0.001;
    if (t <= 0.002) return 1e-4;
    if (t <= 0.004) return 1e-4 * (0.004 - t) / 0.002;
    return 0.0;
  };
  double worst = 0.0, worst_slope = 0.0;  // m, m/s
  while (sim.time() < 0.005 - 0.5 * sim.dt()) {
    sim.step();
    const double t = sim.time();
    const double slope = (expected(t) - expected(t - sim.dt())) / sim.dt();
    for (const std::uint32_t v : end.nodes) {
      worst = std::max(worst, std::abs(sim.model().nodes.position[v].x() - (kLength + expected(t))));
      worst_slope = std::max(worst_slope, std::abs(sim.model().nodes.velocity[v].x() - slope));
    }
  }
  CAPTURE(worst, worst_slope);
  CHECK(worst < 1e-15);
  CHECK(worst_slope < 1e-9);
  // A history that starts away from the given place is refused at its point.
  const std::string jump = gfem::test::input::with(text, "times = [0.001", "times = [0.0, 0.001");
  const std::string bad = gfem::test::input::with(jump, "displacements = [[1e-4", "displacements = [[1e-3, 0.0, 0.0], [1e-4");
  gfem::test::input::require_refused(bad, gfem::test::input::spot_of(bad, "[1e-3"), {"displacements[0]", "[0, 0, 0] at t = 0"});
}

TEST_CASE("a DOF driven by two supports, or held by one and driven by another, is refused at the later support",
          "[moving_walls][support][input]") {
  using namespace gfem::test::input;
  const std::string bar = pulled_bar(0.0, 0.05, "0.001");
  SECTION("driven twice: the x = L face given a second motion along x") {
    const std::string text = bar + R"(
[[solid_mesh.support]]
node_set = "x1"
fix = "x"
motion = { kind = "translate", velocity = [0.02, 0.0, 0.0] }
)";
    require_refused(text, spot_of(text, "motion = { kind = \"translate\", velocity = [0.02", "{ kind"),
                    {"[[solid_mesh]] #1.support #5.motion", "is driven by [[solid_mesh]] #1.support #4 already"});
  }
  SECTION("held, then driven: the x = 0 face's x, held by support #1, given a motion") {
    const std::string text = bar + R"(
[[solid_mesh.support]]
node_set = "x0"
fix = "x"
motion = { kind = "vibrate", direction = [1.0, 0.0, 0.0], amplitude = 0.001, frequency = 10.0 }
)";
    require_refused(text, spot_of(text, "motion = { kind = \"vibrate\"", "{ kind"),
                    {"support #5.motion", "is held still by [[solid_mesh]] #1.support #1 already"});
  }
  SECTION("driven, then held") {
    const std::string text = bar + R"(
[[solid_mesh.support]]
node_set = "x1"
fix = "pinned"
)";
    require_refused(text, spot_of(text, "\"pinned\""), {"support #5.fix", "is driven by [[solid_mesh]] #1.support #4"});
  }
}

TEST_CASE("supports on one node may hold some DOFs and drive others", "[moving_walls][support][input]") {
  // pulled_bar's x = L face is driven along x, and its nodes on y = 0 and z = 0 are held in y and z.
  const gfem::Scenario s = gfem::test::input::accepted(pulled_bar(0.0, 0.05, "0.001"));
  REQUIRE(s.model.motions.node_sets.size() == 1);
  CHECK(s.model.motions.node_sets[0].dofs == 0x01);
}
