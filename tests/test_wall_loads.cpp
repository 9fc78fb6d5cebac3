// [output] wall_loads (solver/wall_loads.hpp): series.csv's columns of each
// wall's contact force and moment about load_point, and each mesh's support
// reactions. A sphere resting on a plane or on a rigid plate puts m g on it,
// at its offset's moment; a column on its base is held by its weight.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "support/program.hpp"
#include "support/scenario_texts.hpp"

namespace {

using namespace gfem_test;
using Catch::Matchers::Contains;

constexpr double kRadius = 0.01, kDensity = 2500.0, kStiffness = 1e4, kGravity = 9.81;
constexpr double kOffset = 0.3;  // m, the sphere's x

double sphere_mass() { return 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3) * kDensity; }

// A sphere at (kOffset, 0.02, z) resting on the floor z = 0 (a plane, or a
// rigid plate), placed at its static overlap m g / k so that it starts at
// rest in equilibrium; restitution 0.1 and mass damping take out what the
// first half step stirs. `output` lines go into [output], `wall` lines into
// the floor's table.
std::string resting_sphere(bool on_plate, const std::string& output, const std::string& wall = "") {
  const double overlap = sphere_mass() * kGravity / kStiffness;
  std::string toml = fmt::format(R"([run]
dt = 1e-5
end_time = 0.1
probe_every = 1e-3
gravity = [0.0, 0.0, -9.81]
mass_damping = 50.0
initial_overlap_tolerance = 0.01

[output]
wall_loads = true
{}

[[material]]
name = "bead"
young = 1e7
poisson = 0.3
density = {}

[[interaction]]
materials = ["bead", "bead"]
normal = "hooke"
stiffness = {}
restitution = 0.1
friction = 0.5

[[sphere]]
material = "bead"
radius = {}
position = [{}, 0.02, {:.17g}]
)",
                                 output, kDensity, kStiffness, kRadius, kOffset, kRadius - overlap);
  if (on_plate)
    toml += R"(
[[shell_mesh]]
name = "floor"
shape = "plate"
material = "bead"
thickness = 0.002
rigid = true
element_size = 0.25
corner = [-0.5, -0.5, -0.001]
edge_a = [1.0, 0.0, 0.0]
edge_b = [0.0, 1.0, 0.0]
)" + wall + "\n";
  else
    toml += "\n[[plane]]\nmaterial = \"bead\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n" + wall + "\n";
  return toml;
}

// The last row of series.csv as column name -> value.
std::map<std::string, double> last_row(const fs::path& series) {
  const auto lines = lines_of(read_file(series));
  REQUIRE(lines.size() > 2);
  std::vector<std::string> names;
  std::istringstream header(lines[0]);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  const std::vector<double> values = fields_of(lines.back());
  REQUIRE(values.size() == names.size());
  std::map<std::string, double> row;
  for (std::size_t k = 0; k < names.size(); ++k) row[names[k]] = values[k];
  return row;
}

}  // namespace

TEST_CASE("wall loads: a sphere resting on a wall puts m g on it, at its offset's moment", "[wall_loads][cli]") {
  const bool on_plate = GENERATE(false, true);
  const bool about_sphere = GENERATE(false, true);  // load_point: the origin, or under the sphere
  CAPTURE(on_plate, about_sphere);
  const TempDir dir("wall_loads");
  write_file(dir / "rest.toml",
             resting_sphere(on_plate, about_sphere ? fmt::format("load_point = [{}, 0.02, 0.0]", kOffset) : ""));
  const Result r = gfem_test::gfem(dir, "run rest.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const std::map<std::string, double> row = last_row(dir / "out" / "series.csv");
  const std::string wall = on_plate ? "floor" : "plane_0";
  const double weight = sphere_mass() * kGravity;  // N
  CAPTURE(weight, row.at(wall + "_fx"), row.at(wall + "_fy"), row.at(wall + "_fz"), row.at(wall + "_mx"),
          row.at(wall + "_my"), row.at(wall + "_mz"));
  // The wall carries the weight, downwards, at the sphere's foot (x, y, 0):
  // about the origin (x, y, 0) x (0, 0, -m g) = (-y m g, x m g, 0). The
  // sphere started at rest in equilibrium; what is left of the first half
  // step's stir is below 1e-6 of it.
  CHECK(row.at(wall + "_fz") == Approx(-weight).epsilon(1e-6));
  CHECK(std::abs(row.at(wall + "_fx")) + std::abs(row.at(wall + "_fy")) < 1e-9 * weight);
  const double mx = about_sphere ? 0.0 : -0.02 * weight, my = about_sphere ? 0.0 : kOffset * weight;
  CHECK(row.at(wall + "_mx") == Approx(mx).margin(1e-6 * weight * kOffset));
  CHECK(row.at(wall + "_my") == Approx(my).margin(1e-6 * weight * kOffset));
  CHECK(std::abs(row.at(wall + "_mz")) < 1e-9 * weight);
  if (on_plate) {
    // The rigid plate's nodes are fixed: their supports hold the sphere and
    // the plate's own weight rho t A g.
    const double plate_weight = kDensity * 0.002 * 1.0 * kGravity;
    CHECK(row.at("floor_reaction_z") == Approx(weight + plate_weight).epsilon(1e-6));
  }
}

TEST_CASE("wall loads: a column's support reactions carry its weight", "[wall_loads][cli]") {
  // The rubber column (support/scenario_texts.hpp) on rollers at its base,
  // settled by mass damping (about half of critical for its first axial
  // mode; exp(-alpha t / 2) = 5e-5 of the step load's overshoot in 50 ms).
  const TempDir dir("wall_load_reactions");
  write_file(dir / "column.toml", "[run]\ndt = 1e-4\nend_time = 0.05\ngravity = [0.0, 0.0, -9.81]\n"
                                  "mass_damping = 400.0\n\n[output]\nwall_loads = true\n" +
                                      test_scenarios::kRubberColumn);
  const Result r = gfem_test::gfem(dir, "run column.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const std::map<std::string, double> row = last_row(dir / "out" / "series.csv");
  const double weight = 1000.0 * 0.1 * 0.1 * 0.4 * kGravity;  // rho V g, N
  CHECK(row.at("column_reaction_z") == Approx(weight).epsilon(1e-3));
  CHECK(row.at("column_reaction_x") == 0.0);  // rollers in z only
  CHECK(row.at("column_fz") == 0.0);          // nothing touches it
}

TEST_CASE("wall loads: load_point without wall_loads is refused", "[wall_loads][input]") {
  const TempDir dir("wall_load_point");
  std::string toml = resting_sphere(false, "load_point = [0.0, 0.0, 0.0]");
  toml.replace(toml.find("wall_loads = true\n"), std::string("wall_loads = true\n").size(), "");
  write_file(dir / "rest.toml", toml);
  const Result r = gfem_test::gfem(dir, "check rest.toml");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("rest.toml:10:14: error: [output].load_point") && Contains("needs wall_loads = true"));
}

TEST_CASE("wall loads: a wall's own load_point takes the place of [output]'s for its moment", "[wall_loads][cli]") {
  const bool on_plate = GENERATE(false, true);
  CAPTURE(on_plate);
  const TempDir dir("wall_own_load_point");
  // [output]'s point far off; the floor's own under the sphere: its moment vanishes.
  write_file(dir / "rest.toml", resting_sphere(on_plate, "load_point = [1.0, 1.0, 0.0]",
                                               fmt::format("load_point = [{}, 0.02, 0.0]", kOffset)));
  const Result r = gfem_test::gfem(dir, "run rest.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const std::map<std::string, double> row = last_row(dir / "out" / "series.csv");
  const std::string wall = on_plate ? "floor" : "plane_0";
  const double weight = sphere_mass() * kGravity;
  CHECK(row.at(wall + "_fz") == Approx(-weight).epsilon(1e-6));
  CHECK(std::abs(row.at(wall + "_mx")) < 1e-6 * weight * kOffset);
  CHECK(std::abs(row.at(wall + "_my")) < 1e-6 * weight * kOffset);
}

TEST_CASE("wall loads: a wall's load_point without wall_loads is refused at the key", "[wall_loads][input]") {
  const bool on_plate = GENERATE(false, true);
  CAPTURE(on_plate);
  const TempDir dir("wall_own_load_point_refused");
  std::string toml = resting_sphere(on_plate, "", "load_point = [0.0, 0.0, 0.0]");
  toml.replace(toml.find("wall_loads = true\n"), std::string("wall_loads = true\n").size(), "");
  write_file(dir / "rest.toml", toml);
  const Result r = gfem_test::gfem(dir, "check rest.toml");
  CHECK(r.status == 2);
  const std::string entry = on_plate ? "[[shell_mesh]] #1.load_point" : "[[plane]] #1.load_point";
  CHECK_THAT(r.err, Contains(entry) && Contains("needs [output] wall_loads = true"));
  const std::size_t at = toml.find("load_point = [0.0, 0.0, 0.0]");
  const auto line = 1 + std::count(toml.begin(), toml.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  CHECK_THAT(r.err, Contains(fmt::format("rest.toml:{}:14: error: ", line)));
}
