// Warped quads: MacNeal-Harder's pre-twisted beam against its published tip
// deflections, the same strip untwisted against beam theory, and the
// explicit kernel against the static solution on the twisted mesh.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "support/shell.hpp"

namespace {

// MacNeal & Harder (1985): L = 12, b = 1.1, t = 0.32, E = 29e6, nu = 0.22.
constexpr double kLength = 12.0, kWidth = 1.1, kThickness = 0.32;
const gfem::Material kTwistedBeamMaterial{"mh-twisted", 29.0e6, 0.22, 1.0};
constexpr int kUy = 1, kUz = 2;  // global DOF of the tip load

gfem::test::ShellMesh clamped_strip(double twist_rad, std::size_t n_length, std::size_t n_width) {
  gfem::test::ShellMesh m =
      gfem::test::twisted_strip(kLength, kWidth, twist_rad, n_length, n_width, kThickness, kTwistedBeamMaterial);
  for (std::size_t j = 0; j <= m.ny; ++j) m.nodes.fixed[m.node(0, j)] = gfem::kAllDofsFixed;
  return m;
}

// A unit load shared equally by the tip nodes along global direction.
Eigen::VectorXd tip_load(const gfem::test::ShellMesh& m, int direction) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * m.nodes.size());
  for (std::size_t j = 0; j <= m.ny; ++j) f[6 * m.node(m.nx, j) + direction] = 1.0 / double(m.ny + 1);
  return f;
}

// Mean tip displacement along direction under the unit tip load.
double tip_deflection(const gfem::test::ShellMesh& m, int direction, double drilling_regulariser) {
  const Eigen::VectorXd u = gfem::shell_static_solve(
      gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes, drilling_regulariser), m.nodes,
      tip_load(m, direction));
  double tip = 0.0;
  for (std::size_t j = 0; j <= m.ny; ++j) tip += u[6 * m.node(m.nx, j) + direction] / double(m.ny + 1);
  return tip;
}

}  // namespace

TEST_CASE("twisted beam: tip deflections of MacNeal-Harder within 1.5 % on 12 x 2, 24 x 4 and 48 x 8",
          "[shell][validation][warped]") {
  // The tip section lies in the xz plane: a z load is in its plane (5.424e-3),
  // a y load normal to it (1.754e-3), MacNeal & Harder's values. Before the
  // drilling stiffness: 0.199 and 0.0882 on 12 x 2, and no better finer.
  const int direction = GENERATE(kUz, kUy);
  const double expected = direction == kUz ? 5.424e-3 : 1.754e-3;
  double coarser = 0.0;
  for (std::size_t refine : {1, 2, 4}) {
    const gfem::test::ShellMesh m = clamped_strip(std::numbers::pi / 2.0, 12 * refine, 2 * refine);
    const double tip = tip_deflection(m, direction, gfem::kShellDrillingFraction);
    INFO("direction " << direction << ", mesh " << 12 * refine << " x " << 2 * refine << ": tip " << tip
                      << ", expected " << expected << ", deviation " << (tip / expected - 1.0) * 100 << " %");
    CHECK(tip == Approx(expected).epsilon(0.015));
    // Each refinement moves the answer by well under the tolerance (measured
    // at most 0.22 %; warped meshes used to stay 40 times too flexible).
    if (refine > 1) CHECK(std::abs(tip - coarser) < 0.005 * expected);
    coarser = tip;
  }
}

TEST_CASE("untwisted strip: tip deflection of Timoshenko beam theory", "[shell][validation][warped]") {
  // P L^3 / (3 E I) + P L / (k G A), I about the load's bending axis; the
  // drilling stiffness leaves this flat mesh as it was (12 x 2: -0.54 % and
  // -0.61 % before and after).
  const int direction = GENERATE(kUy, kUz);  // in the strip's plane (width), normal to it
  const std::size_t refine = GENERATE(1, 2);
  CAPTURE(direction, refine);
  const gfem::Material& mat = kTwistedBeamMaterial;
  const double depth = direction == kUy ? kWidth : kThickness, breadth = direction == kUy ? kThickness : kWidth;
  const double inertia = breadth * depth * depth * depth / 12.0;  // m4
  const double expected = std::pow(kLength, 3) / (3.0 * mat.young * inertia) +
                          kLength / (gfem::kShellShearFactor * mat.shear_modulus() * kWidth * kThickness);
  const double tip = tip_deflection(clamped_strip(0.0, 12 * refine, 2 * refine), direction, gfem::kShellDrillingFraction);
  INFO("tip " << tip << ", beam theory " << expected << ", deviation " << (tip / expected - 1.0) * 100 << " %");
  CHECK(tip == Approx(expected).epsilon(0.02));
}

TEST_CASE("twisted beam: one explicit step from the static solution gives back the tip load", "[shell][warped]") {
  // The explicit kernel and the static K are one element: the kernel's
  // internal force for the static displacement u (one step from rest,
  // v = u / dt) balances the applied load at every free DOF of the warped
  // mesh. K here without the static-only drilling regulariser.
  const int direction = GENERATE(kUz, kUy);
  CAPTURE(direction);
  gfem::test::ShellMesh m = clamped_strip(std::numbers::pi / 2.0, 12, 2);
  // 1e-7 N: tip displacements of 5e-10 m. The kernel works on the moved
  // geometry, so the balance is off by O(u): measured 5.2e-8 of the largest
  // element load here, and 5.2e-6 with 100 times the load.
  const Eigen::VectorXd load = 1e-7 * tip_load(m, direction);
  const Eigen::VectorXd u = gfem::shell_static_solve(
      gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes, 0.0), m.nodes, load);
  const double dt = 1e-6;  // s; the increment dt * (u / dt) is u whatever dt is
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    m.nodes.velocity[v] = u.segment<3>(6 * v) / dt;
    m.nodes.angular_velocity[v] = u.segment<3>(6 * v + 3) / dt;
  }
  gfem::ShellCornerLoads loads;
  loads.resize(gfem::shell_elements(m).size());
  const gfem::ShellTally tally =
      gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, dt, 0, gfem::shell_elements(m).size(), loads);
  REQUIRE(tally.inverted + tally.non_finite == 0);
  gfem::test::gather(gfem::shell_elements(m), loads, m.nodes);
  double largest_residual = 0.0;
  for (std::size_t v = 0; v < m.nodes.size(); ++v)
    for (int d = 0; d < 6; ++d) {
      if (m.nodes.fixed[v] & (1u << d)) continue;
      const double internal = d < 3 ? m.nodes.force[v][d] : m.nodes.torque[v][d - 3];  // loads to add
      largest_residual = std::max(largest_residual, std::abs(internal + load[6 * v + d]));
    }
  // The element loads are far larger than the tip load (the clamp's moment
  // is 12 F): the balance is measured against them.
  double largest_load = 0.0;
  for (std::size_t e = 0; e < loads.force.size(); ++e)
    for (int i = 0; i < 4; ++i)
      largest_load = std::max({largest_load, loads.force[e][i].cwiseAbs().maxCoeff(), loads.moment[e][i].cwiseAbs().maxCoeff()});
  INFO("largest |f_kernel + F| = " << largest_residual << ", tip load " << load.cwiseAbs().maxCoeff()
                                   << ", largest element load " << largest_load);
  CHECK(largest_residual < 1e-6 * largest_load);
}
