// Issue 17, "exit 3 that says what failed": a failed step names the element
// (shell element, sphere and facet, node), where it was and what broke which
// limit, the same on any thread count; the run falls back to the state of
// its last output row and saves it as a checkpoint that --restart resumes and
// as particles.csv; and `gfem check` refuses a sphere that starts inside a
// mesh wall.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "support/program.hpp"
#include "support/scenarios.hpp"
#include "scenarios/scenario.hpp"
#include "solver/contact/facet_geometry.hpp"
#include "solver/elements/shell_quad.hpp"
#include "tasks/checkpoint.hpp"
#include "tasks/simulation.hpp"
#include "tasks/thread_limit.hpp"

using Catch::Matchers::Contains;
using gfem::Vec3;

namespace {

const std::string kSteel = R"(
[[material]]
name = "steel"
young = 2.1e11
poisson = 0.3
density = 7860.0
)";

// The hopper's ore and steel with Hertz contact (tests/support/scenarios.hpp).
const std::string& kOreOnSteel = gfem::test::kOreAndSteelToml;

// A pinned square steel plate (1 m, 10 mm thick) of elements `size` wide,
// with `load` as its [[shell_mesh.load]] body.
std::string plate_toml(double dt, double size, const std::string& load) {
  return fmt::format(R"([run]
dt = {}
end_time = 1.0
allow_unstable_dt = true
{}
[[shell_mesh]]
name = "plate"
shape = "plate"
material = "steel"
thickness = 0.01
element_size = {}
corner = [0.0, 0.0, 0.0]
edge_a = [1.0, 0.0, 0.0]
edge_b = [0.0, 1.0, 0.0]

[[shell_mesh.support]]
node_set = "boundary"
fix = "pinned"

[[shell_mesh.load]]
{}
)",
                     dt, kSteel, size, load);
}

// An ore sphere (radius 10 mm) at `z` over the middle of a 100 mm facet of a
// 1 m steel floor 5 mm thick (rigid or not) in z = 0, moving at `vz`; rows
// and probe every step.
std::string floor_toml(bool rigid, double z, double vz) {
  return fmt::format(R"([run]
dt = 1e-5
end_time = 1.0
probe_every = 1e-5
{}
[[sphere]]
material = "ore"
radius = 0.01
position = [0.05, 0.05, {}]
velocity = [0.0, 0.0, {}]
probe = true

[[shell_mesh]]
name = "floor"
shape = "plate"
material = "steel"
thickness = 0.005
element_size = 0.1
rigid = {}
corner = [-0.5, -0.5, 0.0]
edge_a = [1.0, 0.0, 0.0]
edge_b = [0.0, 1.0, 0.0]
{}
)",
                     kOreOnSteel, z, vz, rigid ? "true" : "false",
                     rigid ? "" : "\n[[shell_mesh.support]]\nnode_set = \"boundary\"\nfix = \"pinned\"\n");
}

// The state of a simulation before its failed step, and that step's message.
struct FailedStep {
  std::vector<Vec3> position, velocity;  // x(n), v(n-1/2) of every node
  std::string message;
};

std::optional<FailedStep> step_until_failure(gfem::Simulation& sim, int max_steps) {
  for (int k = 0; k < max_steps; ++k) {
    FailedStep before{sim.model().nodes.position, sim.model().nodes.velocity, {}};
    sim.step();
    if (sim.report().failed()) {
      before.message = sim.describe_failure();
      return before;
    }
  }
  return std::nullopt;
}

// The three numbers of "(x, y, z)" after `anchor` in text.
Vec3 vector_after(const std::string& text, const std::string& anchor) {
  const auto at = text.find(anchor);
  REQUIRE(at != std::string::npos);
  double x = NAN, y = NAN, z = NAN;
  REQUIRE(std::sscanf(text.c_str() + at + anchor.size(), " (%lf, %lf, %lf)", &x, &y, &z) == 3);
  return {x, y, z};
}

double number_after(const std::string& text, const std::string& anchor) {
  const auto at = text.find(anchor);
  REQUIRE(at != std::string::npos);
  double value = NAN;
  REQUIRE(std::sscanf(text.c_str() + at + anchor.size(), " %lf", &value) == 1);
  return value;
}

void require_near(const Vec3& printed, const Vec3& expected) {
  CAPTURE(printed.transpose(), expected.transpose());
  for (int k = 0; k < 3; ++k) CHECK(printed[k] == Approx(expected[k]).epsilon(1e-5).margin(1e-9));
}

std::array<Vec3, 4> corners(const std::vector<Vec3>& x, const std::array<std::uint32_t, 4>& nodes) {
  return {x[nodes[0]], x[nodes[1]], x[nodes[2]], x[nodes[3]]};
}

}  // namespace

TEST_CASE("a shell failure names the lowest inverted element, its centre, area and corner Jacobian",
          "[reliability][shell]") {
  // A pressed plate at about 50 times its stable step, and one whose middle
  // node a huge in-plane point load drives through its neighbours.
  const double stable = 4.61e-5;  // s, L_s / c of a 250 mm steel element
  const auto [name, text] = GENERATE_COPY(table<std::string, std::string>(
      {{"unstable dt", plate_toml(50.0 * stable, 0.25, "pressure = 1000.0")},
       {"point load", plate_toml(2e-5, 0.25, "point = [0.5, 0.5, 0.0]\nforce = [1e12, 0.0, 0.0]")}}));
  CAPTURE(name);
  gfem::Scenario s = gfem::parse_scenario(text, "plate.toml");
  gfem::Simulation sim(std::move(s.model), s.run.dt, s.run.skin);
  const auto failed = step_until_failure(sim, 200);
  REQUIRE(failed);
  INFO(failed->message);
  // The kernel's test, redone on the state the step started from: the
  // geometry at x(n) and at the mid-step x(n) - dt/2 v(n-1/2).
  const auto& shells = gfem::shell_elements(sim.model());
  std::optional<std::size_t> first;
  gfem::ShellGeometry geometry;
  Vec3 centre = Vec3::Zero();
  for (std::size_t e = 0; e < shells.size() && !first; ++e) {
    const auto now = corners(failed->position, shells.nodes[e]);
    std::array<Vec3, 4> mid;
    for (int i = 0; i < 4; ++i) mid[i] = now[i] - 0.5 * s.run.dt * failed->velocity[shells.nodes[e][i]];
    for (const auto& candidate : {now, mid}) {
      const gfem::ShellGeometry g = gfem::shell_geometry(candidate);
      if (!g.inverted || first) continue;
      first = e;
      geometry = g;
      centre = 0.25 * (candidate[0] + candidate[1] + candidate[2] + candidate[3]);
    }
  }
  REQUIRE(first);
  const auto& n = shells.nodes[*first];
  const std::string element = fmt::format("shell element {} (nodes {}, {}, {}, {})", *first, n[0], n[1], n[2], n[3]);
  REQUIRE_THAT(failed->message, Contains(element) && Contains("inverted or degenerate") && Contains("Jacobian"));
  require_near(vector_after(failed->message, element + " centred at"), centre);
  // The message prints 3 significant digits: within 0.5 % of the value.
  CHECK(number_after(failed->message, "area") == Approx(geometry.area).epsilon(5e-3));
}

TEST_CASE("a sphere driven into a mesh wall fails naming the sphere, the facet, its depth and radius",
          "[reliability][facet]") {
  // At 600 m/s a step moves the sphere 6 mm: from 0.5 mm over the wall's face
  // after 10 steps to 5.5 mm into it, beyond half its radius, in one step.
  const bool rigid = GENERATE(true, false);
  CAPTURE(rigid);
  const double r = 0.01, half_thickness = 0.0025;
  gfem::Scenario s = gfem::parse_scenario(floor_toml(rigid, r + half_thickness + 0.0005 + 0.06, -600.0), "floor.toml");
  gfem::Simulation sim(std::move(s.model), s.run.dt, s.run.skin);
  const auto failed = step_until_failure(sim, 50);
  REQUIRE(failed);
  INFO(failed->message);
  const gfem::Model& m = sim.model();
  const Vec3 centre = failed->position[m.spheres.node[0]];
  // The facet whose mid-surface is nearest the centre, and how deep the
  // sphere's face is into the wall's face.
  std::size_t facet = 0;
  double nearest = INFINITY;
  for (std::size_t f = 0; f < m.facets.size(); ++f) {
    const auto& c = m.facets.nodes[f];
    const double d = (gfem::closest_point_on_quad(centre, corners(failed->position, c)).point - centre).norm();
    if (d < nearest) {
      nearest = d;
      facet = f;
    }
  }
  const double depth = r + half_thickness - nearest;
  REQUIRE(depth > 0.5 * r);
  REQUIRE_THAT(failed->message, Contains(fmt::format("facet {} (corner nodes", facet)) &&
                                    Contains("more than half its radius"));
  require_near(vector_after(failed->message, "sphere 0 at"), centre);
  CHECK(number_after(failed->message, "has sunk") == Approx(depth).epsilon(2e-3));
}

TEST_CASE("a node whose update is not finite is named with what it belongs to, where it was and why",
          "[reliability][integrator]") {
  // 1e250 m/s puts the sphere 1e245 m deep behind the plane after one step:
  // the Hertz force of that overlap is infinite.
  gfem::Scenario s = gfem::parse_scenario(fmt::format(R"([run]
dt = 1e-5
end_time = 1.0
allow_unstable_dt = true
{}
[[sphere]]
material = "ore"
radius = 0.01
position = [0.0, 0.0, 0.02]
velocity = [0.0, 0.0, -1e250]

[[plane]]
material = "steel"
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
)",
                                                      kOreOnSteel),
                                          "node.toml");
  gfem::Simulation sim(std::move(s.model), s.run.dt, s.run.skin);
  const auto failed = step_until_failure(sim, 5);
  REQUIRE(failed);
  INFO(failed->message);
  REQUIRE_FALSE(sim.model().nodes.force[0].allFinite());
  REQUIRE_THAT(failed->message, Contains("node 0 (sphere 0)") && Contains("force") && Contains("not finite") &&
                                    Contains("sphere 0 overlaps plane 0"));
  // The node kept the position the failed step started from.
  require_near(vector_after(failed->message, "node 0 (sphere 0) at"), failed->position[0]);
  CHECK(sim.model().nodes.position[0] == failed->position[0]);
}

TEST_CASE("a failed step's message is the same on one thread and on two", "[reliability][determinism][shell]") {
  // 1024 elements, four chunks of the element stage, many failing at once.
  const std::string text = plate_toml(50.0 * 4.61e-5 / 8.0, 1.0 / 32.0, "pressure = 1000.0");
  std::vector<std::string> messages;
  for (const int threads : {1, 2}) {
    const gfem::ThreadLimit limit(threads);
    gfem::Scenario s = gfem::parse_scenario(text, "plate.toml");
    gfem::Simulation sim(std::move(s.model), s.run.dt, s.run.skin);
    const auto failed = step_until_failure(sim, 200);
    REQUIRE(failed);
    messages.push_back(failed->message);
  }
  CAPTURE(messages[0], messages[1]);
  REQUIRE_THAT(messages[0], Contains("the lowest of"));
  CHECK(messages[0] == messages[1]);
}

TEST_CASE("a failed run saves its last output row as a checkpoint that --restart resumes, and as particles.csv",
          "[reliability][cli][checkpoint]") {
  gfem_test::TempDir dir("failed_run_saves");
  // The sphere of the facet test, failing at step 12 with a row every step.
  const std::string text = floor_toml(true, 0.013 + 0.06, -600.0);
  gfem_test::write_file(dir / "floor.toml", text);
  const gfem_test::Result first = gfem_test::gfem(dir, "run floor.toml --out out");
  INFO(first.err);
  REQUIRE(first.status == 3);
  REQUIRE_THAT(first.err, Contains("out/checkpoint.gfem") && Contains("out/particles.csv") && Contains("--restart"));

  // particles.csv holds the state of the last probe row, which is finite.
  const auto probe = gfem_test::lines_of(gfem_test::read_file(dir / "out" / "probe_0.csv"));
  const auto particles = gfem_test::lines_of(gfem_test::read_file(dir / "out" / "particles.csv"));
  REQUIRE(probe.size() >= 2);
  REQUIRE(particles.size() == 2);
  const std::vector<double> row = gfem_test::fields_of(probe.back());     // t, x, y, z, vx, vy, vz, ...
  const std::vector<double> table = gfem_test::fields_of(particles[1]);  // id, x, y, z, vx, vy, vz, ...
  CAPTURE(probe.back(), particles[1]);
  for (int k = 1; k <= 6; ++k) {
    CHECK(std::isfinite(table[k]));
    CHECK(table[k] == row[k]);
  }

  // The checkpoint is a valid one of this scenario at the step after that row.
  const gfem::Scenario s = gfem::parse_scenario(text, "floor.toml");
  gfem::CheckpointIdentity identity{s.source_crc, {}, 0};
  for (const gfem::ScenarioInput& input : s.input_files) identity.input_files.push_back({input.name, input.crc});
  const gfem::Checkpoint c = gfem::read_checkpoint(dir / "out" / "checkpoint.gfem", identity, s.model);
  CHECK(static_cast<double>(c.steps - 1) * s.run.dt == Approx(row[0]));
  const std::string series = gfem_test::read_file(dir / "out" / "series.csv");
  CHECK(c.output_bytes.at(0) == series.size());

  // Resumed unchanged, the run repeats the failure at the same step and
  // leaves the same rows.
  const gfem_test::Result again = gfem_test::gfem(dir, "run floor.toml --out out --restart out/checkpoint.gfem");
  INFO(again.err);
  CHECK(again.status == 3);
  const auto step_line = [](const std::string& err) {
    const auto at = err.find("error: step ");
    return err.substr(at, err.find(" went wrong", at) - at);
  };
  CHECK(step_line(again.err) == step_line(first.err));
  CHECK(gfem_test::read_file(dir / "out" / "series.csv") == series);
}

namespace {

// The floor of floor_toml as an ASCII STL file: two triangles over [-0.5, 0.5]^2.
const char* kFloorStl = R"(solid floor
facet normal 0 0 1
 outer loop
  vertex -0.5 -0.5 0
  vertex 0.5 -0.5 0
  vertex 0.5 0.5 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex -0.5 -0.5 0
  vertex 0.5 0.5 0
  vertex -0.5 0.5 0
 endloop
endfacet
endsolid floor
)";

// floor_toml with its wall of the given kind, the sphere at rest at z.
std::string wall_scenario(const std::string& kind, double z) {
  std::string text = floor_toml(kind != "plate", z, 0.0);
  if (kind == "stl") {
    const auto from = text.find("shape = \"plate\"");
    const auto to = text.find("edge_b = [0.0, 1.0, 0.0]\n") + std::string("edge_b = [0.0, 1.0, 0.0]\n").size();
    text.replace(from, to - from, "shape = \"file\"\nfile = \"floor.stl\"\nmaterial = \"steel\"\nthickness = 0.005\nrigid = true\n");
  }
  return text;
}

}  // namespace

TEST_CASE("gfem check refuses a sphere that starts inside a mesh wall, naming the sphere and the wall",
          "[reliability][scenario][cli]") {
  const std::string kind = GENERATE("plate", "rigid plate", "stl");
  CAPTURE(kind);
  gfem_test::TempDir dir("sphere_in_wall");
  gfem_test::write_file(dir / "floor.stl", kFloorStl);
  // Its face 2 mm into the wall's: the centre 10.5 mm over a 2.5 mm half thickness.
  gfem_test::write_file(dir / "floor.toml", wall_scenario(kind, 0.0025 + 0.01 - 0.002));
  const gfem_test::Result r = gfem_test::gfem(dir, "check floor.toml");
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("floor.toml:") && Contains("sphere 0 ([[sphere]] #1) at (0.05, 0.05, 0.0105) m") &&
                        Contains("wall 'floor' ([[shell_mesh]] #1") && Contains("facet") && Contains("by 0.002 m"));
}

TEST_CASE("gfem check accepts a sphere just clear of a mesh wall's face", "[reliability][scenario][cli]") {
  const std::string kind = GENERATE("plate", "rigid plate", "stl");
  CAPTURE(kind);
  gfem_test::TempDir dir("sphere_on_wall");
  gfem_test::write_file(dir / "floor.stl", kFloorStl);
  // A micrometre over the face, and touching it to within the tolerance.
  const double gap = GENERATE(1e-6, -0.5e-4 * 0.01);
  CAPTURE(gap);
  gfem_test::write_file(dir / "floor.toml", wall_scenario(kind, 0.0025 + 0.01 + gap));
  const gfem_test::Result r = gfem_test::gfem(dir, "check floor.toml");
  INFO(r.err);
  CHECK(r.status == 0);
}
