// The explicit shell kernel applies B, C and B^T without forming them, over
// blocks of elements side by side (solver/elements/shell_kinematics.hpp,
// solver/lanes.hpp). These tests hold it to the dense operator the stiffness
// uses, and to the kernel run on one element at a time.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <random>

#include "support/shell.hpp"

namespace {

const gfem::Material kSteel{"steel", 2.1e11, 0.29, 7860.0};
const gfem::Material kSoft{"soft", 3.0e9, 0.4, 1200.0};

// A random convex quad, turned into a random frame and warped by up to
// warp_m, so that no entry of the operator is a special value.
std::array<gfem::Vec3, 4> random_quad(std::mt19937& random, double warp_m) {
  std::uniform_real_distribution<double> jitter(-0.15, 0.15), unit(-1.0, 1.0);
  const gfem::Vec3 flat[4] = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 1.0, 0.0}, {0.0, 1.0, 0.0}};
  // Named draws: the order of evaluation of function arguments is unspecified.
  const double angle = 3.0 * unit(random), ax = unit(random), ay = unit(random), az = unit(random);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, gfem::Vec3(ax, ay, az).normalized()).toRotationMatrix();
  const double sx = unit(random), sy = unit(random), sz = unit(random);
  const gfem::Vec3 shift(sx, sy, sz);
  std::array<gfem::Vec3, 4> x;
  for (int i = 0; i < 4; ++i) {
    const double dx = jitter(random), dy = jitter(random), dz = warp_m * unit(random);
    x[i] = turn * (0.3 * (flat[i] + gfem::Vec3(dx, dy, dz))) + shift;
  }
  return x;
}

double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("shell strain operator applied matrix-free equals the dense B and its transpose", "[shell]") {
  const unsigned seed = GENERATE(range(1u, 9u));
  const double warp = GENERATE(0.0, 0.03);
  CAPTURE(seed, warp);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const gfem::ShellGeometry g = gfem::shell_geometry(random_quad(random, warp));
  REQUIRE_FALSE(g.inverted);
  const gfem::ShellOperator op = gfem::shell_operator(g, 0.01, kSteel);

  gfem::ShellDofVector v;
  for (int k = 0; k < 24; ++k) v[k] = unit(random);
  const double strain_difference = relative_difference(gfem::shell_strain_times(g, v), op.strain * v);
  INFO("max |B v (matrix-free) - B v (dense)| / max |B v| = " << strain_difference);
  CHECK(strain_difference < 1e-13);

  gfem::ShellResultantVector s;
  for (std::size_t k = 0; k < gfem::kShellResultantCount; ++k) s[k] = unit(random);
  const double force_difference =
      relative_difference(gfem::shell_strain_transpose_times(g, s), op.strain.transpose() * s);
  INFO("max |B^T s (matrix-free) - B^T s (dense)| / max |B^T s| = " << force_difference);
  CHECK(force_difference < 1e-13);
}

TEST_CASE("shell material law applied matrix-free equals the dense C", "[shell]") {
  const unsigned seed = GENERATE(range(1u, 5u));
  const gfem::Material& material = GENERATE(std::cref(kSteel), std::cref(kSoft));
  const double thickness = GENERATE(0.002, 0.05);
  CAPTURE(seed, material.name, thickness);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const gfem::ShellGeometry g = gfem::shell_geometry(random_quad(random, 0.02));
  const gfem::ShellOperator op = gfem::shell_operator(g, thickness, material);
  // One row at a time: the rows' moduli span twelve orders of magnitude.
  for (std::size_t k = 0; k < gfem::kShellResultantCount; ++k) {
    CAPTURE(k);
    gfem::ShellResultantVector e = gfem::ShellResultantVector::Zero();
    e[k] = unit(random);
    const gfem::ShellResultantVector dense = op.material * e;
    const gfem::ShellResultantVector matrix_free = gfem::shell_material_times(g, thickness, material, e);
    CHECK(relative_difference(matrix_free, dense) < 1e-14);
  }
}

TEST_CASE("shell kernel over blocks gives every element the loads and resultants of the element alone", "[shell]") {
  // Seven elements of two materials and thicknesses: one full block of four
  // and a short one, the spare lanes of which must not leak into anything.
  const std::size_t first = GENERATE(0u, 1u, 3u);
  CAPTURE(first);
  std::mt19937 random(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  gfem::test::ShellMesh m;
  m.materials = {kSteel, kSoft};
  const std::size_t count = 7;
  for (std::size_t e = 0; e < count; ++e) {
    const std::array<gfem::Vec3, 4> x = random_quad(random, 0.02);
    std::array<std::uint32_t, 4> corner;
    for (int i = 0; i < 4; ++i) corner[i] = static_cast<std::uint32_t>(m.nodes.add(x[i], 0.0, 0.0));
    gfem::shell_elements(m).add(corner, e % 2 == 0 ? 0.004 : 0.02, static_cast<std::uint16_t>(e % 3 == 0 ? 1 : 0));
    for (double& r : gfem::shell_elements(m).state.back().resultant) r = 1e3 * unit(random);
  }
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    for (int d = 0; d < 3; ++d) m.nodes.velocity[n][d] = unit(random);
    for (int d = 0; d < 3; ++d) m.nodes.angular_velocity[n][d] = 10.0 * unit(random);
  }
  const double dt = 1e-6;

  gfem::ShellElements alone = gfem::shell_elements(m);
  gfem::ShellCornerLoads expected;
  expected.resize(count);
  for (std::size_t e = first; e < count; ++e) gfem::shell_internal_forces(alone, m.materials, m.nodes, dt, e, e + 1, expected);

  gfem::ShellElements blocked = gfem::shell_elements(m);
  gfem::ShellCornerLoads loads;
  loads.resize(count);
  const gfem::ShellTally tally = gfem::shell_internal_forces(blocked, m.materials, m.nodes, dt, first, count, loads);
  CHECK(tally.inverted == 0);
  CHECK(tally.non_finite == 0);
  for (std::size_t e = 0; e < count; ++e) {
    CAPTURE(e);
    // The same arithmetic lane by lane: the same bits.
    CHECK(blocked.state[e].resultant == alone.state[e].resultant);
    for (int i = 0; i < 4; ++i) {
      CHECK(loads.force[e][i] == expected.force[e][i]);
      CHECK(loads.moment[e][i] == expected.moment[e][i]);
    }
    if (e < first) CHECK(blocked.state[e].resultant == gfem::shell_elements(m).state[e].resultant);  // outside the range: untouched
  }
}

TEST_CASE("an inverted shell element in a block is skipped without disturbing its neighbours", "[shell]") {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  gfem::test::ShellMesh m;
  m.materials = {kSteel};
  for (int e = 0; e < 4; ++e) {
    std::array<gfem::Vec3, 4> x = random_quad(random, 0.0);
    std::array<std::uint32_t, 4> corner;
    for (int i = 0; i < 4; ++i) corner[i] = static_cast<std::uint32_t>(m.nodes.add(x[i], 0.0, 0.0));
    gfem::shell_elements(m).add(corner, 0.01, 0);
    for (double& r : gfem::shell_elements(m).state.back().resultant) r = 1e3 * unit(random);
  }
  // Corner 1 of element 2 pushed through the diagonal 0-2: a re-entrant corner.
  {
    const auto& c = gfem::shell_elements(m).nodes[2];
    const gfem::Vec3 centre = 0.5 * (m.nodes.position[c[0]] + m.nodes.position[c[2]]);
    m.nodes.position[c[1]] = centre + 0.1 * (centre - m.nodes.position[c[1]]);
  }
  for (std::size_t n = 0; n < m.nodes.size(); ++n)
    for (int d = 0; d < 2; ++d) m.nodes.velocity[n][d] = unit(random);
  const gfem::ShellElements before = gfem::shell_elements(m);
  gfem::ShellCornerLoads loads;
  loads.resize(4);
  const gfem::ShellTally tally = gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, 1e-6, 0, 4, loads);
  CHECK(tally.inverted == 1);
  CHECK(gfem::shell_elements(m).state[2].resultant == before.state[2].resultant);
  for (int i = 0; i < 4; ++i) CHECK(loads.force[2][i] == gfem::Vec3::Zero());
  for (int e : {0, 1, 3}) {
    CAPTURE(e);
    CHECK(gfem::shell_elements(m).state[e].resultant != before.state[e].resultant);
    double largest = 0.0;
    for (int i = 0; i < 4; ++i) largest = std::max(largest, loads.force[e][i].norm());
    CHECK(largest > 0.0);
  }
}
