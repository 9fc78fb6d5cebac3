// The step's stability limit on a mesh of tetrahedra, through the real step
// (Simulation): the true limit 2 / sqrt(lambda_max(M^-1 K)) from the
// assembled stiffness, gfem's step below it with the energy bounded, and a
// step above it ending in a failure that names the tetrahedron.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <string>

#include "scenarios/scenario.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "tasks/simulation.hpp"
#include "support/tet.hpp"

namespace {

// A steel cantilever 0.3 x 0.1 x 0.1 m in cells of 0.05 m (6 x 2 x 2 cells,
// 144 elements, 63 nodes), pinned at x = 0, linear formulation: its forces
// are exactly K u, so the energy below is exact and the limit sharp.
const std::string kCantilever = R"([run]
dt = 1e-7
end_time = 1e-3

[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = 7800.0

[[solid_mesh]]
name = "beam"
shape = "box"
material = "steel"
formulation = "linear"
corner = [0.0, 0.0, 0.0]
size = [0.3, 0.1, 0.1]
element_size = 0.05

[[solid_mesh.support]]
node_set = "x0"
fix = "pinned"
)";

struct Setup {
  gfem::Scenario scenario;
  std::vector<gfem::Vec3> reference;  // m, X
  Eigen::MatrixXd stiffness;          // N/m, assembled
  double true_limit = 0.0;            // s, 2 / omega_max
  double allowed = 0.0;               // s, the largest dt gfem check accepts
};

Setup cantilever() {
  Setup s{gfem::parse_scenario(kCantilever, "cantilever.toml"), {}, {}, 0.0, 0.0};
  const gfem::Model& model = s.scenario.model;
  s.reference = model.nodes.position;
  s.stiffness = gfem::test::assembled_stiffness(gfem::solid_elements(model), model.materials, model.nodes.size());
  s.true_limit = 2.0 / std::sqrt(gfem::test::highest_eigenvalue(s.stiffness, model.nodes));
  s.allowed = gfem::TetKind::stable_step_fraction * s.scenario.time_step.element_step[gfem::kind_index<gfem::TetKind>];
  return s;
}

// Small random velocities on the free nodes: every mode is excited.
void shake(gfem::Model& model) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (std::size_t v = 0; v < model.nodes.size(); ++v)
    if ((model.nodes.fixed[v] & 0x07) == 0)
      model.nodes.velocity[v] = 1e-3 * gfem::Vec3(uniform(random), uniform(random), uniform(random));  // m/s
}

// 1/2 v^T M v + 1/2 u^T K u at the synchronised state of the step just taken (J).
double total_energy(const gfem::Simulation& sim, const Setup& s) {
  gfem::SynchronisedState state;
  sim.synchronised(state);
  const gfem::NodeStore& nodes = sim.model().nodes;
  Eigen::VectorXd u(3 * nodes.size());
  double kinetic = 0.0;
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    u.segment<3>(3 * static_cast<Eigen::Index>(v)) = state.position[v] - s.reference[v];
    kinetic += 0.5 * nodes.mass[v] * state.velocity[v].squaredNorm();
  }
  return kinetic + 0.5 * u.dot(s.stiffness * u);
}

}  // namespace

TEST_CASE("tet stability: gfem's stable step lies below the mesh's true limit 2 / omega_max", "[tet][solid]") {
  const Setup s = cantilever();
  INFO("allowed dt " << s.allowed << " s, true limit " << s.true_limit << " s, ratio " << s.allowed / s.true_limit);
  CHECK(s.allowed < s.true_limit);
  CHECK(s.allowed > 0.25 * s.true_limit);  // the bound is not uselessly small
}

TEST_CASE("tet stability: below the true limit the energy of a shaken cantilever stays bounded", "[tet][solid]") {
  Setup s = cantilever();
  // gfem's step, and one just below the true limit: the limit is sharp.
  const bool near_limit = GENERATE(false, true);
  const double dt = near_limit ? 0.98 * s.true_limit : s.allowed;
  CAPTURE(near_limit, dt, s.true_limit);
  shake(s.scenario.model);
  gfem::Simulation sim(std::move(s.scenario.model), dt, s.scenario.run.skin);
  // 3000 steps: about 1000 periods of the highest mode and several of the lowest.
  const int steps = 3000;
  double first = 0.0, smallest = INFINITY, largest = 0.0;
  for (int n = 0; n < steps; ++n) {
    sim.step();
    REQUIRE_FALSE(sim.report().failed());
    const double e = total_energy(sim, s);
    if (n == 0) first = e;
    smallest = std::min(smallest, e);
    largest = std::max(largest, e);
  }
  // A mode u_n = A cos(n theta) of central differences (cos theta = 1 -
  // a^2 / 2, a = omega dt) has the synchronised energy A^2 omega^2 / 2
  // ((1 - a^2/4) sin^2 n theta + cos^2 n theta): between 1 - a^2/4 and 1 of
  // a constant. So the total stays within q = 1 - a_max^2/4 and 1/q of the
  // first step's, a_max = omega_max dt = 2 dt / (2 / omega_max); unstable, it grows.
  const double a_max = 2.0 * dt / s.true_limit;
  const double q = 1.0 - a_max * a_max / 4.0;
  INFO("energy from " << smallest / first << " to " << largest / first << " of the first step's " << first
                      << " J; bounds " << q << " and " << 1.0 / q);
  CHECK(largest <= first / q * (1.0 + 1e-9));
  CHECK(smallest >= first * q * (1.0 - 1e-9));
}

TEST_CASE("tet stability: above the true limit the run fails naming a tetrahedron", "[tet][solid]") {
  Setup s = cantilever();
  shake(s.scenario.model);
  const double dt = 1.05 * s.true_limit;  // set directly, past gfem check
  gfem::Simulation sim(std::move(s.scenario.model), dt, s.scenario.run.skin);
  int n = 0;
  while (n < 2000 && !sim.report().failed()) {
    sim.step();
    ++n;
  }
  const std::string message = sim.report().failed() ? sim.describe_failure() : std::string("no failure");
  INFO("after " << n << " steps of " << dt << " s: " << message);
  REQUIRE(sim.report().failed());
  CHECK_THAT(message, Catch::Matchers::Contains("tetrahedron "));
  const bool named_why = message.find("inverted or degenerate") != std::string::npos ||
                         message.find("not finite") != std::string::npos;
  CHECK(named_why);
}
