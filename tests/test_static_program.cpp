// `gfem run` on [analysis] type = "static" scenarios: square plates against
// Timoshenko's closed forms through the scenario file and the program, what
// the run writes and prints, and the refusals of models without a unique
// answer and of bad [analysis] input.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

#include "support/program.hpp"

namespace {

using namespace gfem_test;
using Catch::Matchers::Contains;

constexpr double kSide = 1.0, kThickness = 0.01, kPressure = 1000.0;  // m, m, Pa
constexpr double kYoung = 2.0e11, kPoisson = 0.3;

// A square steel plate in the xy plane, supported on its whole boundary by `fix`, under a uniform pressure.
std::string plate(const std::string& fix, const std::string& element_size = "0.05") {
  return fmt::format(R"([analysis]
type = "static"

[[material]]
name = "steel"
young = {}
poisson = {}
density = 7800.0

[[shell_mesh]]
name = "plate"
shape = "plate"
material = "steel"
thickness = {}
element_size = {}
corner = [0.0, 0.0, 0.0]
edge_a = [{}, 0.0, 0.0]
edge_b = [0.0, {}, 0.0]

[[shell_mesh.support]]
node_set = "boundary"
fix = "{}"

[[shell_mesh.load]]
pressure = {}
)",
                     kYoung, kPoisson, kThickness, element_size, kSide, kSide, fix, kPressure);
}

double flexural_rigidity() { return kYoung * std::pow(kThickness, 3) / (12.0 * (1.0 - kPoisson * kPoisson)); }

// uz of the node at the plate's centre, from nodes.csv.
double centre_deflection(const fs::path& nodes_csv) {
  const auto lines = lines_of(read_file(nodes_csv));
  REQUIRE(lines.at(0) == "id,x,y,z,ux,uy,uz,rx,ry,rz,fx,fy,fz,mx,my,mz");
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto f = fields_of(lines[k]);
    if (std::abs(f[1] - 0.5 * kSide) < 1e-9 && std::abs(f[2] - 0.5 * kSide) < 1e-9) return f[6];
  }
  FAIL("no node at the plate's centre");
  return 0.0;
}

Result run_static(const TempDir& dir, const std::string& text) {
  write_file(dir / "plate.toml", text);
  return gfem(dir, "run plate.toml --out out");
}

}  // namespace

TEST_CASE("static plate: a simply supported square plate under uniform pressure deflects as Navier's series",
          "[static][shell][cli]") {
  // Navier: w(a/2, a/2) = 16 q / (pi^6 D) sum_{m,n odd} (-1)^((m+n)/2-1) / (m n (m^2 + n^2)^2 / a^4)
  // (Timoshenko & Woinowsky-Krieger, art. 30: 0.00406 q a^4 / D for a square).
  double series = 0.0;
  for (int m = 1; m < 200; m += 2)
    for (int n = 1; n < 200; n += 2)
      series += ((((m + n) / 2 - 1) % 2) ? -1.0 : 1.0) / (m * n * std::pow(m * m + n * n, 2));
  const double expected = 16.0 * kPressure * std::pow(kSide, 4) / (std::pow(std::numbers::pi, 6) * flexural_rigidity()) * series;
  REQUIRE(expected * flexural_rigidity() / (kPressure * std::pow(kSide, 4)) == Approx(0.00406).epsilon(0.002));
  const TempDir dir("static_plate_ss");
  const Result r = run_static(dir, plate("x y z"));
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const double w = centre_deflection(dir / "out" / "nodes.csv");
  CAPTURE(w, expected);
  CHECK(w == Approx(expected).epsilon(0.005));  // measured 0.2 % on the 20 x 20 mesh
}

TEST_CASE("static plate: a clamped square plate under uniform pressure deflects as Timoshenko's table",
          "[static][shell][cli]") {
  // Timoshenko & Woinowsky-Krieger, table 35 (nu = 0.3): w_max = 0.00126 q a^4 / D.
  const double expected = 0.00126 * kPressure * std::pow(kSide, 4) / flexural_rigidity();
  const TempDir dir("static_plate_clamped");
  const Result r = run_static(dir, plate("clamped"));
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const double w = centre_deflection(dir / "out" / "nodes.csv");
  CAPTURE(w, expected);
  CHECK(w == Approx(expected).epsilon(0.01));  // the table's three digits and the 20 x 20 mesh: measured 0.5 %
}

TEST_CASE("static run prints its solver and the reactions' balance with the load, and writes its files",
          "[static][shell][cli]") {
  const TempDir dir("static_plate_outputs");
  const Result r = run_static(dir, plate("clamped", "0.1"));
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("unknowns: ") && Contains("solver: CHOLMOD") && Contains("max_displacement_m: "));
  // q a^2 along +z, taken by the supports along -z.
  CHECK_THAT(r.out, Contains(fmt::format("applied_load_n: [0, 0, {:.9g}]", kPressure * kSide * kSide)));
  CHECK_THAT(r.out, Contains(fmt::format("reaction_sum_n: ")));
  CHECK(lines_of(read_file(dir / "out" / "shells.csv")).size() == 1 + 100);
  CHECK(fs::exists(dir / "out" / "static_walls.vtu"));
  // Reactions only on the supported boundary; their z sum is -q a^2.
  double reaction_z = 0.0;
  const auto lines = lines_of(read_file(dir / "out" / "nodes.csv"));
  for (std::size_t k = 1; k < lines.size(); ++k) reaction_z += fields_of(lines[k])[12];
  CHECK(reaction_z == Approx(-kPressure * kSide * kSide).epsilon(1e-9));
}

TEST_CASE("static run refuses a mesh with no support, naming the mesh and its nodes", "[static][shell][cli]") {
  const TempDir dir("static_unsupported");
  std::string text = plate("clamped", "0.25");
  text += R"(
[[shell_mesh]]
name = "loose"
shape = "plate"
material = "steel"
thickness = 0.01
element_size = 0.5
corner = [0.0, 0.0, 1.0]
edge_a = [1.0, 0.0, 0.0]
edge_b = [0.0, 1.0, 0.0]
)";
  const Result r = run_static(dir, text);
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("no support") && Contains("'loose'") && Contains("9 of its 9 nodes"));
}

TEST_CASE("static run refuses a mechanism, naming the free DOFs", "[static][shell][cli]") {
  const TempDir dir("static_mechanism");
  // Held at one edge in z alone: the plate turns about it and slides in its plane.
  std::string text = plate("z", "0.25");
  text.replace(text.find("\"boundary\""), 10, "\"edge_a0\"");
  const Result r = run_static(dir, text);
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("mechanism") && Contains("(global id"));
}

TEST_CASE("static and modal scenarios with spheres are refused, naming the sphere entries", "[static][cli]") {
  const TempDir dir("static_spheres");
  std::string text = plate("clamped", "0.25");
  text += "\n[[sphere]]\nmaterial = \"steel\"\nradius = 0.01\nposition = [0.5, 0.5, 0.1]\n";
  const Result r = run_static(dir, text);
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("plate.toml:") && Contains("[[sphere]] #1") && Contains("pressure, point loads or gravity"));
}

TEST_CASE("[analysis]: bad values are refused at their file:line:col", "[static][input][cli]") {
  struct Case {
    std::string from, to, message;
  };
  const Case c = GENERATE(Case{"type = \"static\"", "type = \"statc\"", "plate.toml:2:8: error: [analysis].type"},
                          Case{"type = \"static\"", "type = \"static\"\ngeometry = \"curved\"",
                               "plate.toml:3:12: error: [analysis].geometry"},
                          Case{"type = \"static\"", "type = \"modal\"\nmodes = 0", "plate.toml:3:9: error: [analysis].modes"},
                          Case{"type = \"static\"", "type = \"modal\"\nshift_hz = -1.0",
                               "plate.toml:3:12: error: [analysis].shift_hz"},
                          Case{"type = \"static\"", "type = \"static\"\nmodes = 4", "plate.toml:3:9: error: [analysis].modes"},
                          Case{"type = \"static\"", "type = \"static\"\nsteps = 4", "plate.toml:3:1: error:"});
  const TempDir dir("static_bad_input");
  std::string text = plate("clamped", "0.25");
  text.replace(text.find(c.from), c.from.size(), c.to);
  const Result r = run_static(dir, text);
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains(c.message));
}

TEST_CASE("a modal scenario runs through the program: the simply supported plate's first mode", "[static][modal][cli]") {
  // omega_11 = 2 pi^2 / a^2 sqrt(D / (rho t)) (Kirchhoff plate, simply supported square).
  const TempDir dir("modal_plate");
  std::string text = plate("x y z");
  text.replace(text.find("type = \"static\""), 15, "type = \"modal\"\nmodes = 4");
  const Result r = run_static(dir, text);
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const auto lines = lines_of(read_file(dir / "out" / "modes.csv"));
  REQUIRE(lines.size() == 5);
  const double expected_hz = 2.0 * std::pow(std::numbers::pi, 2) / (kSide * kSide) *
                             std::sqrt(flexural_rigidity() / (7800.0 * kThickness)) / (2.0 * std::numbers::pi);
  const double first_hz = fields_of(lines[1])[1];
  CAPTURE(first_hz, expected_hz);
  CHECK(first_hz == Approx(expected_hz).epsilon(0.02));
  CHECK(fs::exists(dir / "out" / "mode_shells.pvd"));
}

TEST_CASE("a static scenario warns of the [run] keys only a dynamic run reads", "[static][cli]") {
  const TempDir dir("static_run_keys");
  std::string text = plate("clamped", "0.25");
  text = "[run]\ndt = 1e-5\ngravity = [0.0, 0.0, -9.81]\n" + text;
  const Result r = run_static(dir, text);
  INFO("stderr: " << r.err);
  CHECK(r.status == 0);
  CHECK_THAT(r.err, Contains("plate.toml:2:6: warning: [run].dt is ignored"));
}

namespace {

// A steel strip 0.2 x 0.04 m clamped at x = 0, under its own weight; the
// dynamic run relaxes it with mass damping near 2 omega_1 of the cantilever.
std::string strip(const std::string& type) {
  return fmt::format(R"([analysis]
type = "{}"

[run]
dt = 2e-6
end_time = 0.03
gravity = [0.0, 0.0, -9.81]
mass_damping = 1300.0

[[material]]
name = "steel"
young = 2.0e11
poisson = 0.3
density = 7800.0

[[shell_mesh]]
name = "strip"
shape = "plate"
material = "steel"
thickness = 0.005
element_size = 0.02
corner = [0.0, 0.0, 0.0]
edge_a = [0.2, 0.0, 0.0]
edge_b = [0.0, 0.04, 0.0]

[[shell_mesh.support]]
min = [-0.001, -0.001, -0.001]
max = [0.001, 0.041, 0.001]
fix = "clamped"
)",
                     type);
}

std::vector<std::vector<double>> rows_of(const fs::path& csv) {
  std::vector<std::vector<double>> rows;
  const auto lines = lines_of(read_file(csv));
  for (std::size_t k = 1; k < lines.size(); ++k) {
    // A dynamic run leaves the rotations empty.
    std::vector<double> row;
    std::istringstream in(lines[k]);
    for (std::string item; std::getline(in, item, ',');) row.push_back(item.empty() ? std::nan("") : std::stod(item));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("static = the dynamic relaxation's end state on the same strip, displacements and reactions",
          "[static][shell][cli]") {
  // The relaxed run's error decays as exp(-omega_1 t) with alpha = 2 omega_1
  // (f_1 = 3.516 / (2 pi L^2) sqrt(E t^2 / (12 rho)) = 102 Hz): e^-19 after
  // 0.03 s, far below the 1e-3 the explicit element's missing drilling
  // regulariser and the corotational geometry may differ by.
  const TempDir dir("static_vs_relaxed");
  write_file(dir / "static.toml", strip("static"));
  write_file(dir / "dynamic.toml", strip("dynamic"));
  const Result s = gfem(dir, "run static.toml --out static");
  INFO("static stdout: " << s.out << "\nstderr: " << s.err);
  REQUIRE(s.status == 0);
  const Result d = gfem(dir, "run dynamic.toml --out dynamic --threads 1");
  INFO("dynamic stdout: " << d.out << "\nstderr: " << d.err);
  REQUIRE(d.status == 0);
  const auto a = rows_of(dir / "static" / "nodes.csv"), b = rows_of(dir / "dynamic" / "nodes.csv");
  REQUIRE(a.size() == b.size());
  double largest = 0.0, worst = 0.0, reaction_static = 0.0, reaction_dynamic = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    REQUIRE(a[k][0] == b[k][0]);  // the same node ids in the same order
    largest = std::max(largest, std::abs(a[k][6]));
    worst = std::max(worst, std::abs(a[k][6] - b[k][6]));
    reaction_static += a[k][12];
    reaction_dynamic += b[k][12];
  }
  const double weight = 7800.0 * 0.2 * 0.04 * 0.005 * 9.81;  // N
  CAPTURE(largest, worst, reaction_static, reaction_dynamic, weight);
  CHECK(worst < 1e-3 * largest);
  CHECK(reaction_static == Approx(weight).epsilon(1e-9));
  CHECK(reaction_dynamic == Approx(weight).epsilon(1e-3));
}

TEST_CASE("gfem check of a static scenario prints its unknowns, not time steps", "[static][cli]") {
  const TempDir dir("static_check");
  write_file(dir / "plate.toml", plate("clamped", "0.25"));
  const Result r = gfem(dir, "check plate.toml");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Contains("analysis: static") && Contains("shell_elements: 16"));
  // 5 x 5 nodes, the 16 on the boundary clamped: 9 nodes of 6 DOFs.
  CHECK_THAT(r.out, Contains("unknowns: 54"));
  CHECK(r.out.find("dt_s") == std::string::npos);
}

TEST_CASE("a static run writes the same bits on 1 and 2 threads", "[static][determinism][cli]") {
  const TempDir dir("static_threads");
  write_file(dir / "plate.toml", plate("clamped", "0.1"));
  const Result one = gfem(dir, "run plate.toml --out one --threads 1");
  const Result two = gfem(dir, "run plate.toml --out two --threads 2");
  INFO("stderr: " << one.err << two.err);
  REQUIRE(one.status == 0);
  REQUIRE(two.status == 0);
  for (const char* name : {"nodes.csv", "shells.csv"}) {
    INFO(name);
    CHECK(read_file(dir / "one" / name) == read_file(dir / "two" / name));
  }
}

namespace {

// scenario_texts.hpp's rubber column (nu = 0, 0.1 x 0.1 x 0.4 m, 24
// tetrahedra) statically under its own weight, its base held by `fix`.
std::string static_column(const std::string& fix) {
  return fmt::format(R"([analysis]
type = "static"

[run]
gravity = [0.0, 0.0, -9.81]

[[material]]
name = "rubber"
young = 1e7
poisson = 0.0
density = 1000.0

[[solid_mesh]]
name = "column"
shape = "box"
material = "rubber"
corner = [0.0, 0.0, 0.0]
size = [0.1, 0.1, 0.4]
element_size = 0.1

[[solid_mesh.support]]
node_set = "z0"
fix = "{}"
)",
                     fix);
}

}  // namespace

TEST_CASE("static column of tetrahedra under its own weight shortens by rho g H^2 / (2 E)", "[static][tet][cli]") {
  const TempDir dir("static_column");
  write_file(dir / "column.toml", static_column("x y z"));
  const Result r = gfem(dir, "run column.toml --out out");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  // A bar under a uniform body force: u(H) = rho g H^2 / (2 E) (nu = 0: no
  // lateral coupling); the top nodes' mean, the lumped loads being exact per layer.
  const double expected = -1000.0 * 9.81 * 0.4 * 0.4 / (2.0 * 1e7);
  double top = 0.0;
  int count = 0;
  const auto lines = lines_of(read_file(dir / "out" / "nodes.csv"));
  for (std::size_t k = 1; k < lines.size(); ++k)
    if (const auto f = fields_of(lines[k]); std::abs(f[3] - 0.4) < 1e-12) top += f[6], ++count;
  REQUIRE(count == 4);
  CAPTURE(top / count, expected);
  CHECK(top / count == Approx(expected).epsilon(0.005));
  CHECK(lines_of(read_file(dir / "out" / "solids.csv")).size() == 1 + 24);
  CHECK(fs::exists(dir / "out" / "static_solids.vtu"));
}

TEST_CASE("static column held in z alone is refused as a mechanism of three DOFs", "[static][tet][cli]") {
  const TempDir dir("static_column_mechanism");
  write_file(dir / "column.toml", static_column("z"));
  const Result r = gfem(dir, "run column.toml --out out");
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  // Sliding in x and y and turning about z.
  CHECK_THAT(r.err, Contains("mechanism: 3 of the 56 free DOFs"));
}
