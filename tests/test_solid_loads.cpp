// Loads on solids ([[solid_mesh.load]]): a follower pressure on a block's
// top settles to sigma_zz = -p, a force's total comes back as the support's
// reaction; the initial spin (angular_velocity); the aspect-ratio warning.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "support/input.hpp"
#include "support/program.hpp"
#include "solver/elements/tet/tet_face_pressure.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "support/scenarios.hpp"
#include "support/tet.hpp"

namespace {

using gfem::Vec3;
using gfem::test::input::accepted;
using gfem::test::input::with;
using Catch::Matchers::Contains;

constexpr double kPressure = 1e4;  // Pa: a strain of 1e-3 in E = 1e7 Pa
constexpr double kForce = 50.0;    // N, total

// A 0.1 x 0.1 x 0.2 m block of 2 x 2 x 4 cells (96 tetrahedra) on rollers:
// z fixed on its base, x on its x0 face, y on its y0 face, so that it may
// shorten and widen freely (uniaxial stress for any nu). E = 1e7 Pa, rho =
// 1000 kg/m3: c = 100 m/s, the first axial mode c / (4 H) = 125 Hz (omega
// 785 1/s); mass damping 800 1/s is half critical and damps it to e^-24 in
// 0.06 s. The solid's step is 1.58e-4 s; dt = 4e-5 s (a quarter of it).
const std::string kBlock = R"([run]
dt = 4e-5
end_time = 0.06
gravity = [0.0, 0.0, 0.0]
mass_damping = 800.0

[[material]]
name = "rubber"
young = 1e7
poisson = 0.3
density = 1000.0

[[solid_mesh]]
name = "block"
shape = "box"
material = "rubber"
corner = [0.0, 0.0, 0.0]
size = [0.1, 0.1, 0.2]
element_size = 0.05

[[solid_mesh.support]]
node_set = "z0"
fix = "z"

[[solid_mesh.support]]
node_set = "x0"
fix = "x"

[[solid_mesh.support]]
node_set = "y0"
fix = "y"
)";

void settle(gfem::Simulation& sim, const gfem::Scenario& s) {
  while (static_cast<double>(sim.steps()) * s.run.dt < s.run.end_time) sim.step();
}

}  // namespace

TEST_CASE("a block under a uniform follower pressure on its top settles to sigma_zz = -p everywhere",
          "[solid][load]") {
  const std::string formulation = GENERATE("almansi", "updated_lagrangian");
  // Almansi's total stress depends on the deformation alone: the static
  // state is exact up to the transient left, e^-24. The rate form
  // integrates sigma along the wave's path, whose local rotations leave a
  // residual of the order of the strain squared, (p / E)^2 = 1e-6 of p.
  constexpr double kStrain = kPressure / 1e7;
  const double tolerance = formulation == "almansi" ? 1e-9 : 10.0 * kStrain * kStrain;
  CAPTURE(formulation);
  const gfem::Scenario s = accepted(with(kBlock, "material = \"rubber\"\ncorner", fmt::format("material = \"rubber\"\nformulation = \"{}\"\ncorner", formulation)) + fmt::format(R"(
[[solid_mesh.load]]
node_set = "z1"
pressure = {}
)", kPressure));
  gfem::Simulation sim = gfem::test::simulation_from(s);
  settle(sim, s);
  const auto& tets = gfem::solid_elements(sim.model());
  REQUIRE(tets.size() == 96);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const auto& sigma = tets.state[e].stress;
    CAPTURE(e, sigma);
    // Uniaxial: the Cauchy stress on the current area is -p, whatever the widening.
    CHECK(std::abs(sigma[gfem::kTetZZ] + kPressure) < tolerance * kPressure);
    for (const std::size_t k : {gfem::kTetXX, gfem::kTetYY, gfem::kTetYZ, gfem::kTetZX, gfem::kTetXY})
      CHECK(std::abs(sigma[k]) < tolerance * kPressure);
  }
}

TEST_CASE("a pressure is refused where it would act on no boundary face", "[solid][load][input]") {
  const std::string text = kBlock + R"(
[[solid_mesh.load]]
min = [0.04, 0.04, 0.19]
max = [0.06, 0.06, 0.21]
pressure = 1e4
)";
  gfem::test::input::require_refused(text, gfem::test::input::spot_of(text, "min = [0.04"),
                                     {"no boundary face", "pressure would act nowhere"}, gfem::test::input::Column::ignore);
}

TEST_CASE("a force on a node set, shared by its nodes, returns as the base's reaction", "[solid][load]") {
  const gfem::Scenario s = accepted(kBlock + fmt::format(R"(
[[solid_mesh.load]]
node_set = "z1"
force = [0.0, 0.0, {}]
)", -kForce));
  // The total is shared equally: 3 x 3 nodes on the top face.
  REQUIRE(s.model.point_loads.size() == 9);
  for (const auto& load : s.model.point_loads) CHECK(load.force.z() == Approx(-kForce / 9.0).epsilon(1e-15));
  gfem::Simulation sim = gfem::test::simulation_from(s);
  settle(sim, s);
  const auto& model = sim.model();
  const auto& tets = gfem::solid_elements(model);
  // The support's reaction on a fixed node is the internal force there,
  // f_a = V sigma grad N_a, summed over the node's elements.
  Vec3 reaction = Vec3::Zero();
  for (std::size_t e = 0; e < tets.size(); ++e) {
    std::array<Vec3, 4> x;
    for (int a = 0; a < 4; ++a) x[a] = model.nodes.position[tets.nodes[e][a]];
    const gfem::TetShape shape = gfem::tet_shape(x);
    const auto& v = tets.state[e].stress;
    gfem::Mat3 sigma;
    sigma << v[0], v[5], v[4], v[5], v[1], v[3], v[4], v[3], v[2];
    for (int a = 0; a < 4; ++a)
      if (model.nodes.fixed[tets.nodes[e][a]] & 0x04) reaction.z() += shape.volume * (sigma * shape.gradient[a]).z();
  }
  CAPTURE(reaction.z());
  CHECK(reaction.z() == Approx(kForce).epsilon(1e-6));
}

TEST_CASE("angular_velocity spins a solid about its nodes' centroid: v = v0 + omega x (x - c)", "[solid][input]") {
  const Vec3 v0(0.5, -0.25, 1.0), omega(2.0, -3.0, 5.0);
  const gfem::Scenario s = accepted(with(kBlock, "element_size = 0.05",
                                         fmt::format("element_size = 0.05\nvelocity = [{}, {}, {}]\n"
                                                     "angular_velocity = [{}, {}, {}]",
                                                     v0.x(), v0.y(), v0.z(), omega.x(), omega.y(), omega.z())));
  const gfem::WallSource& w = s.walls.at(0);
  // The grid's nodes are symmetric about the block's centre.
  const Vec3 centre(0.05, 0.05, 0.1);
  for (std::uint32_t v = w.first_node; v < w.first_node + w.node_count; ++v) {
    const Vec3 expected = v0 + omega.cross(s.model.nodes.position[v] - centre);
    CAPTURE(v, s.model.nodes.velocity[v].transpose(), expected.transpose());
    CHECK((s.model.nodes.velocity[v] - expected).norm() < 1e-14);
  }
}

TEST_CASE("a solid with a sliver is warned of and gfem check prints its aspect ratio", "[solid][check][cli]") {
  // One flat tetrahedron: base triangle (0,0,0), (1,0,0), (0,1,0) of area
  // 1/2, apex 0.01 above (0.25, 0.25): V = 1/600, the smallest altitude
  // 3 V / (largest face, the base) = 0.01 m, the longest edge sqrt(2):
  // aspect ratio 100 sqrt(2) = 141.
  const double expected = std::sqrt(2.0) / 0.01;
  const gfem_test::TempDir dir("solid_sliver");
  gfem::test::write_vtu_tetrahedra(dir / "sliver.vtu", {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.25, 0.25, 0.01)},
                                   {{0, 1, 2, 3}});
  const std::string text = kBlock.substr(0, kBlock.find("[[solid_mesh]]")) + R"(
[[solid_mesh]]
name = "sliver"
shape = "file"
material = "rubber"
file = "sliver.vtu"
)";
  gfem_test::write_file(dir / "s.toml", text);
  const gfem::Scenario s = gfem::load_scenario(dir / "s.toml");
  // (The other warning says dt is a large fraction of the sliver's step.)
  const auto warning = std::find_if(s.warnings.begin(), s.warnings.end(),
                                    [](const std::string& w) { return w.find("aspect ratio") != std::string::npos; });
  REQUIRE(warning != s.warnings.end());
  CHECK_THAT(*warning, Contains(fmt::format("aspect ratio of {:.3g}", expected)) && Contains("stable step") &&
                                Contains("'sliver'"));
  const auto r = gfem_test::gfem(dir, "check " + gfem_test::quoted(dir / "s.toml"));
  INFO(r.out << r.err);
  CHECK_THAT(r.out, Contains(fmt::format("solid_aspect_ratio: {:.3g} (solid 'sliver', tetrahedron 0", expected)));
}

TEST_CASE("a block's regular tetrahedra raise no quality warning", "[solid][check]") {
  // A Freudenthal tetrahedron of a cube cell of edge a: volume a^3 / 6, largest
  // faces sqrt(2) a^2 / 2, so the smallest altitude a / sqrt(2); longest edge
  // the diagonal sqrt(3) a: aspect ratio sqrt(6) = 2.45, far below 10.
  const gfem::Scenario s = accepted(kBlock);
  for (const std::string& w : s.warnings) CHECK_THAT(w, !Contains("aspect ratio"));
}

TEST_CASE("a face pressure puts -p A n / 3 on each corner of the face, outward n on the current shape",
          "[solid][load][tet]") {
  // The corner tetrahedron of the unit cube: the face opposite corner 0 is
  // the slanted one, area sqrt(3) / 2, outward normal (1, 1, 1) / sqrt(3):
  // A n = (1, 1, 1) / 2. Listed either way round, the loads are the same.
  const std::array<Vec3, 4> x{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  const double p = GENERATE(1e3, -2.5e4);
  std::array<Vec3, 4> loads{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // Eigen leaves them unset
  gfem::add_face_pressure({p, 0.0, 0.0, 0.0}, x, loads);
  CAPTURE(p);
  CHECK(loads[0].norm() == 0.0);
  for (int a = 1; a < 4; ++a) CHECK((loads[a] - (-p / 6.0) * Vec3(1, 1, 1)).norm() < 1e-12 * std::abs(p));
  // Uniform pressure on all four faces: the closed surface's forces sum to zero.
  std::array<Vec3, 4> all{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  gfem::add_face_pressure({p, p, p, p}, x, all);
  CHECK((all[0] + all[1] + all[2] + all[3]).norm() < 1e-12 * std::abs(p));
  // Corner 0 carries a third of the three axis faces, each of area 1/2, outward along -x, -y, -z.
  CHECK((all[0] - (p / 6.0) * Vec3(1, 1, 1)).norm() < 1e-12 * std::abs(p));
}
