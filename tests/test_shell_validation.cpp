// The shell against published numbers (VALIDATION.md, "Shells"): Timoshenko's
// square plates, the MacNeal-Harder straight cantilever, the Scordelis-Lo roof.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "support/shell.hpp"

namespace {

constexpr gfem::DofMask bit(int k) { return static_cast<gfem::DofMask>(1u << k); }
enum : int { kUx = 0, kUy = 1, kUz = 2, kRx = 3, kRy = 4, kRz = 5 };

// Quarter of a square plate of side a, n x n elements (n = 8: the 16 x 16 mesh
// of the whole plate), supported edges x = 0 and y = 0, symmetry at x = y = a/2.
gfem::test::ShellMesh quarter_plate(double a, double t, bool clamped, std::size_t n, const gfem::Material& material) {
  gfem::test::ShellMesh m = gfem::test::rectangular_plate(a / 2, a / 2, n, n, t, material);
  for (std::size_t j = 0; j <= n; ++j)
    for (std::size_t i = 0; i <= n; ++i) {
      gfem::DofMask& f = m.nodes.fixed[m.node(i, j)];
      // Simple support: w and the rotation about the edge normal (the slope
      // along the edge, zero since w is); clamped: both rotations.
      if (i == 0) f |= bit(kUz) | bit(kRx) | (clamped ? bit(kRy) : 0);
      if (j == 0) f |= bit(kUz) | bit(kRy) | (clamped ? bit(kRx) : 0);
      if (i == n) f |= bit(kUx) | bit(kRy);  // symmetry plane x = a/2
      if (j == n) f |= bit(kUy) | bit(kRx);  // symmetry plane y = a/2
      f |= bit(kRz);  // flat plate: drilling only
    }
  return m;
}

}  // namespace

TEST_CASE("square plate under uniform pressure: centre deflection alpha q a^4 / D", "[shell][validation]") {
  const bool clamped = GENERATE(false, true);
  const double alpha = clamped ? 0.00126 : 0.00406;  // Timoshenko & Woinowsky-Krieger
  const std::size_t n = GENERATE(8, 16);  // quarter: 16 x 16 and 32 x 32 on the whole plate
  CAPTURE(clamped, n);
  const gfem::Material steel{"steel", 2.0e11, 0.3, 7800.0};
  const double a = 1.0, t = 0.01, q = 1000.0;  // m, m, Pa
  gfem::test::ShellMesh m = quarter_plate(a, t, clamped, n, steel);
  const double expected = alpha * q * std::pow(a, 4) / gfem::test::plate_rigidity(steel, t);
  const std::uint32_t centre = m.node(n, n);

  const Eigen::VectorXd u = gfem::shell_static_solve(gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes), m.nodes,
                                                     gfem::test::pressure_load_vector(m, q));
  const double w_static = u[6 * centre + 2];
  INFO("static w " << w_static << " expected " << expected << " deviation " << (w_static / expected - 1.0) * 100
                   << " %");
  CHECK(w_static == Approx(expected).epsilon(0.03));

  // Dynamic relaxation: the explicit kernel with mass damping 2 omega_1 (the
  // simply supported plate's first mode), run for 15 / omega_1.
  const double omega_1 =
      2.0 * std::numbers::pi * std::numbers::pi / (a * a) *
      std::sqrt(gfem::test::plate_rigidity(steel, t) / (steel.density * t));  // rad/s
  gfem::UpdateParameters p;
  p.dt = 0.9 * gfem::shell_stable_time_step(gfem::shell_elements(m), m.materials, m.nodes);
  p.mass_damping = 2.0 * omega_1;
  const int steps = static_cast<int>(std::ceil(15.0 / (omega_1 * p.dt)));
  gfem::ShellCornerLoads internal, pressure;
  internal.resize(gfem::shell_elements(m).size());
  pressure.resize(gfem::shell_elements(m).size());
  const std::size_t ne = gfem::shell_elements(m).size();
  for (int s = 0; s < steps; ++s) {
    const gfem::ShellTally tally = gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, p.dt, 0, ne, internal);
    REQUIRE(tally.inverted + tally.non_finite == 0);
    gfem::shell_pressure_loads(gfem::shell_elements(m), m.nodes, q, 0, ne, pressure);
    gfem::test::gather(gfem::shell_elements(m), internal, m.nodes);
    gfem::test::gather(gfem::shell_elements(m), pressure, m.nodes, true);
    p.half_kick = s == 0;
    REQUIRE(gfem::update_nodes(m.nodes, p, 0, m.nodes.size()));
  }
  const double w_dynamic = m.nodes.position[centre].z();
  INFO("dynamic relaxation w " << w_dynamic << " after " << steps << " steps, static " << w_static
                               << ", deviation from static " << (w_dynamic / w_static - 1.0) * 100 << " %");
  CHECK(w_dynamic == Approx(w_static).epsilon(0.005));
  CHECK(w_dynamic == Approx(expected).epsilon(0.03));
}

TEST_CASE("MacNeal-Harder straight cantilever, 6 x 1 elements, unit tip loads", "[shell][validation]") {
  const int direction = GENERATE(0, 1, 2);  // extension, in-plane shear, out-of-plane shear
  const double expected[3] = {3.0e-5, 0.1081, 0.4321};
  CAPTURE(direction);
  const gfem::Material material{"mh", 1.0e7, 0.3, 1.0};
  gfem::test::ShellMesh m = gfem::test::rectangular_plate(6.0, 0.2, 6, 1, 0.1, material);
  m.nodes.fixed[m.node(0, 0)] = gfem::kAllDofsFixed;
  m.nodes.fixed[m.node(0, 1)] = gfem::kAllDofsFixed;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * m.nodes.size());
  f[6 * m.node(6, 0) + direction] = 0.5;
  f[6 * m.node(6, 1) + direction] = 0.5;
  const Eigen::VectorXd u =
      gfem::shell_static_solve(gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes), m.nodes, f);
  const double tip = 0.5 * (u[6 * m.node(6, 0) + direction] + u[6 * m.node(6, 1) + direction]);
  INFO("tip " << tip << " expected " << expected[direction] << " deviation "
              << (tip / expected[direction] - 1.0) * 100 << " %");
  CHECK(tip == Approx(expected[direction]).epsilon(0.05));
}

TEST_CASE("MacNeal-Harder cantilever on distorted meshes, out-of-plane tip load", "[shell][validation]") {
  // Interior node lines tilted 45 deg (offset +-0.1 at the bottom and top
  // edges): alternating (MacNeal-Harder's trapezoids) or all one way
  // (parallelograms; the two end elements stay trapezoids, the ends square).
  // Out-of-plane bending: 0.4321 within 5 %. The in-plane shear on these
  // meshes is not tested: 0.0056 (trapezoids) and 0.068 (parallelograms),
  // the membrane locking of four-node elements (docs/shells.md).
  const bool trapezoids = GENERATE(true, false);
  CAPTURE(trapezoids);
  const gfem::Material material{"mh", 1.0e7, 0.3, 1.0};
  gfem::test::ShellMesh m = gfem::test::rectangular_plate(6.0, 0.2, 6, 1, 0.1, material);
  for (std::size_t i = 1; i < 6; ++i) {
    const double offset = trapezoids && i % 2 == 0 ? -0.1 : 0.1;  // m
    m.nodes.position[m.node(i, 0)].x() += offset;
    m.nodes.position[m.node(i, 1)].x() -= offset;
  }
  m.nodes.fixed[m.node(0, 0)] = gfem::kAllDofsFixed;
  m.nodes.fixed[m.node(0, 1)] = gfem::kAllDofsFixed;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * m.nodes.size());
  f[6 * m.node(6, 0) + 2] = 0.5;
  f[6 * m.node(6, 1) + 2] = 0.5;
  const Eigen::VectorXd u =
      gfem::shell_static_solve(gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes), m.nodes, f);
  const double tip = 0.5 * (u[6 * m.node(6, 0) + 2] + u[6 * m.node(6, 1) + 2]);
  INFO("tip " << tip << " expected 0.4321, deviation " << (tip / 0.4321 - 1.0) * 100 << " %");
  CHECK(tip == Approx(0.4321).epsilon(0.05));
}

TEST_CASE("Scordelis-Lo roof: vertical midspan free-edge displacement", "[shell][validation]") {
  // Quarter (16 x 16): diaphragm at y = 0 (ux = uz = 0, theta_y = 0), midspan
  // symmetry at y = L/2 (uy = 0, theta_x = theta_z = 0), crown symmetry at
  // x = 0 (ux = 0, theta_y = theta_z = 0); free edge at phi = 40 deg.
  const gfem::Material material{"roof", 4.32e8, 0.0, 1.0};
  const std::size_t n = 16;
  gfem::test::ShellMesh m =
      gfem::test::cylinder_quarter(25.0, 25.0, 40.0 * std::numbers::pi / 180.0, n, n, 0.25, material);
  for (std::size_t j = 0; j <= n; ++j)
    for (std::size_t i = 0; i <= n; ++i) {
      gfem::DofMask& f = m.nodes.fixed[m.node(i, j)];
      if (j == 0) f |= bit(kUx) | bit(kUz) | bit(kRy);
      if (j == n) f |= bit(kUy) | bit(kRx) | bit(kRz);
      if (i == 0) f |= bit(kUx) | bit(kRy) | bit(kRz);
    }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * m.nodes.size());
  for (std::size_t e = 0; e < gfem::shell_elements(m).size(); ++e) {
    const auto& c = gfem::shell_elements(m).nodes[e];
    const double area = gfem::shell_geometry({m.nodes.position[c[0]], m.nodes.position[c[1]],
                                              m.nodes.position[c[2]], m.nodes.position[c[3]]})
                            .area;
    for (std::uint32_t v : c) f[6 * v + 2] -= 90.0 * area / 4.0;  // gravity, 90 per unit area
  }
  const Eigen::VectorXd u =
      gfem::shell_static_solve(gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes), m.nodes, f);
  const double w = -u[6 * m.node(n, n) + 2];
  INFO("midspan free-edge w " << w << " expected 0.3024, deviation " << (w / 0.3024 - 1.0) * 100 << " %");
  CHECK(w == Approx(0.3024).epsilon(0.05));
}

TEST_CASE("MacNeal-Harder cantilever: stress resultants along the span", "[shell]") {
  // The static solution of the unit tip load, scaled down to a small
  // displacement and fed to the explicit kernel as one step from rest: the
  // third element's centre (x = 2.5, away from the clamp that holds the
  // Poisson contraction) carries the beam's N = F / b and M = -F (L - 2.5) / b
  // (tip load +z bends the strip up: top face in compression), and the faces
  // the stress 6 |M| / t^2.
  const int direction = GENERATE(0, 2);
  CAPTURE(direction);
  const gfem::Material material{"mh", 1.0e7, 0.3, 1.0};
  const double b = 0.2, t = 0.1, length = 6.0;  // m
  gfem::test::ShellMesh m = gfem::test::rectangular_plate(length, b, 6, 1, t, material);
  m.nodes.fixed[m.node(0, 0)] = gfem::kAllDofsFixed;
  m.nodes.fixed[m.node(0, 1)] = gfem::kAllDofsFixed;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * m.nodes.size());
  f[6 * m.node(6, 0) + direction] = 0.5;
  f[6 * m.node(6, 1) + direction] = 0.5;
  const double scale = 1e-8;  // keeps the kernel in its small-displacement range
  const Eigen::VectorXd u =
      scale * gfem::shell_static_solve(gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes), m.nodes, f);
  const double dt = 1e-3;
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    m.nodes.velocity[v] = u.segment<3>(6 * v) / dt;
    m.nodes.angular_velocity[v] = u.segment<3>(6 * v + 3) / dt;
  }
  gfem::ShellCornerLoads loads;
  loads.resize(gfem::shell_elements(m).size());
  gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, dt, 0, gfem::shell_elements(m).size(), loads);
  const gfem::ShellStress s = gfem::shell_stress(gfem::shell_elements(m), 2, m.materials);
  if (direction == 0) {
    const double n = 1.0 / b;  // N/m
    CHECK(s.membrane[0] / scale == Approx(n).epsilon(1e-3));
    // 0.4 % off: a small Nyy left by the clamp that holds the contraction.
    for (double vm : s.von_mises) CHECK(vm / scale == Approx(n / t).epsilon(0.01));
  } else {
    const double moment = -1.0 * (length - 2.5) / b;  // N m/m
    INFO("Mxx " << s.bending[0] / scale << " expected " << moment);
    CHECK(s.bending[0] / scale == Approx(moment).epsilon(0.01));
    CHECK(s.von_mises[0] / scale == Approx(6.0 * std::abs(moment) / (t * t)).epsilon(0.02));
    CHECK(s.von_mises[2] / scale == Approx(6.0 * std::abs(moment) / (t * t)).epsilon(0.02));
  }
}

TEST_CASE("shell static solve reports a mechanism and a degenerate element", "[shell]") {
  const gfem::Material material{"mh", 1.0e7, 0.3, 1.0};
  gfem::test::ShellMesh m = gfem::test::rectangular_plate(1.0, 1.0, 2, 2, 0.01, material);
  const Eigen::VectorXd f = gfem::test::pressure_load_vector(m, 1.0);
  // Simply supported at one corner only: rigid motions remain.
  m.nodes.fixed[m.node(0, 0)] = 0x07;
  CHECK_THROWS_WITH(gfem::shell_static_solve(gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes), m.nodes, f),
                    Catch::Contains("mechanism"));
  // A corner pulled across the element: not convex.
  m.nodes.position[m.node(1, 1)] = gfem::Vec3(-0.2, -0.2, 0.0);
  CHECK_THROWS_WITH(gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes), Catch::Contains("element 0"));
}
