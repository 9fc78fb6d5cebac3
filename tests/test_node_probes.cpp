// [[probe]] on mesh nodes (scenarios/probe_input.hpp, tasks/run_output.hpp):
// which node a probe takes, the refusals, and what probe_node_<mesh>_<n>.csv
// holds: a falling block's node against 1/2 g t^2, and the base reactions of
// a column resting on its supports against its weight.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "support/program.hpp"
#include "support/scenario_texts.hpp"
#include "support/scenarios.hpp"

namespace {

using namespace gfem_test;
using Catch::Matchers::Contains;

// The rubber column of 1 x 1 x 4 cells (test_scenarios::kRubberColumn: 0.1 x
// 0.1 x 0.4 m, base z = 0 on rollers in z) with `probes` after it.
std::string column(const std::string& run_lines, const std::string& probes, double end_time_s = 0.02) {
  return fmt::format("[run]\ndt = 1e-4\nend_time = {}\ngravity = [0.0, 0.0, -9.81]\n", end_time_s) + run_lines + "\n" +
         test_scenarios::kRubberColumn + probes;
}

std::string probe(const std::string& keys) { return "\n[[probe]]\nmesh = \"column\"\n" + keys + "\n"; }

}  // namespace

TEST_CASE("[[probe]] takes a mesh node by its index or the node nearest a position", "[probe][input]") {
  const gfem::Scenario s = gfem::test::scenario_from(
      column("", probe("node = 3") + probe("position = [0.1, 0.1, 0.41]") + probe("position = [0.0, 0.0, 0.0]")));
  REQUIRE(s.probed_nodes.size() == 3);
  const gfem::WallSource& mesh = s.walls.at(0);
  CHECK(s.probed_nodes[0].mesh_node == 3);
  CHECK(s.probed_nodes[0].node == mesh.first_node + 3);
  CHECK(s.probed_nodes[0].file_name() == "probe_node_column_3.csv");
  // The nearest node to a point 1 cm above the top corner is that corner.
  const gfem::NodeProbe& top = s.probed_nodes[1];
  CHECK(s.model.nodes.position[top.node].isApprox(gfem::Vec3(0.1, 0.1, 0.4)));
  CHECK(top.start == s.model.nodes.position[top.node]);
  // Off the point: a warning says how far, and which node; on it: none.
  REQUIRE(s.warnings.size() == 1);
  CHECK_THAT(s.warnings[0], Contains(fmt::format("node {}, 0.01 m from the position given", top.mesh_node)));
  CHECK(s.model.nodes.position[s.probed_nodes[2].node].isApprox(gfem::Vec3::Zero()));
}

TEST_CASE("[[probe]] refuses an unknown mesh, a node out of range and a node probed twice", "[probe][input]") {
  struct Case {
    std::string probes, message;
  };
  // The column's 2 x 2 x 5 = 20 nodes: 0 to 19.
  const Case c = GENERATE(
      Case{"\n[[probe]]\nmesh = \"colum\"\nnode = 1\n", "no [[shell_mesh]] or [[solid_mesh]] is named 'colum' (the meshes: 'column')"},
      Case{probe("node = 20"), "a whole number from 0 to 19"}, Case{probe("node = -1"), "a whole number from 0 to 19"},
      Case{probe("node = 1.5"), "a whole number from 0 to 19"},
      Case{probe("node = 1\nposition = [0.0, 0.0, 0.0]"), "give either a node (an index) or a position"},
      Case{probe(""), "give either a node (an index) or a position"},
      Case{probe("node = 0") + probe("position = [0.0, 0.0, 0.0]"), "node 0 of 'column' is probed already"},
      Case{probe("node = 0\nprobe_every = 1.0"), "probe_every"});
  CAPTURE(c.probes);
  try {
    (void)gfem::parse_scenario(column("", c.probes), "column.toml");
    FAIL("the scenario was accepted");
  } catch (const gfem::ScenarioError& e) {
    CHECK_THAT(e.what(), Contains("column.toml:") && Contains("[[probe]] #") && Contains(c.message));
  }
}

TEST_CASE("probe_node: a falling block's node moves as 1/2 g t^2, with no force and no reaction", "[probe][cli]") {
  // No supports: the column falls freely. Central differences are exact for
  // a constant acceleration: x(t) = x0 - 1/2 g t^2, v = -g t, to round-off.
  std::string toml = column("probe_every = 1e-3", probe("node = 19"));
  toml.replace(toml.find("[[solid_mesh.support]]"), std::string("[[solid_mesh.support]]\nnode_set = \"z0\"\nfix = \"z\"\n").size(), "");
  const TempDir dir("probe_fall");
  write_file(dir / "fall.toml", toml);
  const Result r = gfem_test::gfem(dir, "run fall.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const auto rows = lines_of(read_file(dir / "out" / "probe_node_column_19.csv"));
  REQUIRE(rows.size() == 1 + 20);  // t = 0, 1 ms, ..., 19 ms
  CHECK(rows[0] ==
        "t,x,y,z,ux,uy,uz,vx,vy,vz,fx,fy,fz,contact_fx,contact_fy,contact_fz,reaction_x,reaction_y,reaction_z");
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<double> f = fields_of(rows[k]);
    REQUIRE(f.size() == 19);
    const double t = f[0], g = 9.81;
    CAPTURE(rows[k]);
    CHECK(f[3] == Approx(0.4 - 0.5 * g * t * t).margin(1e-12));
    CHECK(f[6] == Approx(-0.5 * g * t * t).margin(1e-12));
    CHECK(f[9] == Approx(-g * t).margin(1e-12));
    for (int c = 10; c < 19; ++c) CHECK(std::abs(f[c]) < 1e-6);  // N: no strain, no contact, no support
  }
}

TEST_CASE("probe_node: the reactions of a column's base nodes carry its weight", "[probe][cli]") {
  // Its base z = 0 on rollers in z; mass damping alpha = 400 1/s, about half
  // of critical for the first axial mode (c = 100 m/s, L = 0.4 m: c / 4L =
  // 62 Hz), settles the column: over 50 ms the motion decays by
  // exp(-alpha t / 2) = 5e-5 of the step load's overshoot (its whole weight).
  std::string probes;
  for (int n = 0; n < 4; ++n) probes += probe(fmt::format("node = {}", n));  // the base's four nodes
  const TempDir dir("probe_reactions");
  const std::string toml = column("probe_every = 1e-3\nmass_damping = 400.0", probes, 0.05);
  write_file(dir / "column.toml", toml);
  const gfem::Scenario s = gfem::test::scenario_from(toml);
  double weight = 0.0;  // N
  for (std::uint32_t v = 0; v < s.model.nodes.size(); ++v) weight += s.model.nodes.mass[v] * 9.81;
  for (const gfem::NodeProbe& p : s.probed_nodes) REQUIRE(p.start.z() == 0.0);
  const Result r = gfem_test::gfem(dir, "run column.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  gfem::Vec3 total = gfem::Vec3::Zero();
  for (const gfem::NodeProbe& p : s.probed_nodes) {
    const std::vector<double> last = fields_of(lines_of(read_file(dir / "out" / p.file_name())).back());
    total += gfem::Vec3(last[16], last[17], last[18]);
    CHECK(last[6] == 0.0);  // uz: held
  }
  // At rest the supports carry the whole weight; the motion left adds 5e-5 of it.
  INFO("sum of the base reactions " << total.transpose() << " N, weight " << weight << " N");
  CHECK(total.z() == Approx(weight).epsilon(1e-3));
  CHECK(std::abs(total.x()) + std::abs(total.y()) == 0.0);  // rollers in z: no x, y reaction
}

TEST_CASE("gfem refuses a probe of an unknown mesh with exit 2, naming the file, line and column", "[probe][cli]") {
  const TempDir dir("probe_refused");
  write_file(dir / "column.toml", column("", "\n[[probe]]\nmesh = \"colum\"\nnode = 1\n"));
  const Result r = gfem_test::gfem(dir, "check column.toml");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("column.toml:26:8: error: [[probe]] #1.mesh: no [[shell_mesh]] or [[solid_mesh]] is "
                             "named 'colum'"));
}

TEST_CASE("[[probe]] node_set: one table for a mesh's named set, refused when unknown, mixed or twice",
          "[probe][input]") {
  const gfem::Scenario s = gfem::test::scenario_from(column("", probe("node_set = \"z1\"")));
  REQUIRE(s.probed_nodes.size() == 1);
  const gfem::NodeProbe& top = s.probed_nodes[0];
  CHECK(top.file_name() == "probe_set_column_z1.csv");
  REQUIRE(top.set_nodes.size() == 4);  // the 2 x 2 nodes of the top face
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(s.model.nodes.position[top.set_nodes[k]].z() == Approx(0.4));
    CHECK(top.set_starts[k] == s.model.nodes.position[top.set_nodes[k]]);
  }
  struct Case {
    std::string probes, message;
  };
  const Case c = GENERATE(Case{probe("node_set = \"top\""), "'column' has no node set 'top'; it has 'x0', 'x1'"},
                          Case{probe("node_set = \"z1\"\nnode = 3"), "give node_set, or a node or a position"},
                          Case{probe("node_set = \"z1\"") + probe("node_set = \"z1\""),
                               "node set 'z1' of 'column' is probed already"});
  CAPTURE(c.probes);
  try {
    (void)gfem::parse_scenario(column("", c.probes), "column.toml");
    FAIL("the scenario was accepted");
  } catch (const gfem::ScenarioError& e) {
    CHECK_THAT(e.what(), Contains("column.toml:") && Contains("[[probe]] #") && Contains("node_set") &&
                             Contains(c.message));
  }
}

TEST_CASE("probe_set: a column settled under its own weight: the base set carries it, the top sinks rho g L^2 / 2E",
          "[probe][cli]") {
  // As the node-probe case above: rollers at z = 0, mass damping to rest.
  // nu = 0: uniaxial stress rho g (L - z), so u_z(L) = -rho g L^2 / (2 E);
  // linear tetrahedra with lumped (= consistent, for a uniform body force)
  // loads give it at the nodes of this straight column, up to what the damping
  // has left of the motion.
  const TempDir dir("probe_sets");
  const std::string toml =
      column("probe_every = 1e-3\nmass_damping = 400.0", probe("node_set = \"z0\"") + probe("node_set = \"z1\""), 0.05);
  write_file(dir / "column.toml", toml);
  const gfem::Scenario s = gfem::test::scenario_from(toml);
  double weight = 0.0;  // N
  for (std::uint32_t v = 0; v < s.model.nodes.size(); ++v) weight += s.model.nodes.mass[v] * 9.81;
  const Result r = gfem_test::gfem(dir, "run column.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const auto base_lines = lines_of(read_file(dir / "out" / "probe_set_column_z0.csv"));
  REQUIRE(base_lines.at(0) ==
          "t,nodes,ux,uy,uz,vx,vy,vz,fx,fy,fz,contact_fx,contact_fy,contact_fz,reaction_x,reaction_y,reaction_z");
  const std::vector<double> base = fields_of(base_lines.back());
  const std::vector<double> top = fields_of(lines_of(read_file(dir / "out" / "probe_set_column_z1.csv")).back());
  CHECK(base[1] == 4.0);
  CHECK(base[4] == 0.0);  // held in z
  CHECK(base[16] == Approx(weight).epsilon(1e-3));
  CHECK(top[16] == 0.0);  // free: no reaction
  const double rho = 1000.0, young = 1e7, length = 0.4;
  const double expected = -rho * 9.81 * length * length / (2.0 * young);
  CAPTURE(top[4], expected);
  CHECK(top[4] == Approx(expected).epsilon(0.005));  // measured: 0.06 % off
}
