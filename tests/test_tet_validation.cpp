// The tetrahedron against closed forms: the patch test, rigid motion with
// and without a pre-stress, and the fixed-free bar's first frequency.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "solver/integration/central_difference.hpp"
#include "support/tet.hpp"

namespace {

const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};

// 3 x 3 x 3 cubes of the unit cube, the 8 interior nodes moved off the grid.
gfem::test::TetMesh patch_mesh(gfem::TetFormulation how) {
  const auto off_grid = [](const gfem::Vec3& p) {
    const bool inside = (p.array() > 1e-9).all() && (p.array() < 1.0 - 1e-9).all();
    if (!inside) return p;
    return gfem::Vec3(p + 0.08 * gfem::Vec3(std::sin(7.0 * p.x() + 1.0), std::cos(5.0 * p.y() - 2.0),
                                             std::sin(3.0 * p.z() + 4.0 * p.x())));
  };
  return gfem::test::box_mesh(3, 3, 3, gfem::Vec3::Constant(1.0 / 3.0), kSteel, how, off_grid);
}

// The largest |sigma_e - expected| over the elements, and the largest force
// on an interior node, both over |expected| (and its force on a face 1/9 m2).
struct PatchError {
  double stress = 0.0;
  double interior_force = 0.0;
};
PatchError patch_error(gfem::test::TetMesh& m, const gfem::Mat3& expected, const gfem::TetCornerLoads& loads) {
  PatchError r;
  const double scale = expected.cwiseAbs().maxCoeff();
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    r.stress = std::max(r.stress, (gfem::tensor_of(m.tets.state[e].stress) - expected).cwiseAbs().maxCoeff() / scale);
  gfem::test::gather(m.tets, loads, m.nodes);
  for (std::size_t i = 1; i < 3; ++i)
    for (std::size_t j = 1; j < 3; ++j)
      for (std::size_t k = 1; k < 3; ++k)
        r.interior_force = std::max(r.interior_force, m.nodes.force[m.node(i, j, k)].norm() / (scale / 9.0));
  return r;
}

// A small displacement gradient, neither symmetric nor diagonal.
gfem::Mat3 small_gradient() {
  gfem::Mat3 a;
  a << 3.0, -1.0, 2.0,  //
      0.5, -2.0, 1.5,   //
      -1.0, 2.5, 1.0;
  return 1e-4 * a;
}

}  // namespace

TEST_CASE("tet patch test: a linear displacement field gives its constant stress in every element", "[tet]") {
  const gfem::TetFormulation how = GENERATE(gfem::TetFormulation::linear, gfem::TetFormulation::almansi);
  CAPTURE(gfem::test::formulation_name(how));
  gfem::test::TetMesh m = patch_mesh(how);
  const gfem::Mat3 a = small_gradient();
  const gfem::Vec3 b(1e-4, -2e-4, 3e-4);
  for (gfem::Vec3& x : m.nodes.position) x += a * x + b;  // every node, interior ones included
  gfem::TetCornerLoads loads;
  loads.resize(m.tets.size(), false);
  REQUIRE(gfem::tet_internal_forces(m.tets, m.materials, m.nodes, 1e-6, 0, m.tets.size(), loads).failed() == 0);

  // Closed forms: sigma = C sym(A); with F = I + A, C e, e = 1/2 (I - F^-T F^-1).
  const gfem::Lame c = gfem::lame(kSteel);
  const gfem::Mat3 strain = how == gfem::TetFormulation::linear
                                ? gfem::Mat3(0.5 * (a + a.transpose()))
                                : gfem::Mat3(0.5 * (gfem::Mat3::Identity() - (gfem::Mat3::Identity() + a).inverse().transpose() *
                                                                                 (gfem::Mat3::Identity() + a).inverse()));
  const gfem::Mat3 expected = c.lambda * strain.trace() * gfem::Mat3::Identity() + 2.0 * c.mu * strain;
  const PatchError error = patch_error(m, expected, loads);
  INFO("max stress error / |sigma| " << error.stress << ", interior force / (|sigma| A) " << error.interior_force);
  CHECK(error.stress < 1e-10);
  CHECK(error.interior_force < 1e-10);
}

TEST_CASE("tet patch test: updated Lagrangian under a constant rate of deformation", "[tet]") {
  gfem::test::TetMesh m = patch_mesh(gfem::TetFormulation::updated_lagrangian);
  const gfem::Mat3 a = small_gradient();
  const gfem::Mat3 d = 0.5 * (a + a.transpose()) * 10.0;  // 1/s: a stretching, no spin
  const double dt = 1e-5;
  const int steps = 20;
  gfem::TetCornerLoads loads;
  loads.resize(m.tets.size(), false);
  for (int n = 0; n < steps; ++n) {
    // v_a = D x_mid,a on the mid-step geometry x_mid = x(n) - dt/2 v =
    // x(n-1) + dt/2 v: v = (I - dt/2 D)^-1 D x(n-1), so that the kernel's
    // velocity gradient is D.
    const gfem::Mat3 rate = (gfem::Mat3::Identity() - 0.5 * dt * d).inverse() * d;
    for (std::size_t v = 0; v < m.nodes.size(); ++v) m.nodes.velocity[v] = rate * m.nodes.position[v];
    // The kernel reads x(n) and v(n-1/2): move the nodes by the step first.
    for (std::size_t v = 0; v < m.nodes.size(); ++v) m.nodes.position[v] += dt * m.nodes.velocity[v];
    REQUIRE(gfem::tet_internal_forces(m.tets, m.materials, m.nodes, dt, 0, m.tets.size(), loads).failed() == 0);
  }
  // No spin: the stress is the sum of the increments, steps dt C : D.
  const gfem::Lame c = gfem::lame(kSteel);
  const gfem::Mat3 total = steps * dt * d;
  const gfem::Mat3 expected = c.lambda * total.trace() * gfem::Mat3::Identity() + 2.0 * c.mu * total;
  const PatchError error = patch_error(m, expected, loads);
  INFO("max stress error / |sigma| " << error.stress << ", interior force / (|sigma| A) " << error.interior_force);
  CHECK(error.stress < 1e-10);
  CHECK(error.interior_force < 1e-10);
}

namespace {

// Moves the nodes rigidly from their reference place to centre + s travel +
// R(s) (X - centre), R(s) a turn by s pi/2 about an oblique axis, in `steps`
// steps of dt with the chord velocities v(n-1/2) = (x(n) - x(n-1)) / dt that
// central differences give, calling the kernel at each; returns R(1).
gfem::Mat3 turn_rigidly(gfem::test::TetMesh& m, std::size_t steps, gfem::TetCornerLoads& loads, double& largest_load) {
  const gfem::Vec3 axis = gfem::Vec3(1.0, 2.0, -3.0).normalized();
  const gfem::Vec3 travel(0.3, -0.2, 0.5), centre(0.5, 0.5, 0.5);
  const double dt = 1e-4;
  const std::vector<gfem::Vec3> reference = m.nodes.position;
  largest_load = 0.0;
  for (std::size_t k = 1; k <= steps; ++k) {
    const double s = double(k) / double(steps);
    const gfem::Mat3 r = Eigen::AngleAxisd(s * std::numbers::pi / 2.0, axis).toRotationMatrix();
    for (std::size_t v = 0; v < m.nodes.size(); ++v) {
      const gfem::Vec3 x = centre + s * travel + r * (reference[v] - centre);
      m.nodes.velocity[v] = (x - m.nodes.position[v]) / dt;
      m.nodes.position[v] = x;
    }
    REQUIRE(gfem::tet_internal_forces(m.tets, m.materials, m.nodes, dt, 0, m.tets.size(), loads).failed() == 0);
    for (const auto& corner : loads.force)
      for (const gfem::Vec3& f : corner) largest_load = std::max(largest_load, f.norm());
  }
  return Eigen::AngleAxisd(std::numbers::pi / 2.0, axis).toRotationMatrix();
}

double largest_stress(const gfem::TetElements& tets) {
  double s = 0.0;
  for (const gfem::TetState& state : tets.state)
    for (double v : state.stress) s = std::max(s, std::abs(v));
  return s;
}

}  // namespace

TEST_CASE("tet rigid motion: a translation and a 90 degree turn make no stress", "[tet]") {
  const gfem::TetFormulation how = GENERATE(gfem::TetFormulation::almansi, gfem::TetFormulation::updated_lagrangian);
  // almansi: one step (it is total); UL: many small ones.
  const std::size_t steps = how == gfem::TetFormulation::almansi ? GENERATE(1, 10) : GENERATE(100, 2000);
  CAPTURE(gfem::test::formulation_name(how), steps);
  gfem::test::TetMesh m = patch_mesh(how);
  gfem::TetCornerLoads loads;
  loads.resize(m.tets.size(), false);
  double largest_load = 0.0;
  turn_rigidly(m, steps, loads, largest_load);
  // Scale: the stress of a strain of 1e-12, and its force on a 1/9 m2 face.
  const double stress_scale = kSteel.young * 1e-12;
  INFO("largest |sigma| " << largest_stress(m.tets) << " Pa, largest corner load " << largest_load << " N");
  CHECK(largest_stress(m.tets) < stress_scale);
  CHECK(largest_load < stress_scale / 9.0);
}

TEST_CASE("tet rigid motion: a pre-stressed body turned rigidly carries Q sigma Q^T (updated Lagrangian)", "[tet]") {
  const std::size_t steps = GENERATE(10, 100, 1000);
  CAPTURE(steps);
  gfem::test::TetMesh m = patch_mesh(gfem::TetFormulation::updated_lagrangian);
  gfem::Mat3 sigma0;
  sigma0 << 50.0, -20.0, 10.0,  //
      -20.0, -30.0, 40.0,       //
      10.0, 40.0, 80.0;
  sigma0 *= 1e6;  // Pa
  for (gfem::TetState& s : m.tets.state) s.stress = gfem::voigt_of(sigma0);
  gfem::TetCornerLoads loads;
  loads.resize(m.tets.size(), false);
  double largest_load = 0.0;
  const gfem::Mat3 q = turn_rigidly(m, steps, loads, largest_load);
  const gfem::Mat3 expected = q * sigma0 * q.transpose();
  double error = 0.0;
  for (const gfem::TetState& s : m.tets.state)
    error = std::max(error, (gfem::tensor_of(s.stress) - expected).cwiseAbs().maxCoeff() / sigma0.cwiseAbs().maxCoeff());
  // With chord velocities on the mid-step geometry, the kernel's spin is the
  // Cayley form of the step's rotation, and Hughes-Winget's Q is that
  // rotation, exactly: what is left is round-off, the positions' (a strain
  // near 1e-15, E 1e-15 = 2e-4 Pa, that telescopes over the steps) and the
  // turns' (eps a step).
  INFO("max |sigma - Q sigma0 Q^T| / |sigma0| = " << error);
  CHECK(error < 1e-10);
}

namespace {

// A fixed-free bar of 1 x 1 x 20 cubes of 0.05 m (120 elements, L = 1 m),
// nu = 0 so that its waves are axial, released from the reference in its
// first mode's velocity shape (1e-5 strain rates) and run by central
// differences at 0.9 of the stable step: the tip's mean u_z at every step.
const gfem::Material kBarMaterial{"bar", 2.0e11, 0.0, 7800.0};
constexpr double kBarLength = 1.0;  // m

struct TipHistory {
  double dt = 0.0;         // s
  std::vector<double> u;   // m, after step n + 1
};
TipHistory fixed_free_bar(gfem::TetFormulation how, double stiffness_damping_s, double periods) {
  gfem::test::TetMesh m = gfem::test::box_mesh(1, 1, 20, gfem::Vec3::Constant(0.05), kBarMaterial, how);
  m.tets.stiffness_damping_s = stiffness_damping_s;
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    const double z = m.nodes.position[v].z();
    if (z < 1e-12) m.nodes.fixed[v] = gfem::kAllDofsFixed;
    m.nodes.velocity[v] = gfem::Vec3(0.0, 0.0, 0.05 * std::sin(std::numbers::pi * z / (2.0 * kBarLength)));
  }
  double smallest_step = 1.0;
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    smallest_step = std::min(smallest_step, gfem::tet_element_stable_step(m.tets, e, m.materials, m.nodes));
  gfem::UpdateParameters p;
  p.dt = 0.9 * smallest_step;
  p.half_kick = true;
  const double c = std::sqrt(kBarMaterial.young / kBarMaterial.density);
  const double period = 4.0 * kBarLength / c;  // s, of the first mode
  TipHistory history;
  history.dt = p.dt;
  gfem::TetCornerLoads loads;
  loads.resize(m.tets.size(), false);
  const std::size_t steps = static_cast<std::size_t>(periods * period / p.dt);
  for (std::size_t n = 0; n < steps; ++n) {
    REQUIRE(gfem::tet_internal_forces(m.tets, m.materials, m.nodes, p.dt, 0, m.tets.size(), loads).failed() == 0);
    gfem::test::gather(m.tets, loads, m.nodes);
    REQUIRE(gfem::update_nodes(m.nodes, p, 0, m.nodes.size()));
    p.half_kick = false;
    double u = 0.0;
    for (std::uint32_t v : {m.node(0, 0, 20), m.node(1, 0, 20), m.node(0, 1, 20), m.node(1, 1, 20)})
      u += 0.25 * (m.nodes.position[v].z() - kBarLength);
    history.u.push_back(u);
  }
  return history;
}

// The times (s) at which u changes sign, linear between steps.
std::vector<double> zero_crossings(const TipHistory& h) {
  std::vector<double> t;
  for (std::size_t n = 1; n < h.u.size(); ++n)
    if ((h.u[n - 1] > 0.0) != (h.u[n] > 0.0))
      t.push_back(h.dt * (double(n) + h.u[n - 1] / (h.u[n - 1] - h.u[n])));
  return t;
}

// |u| at its extremes, one between each two crossings (the first from the start).
std::vector<double> extremes(const TipHistory& h) {
  std::vector<double> peaks{0.0};
  for (std::size_t n = 1; n < h.u.size(); ++n) {
    if ((h.u[n - 1] > 0.0) != (h.u[n] > 0.0)) peaks.push_back(0.0);
    peaks.back() = std::max(peaks.back(), std::abs(h.u[n]));
  }
  peaks.pop_back();  // the last half cycle is not complete
  return peaks;
}

}  // namespace

TEST_CASE("tet fixed-free bar: the first axial frequency is c / (4 L)", "[tet]") {
  const gfem::TetFormulation how = GENERATE(gfem::TetFormulation::updated_lagrangian, gfem::TetFormulation::almansi,
                                            gfem::TetFormulation::linear);
  CAPTURE(gfem::test::formulation_name(how));
  const double expected = std::sqrt(kBarMaterial.young / kBarMaterial.density) / (4.0 * kBarLength);  // Hz
  // The tip's u_z crosses zero at T/2, T, 3T/2: the period is the time
  // between the first and the third.
  const TipHistory tip = fixed_free_bar(how, 0.0, 1.6);
  const std::vector<double> crossings = zero_crossings(tip);
  REQUIRE(crossings.size() >= 3);
  const double frequency = 1.0 / (crossings[2] - crossings[0]);
  INFO("f = " << frequency << " Hz, c / (4 L) = " << expected << " Hz, error " << frequency / expected - 1.0
              << ", " << tip.u.size() << " steps of " << tip.dt << " s");
  CHECK(std::abs(frequency / expected - 1.0) < 0.005);
}

TEST_CASE("tet fixed-free bar with stiffness damping: mode 1 decays at zeta = beta omega / 2", "[tet]") {
  const gfem::TetFormulation how = GENERATE(gfem::TetFormulation::updated_lagrangian, gfem::TetFormulation::almansi,
                                            gfem::TetFormulation::linear);
  const double zeta_wanted = GENERATE(0.02, 0.08);
  CAPTURE(gfem::test::formulation_name(how), zeta_wanted);
  const double omega_1 = 2.0 * std::numbers::pi * std::sqrt(kBarMaterial.young / kBarMaterial.density) /
                         (4.0 * kBarLength);  // 1/s, c / (4 L)
  const double beta = 2.0 * zeta_wanted / omega_1;  // s
  const TipHistory tip = fixed_free_bar(how, beta, 3.1);
  const std::vector<double> crossings = zero_crossings(tip), peaks = extremes(tip);
  REQUIRE(crossings.size() >= 4);
  REQUIRE(peaks.size() >= 6);
  // Damped period from the crossings; over two periods the extremes shrink
  // by exp(4 pi zeta / sqrt(1 - zeta^2)); omega_n = omega_d / sqrt(1 -
  // zeta^2), both measured here. Peak-to-peak (two extremes on opposite
  // sides): the updated Lagrangian's first step, the half kick, takes v(0)
  // for v(-1/2) and offsets its mean by v(0) dt, 2 % of the amplitude here.
  const double omega_d = 2.0 * std::numbers::pi / (crossings[3] - crossings[1]);
  const double decrement = std::log((peaks[0] + peaks[1]) / (peaks[4] + peaks[5])) /
                           (4.0 * std::numbers::pi);  // zeta / sqrt(1 - zeta^2)
  const double zeta = decrement / std::sqrt(1.0 + decrement * decrement);
  const double omega_n = omega_d / std::sqrt(1.0 - zeta * zeta);
  const double expected = beta * omega_n / 2.0;
  INFO(gfem::test::formulation_name(how) << ": zeta " << zeta << ", beta omega_n / 2 = " << expected << " (omega_n " << omega_n << " 1/s, c / 4L gives "
               << omega_1 << "), error " << zeta / expected - 1.0 << ", " << tip.u.size() << " steps of " << tip.dt
               << " s");
  // Measured: within 0.2 % (0.16 % at zeta = 0.02, the higher modes' residue in the first extremes).
  CHECK(std::abs(zeta / expected - 1.0) < 0.005);
}

TEST_CASE("tet stiffness damping: a rigid translation and turn make no damping force", "[tet]") {
  // Linear is left out: it is not objective, a turn strains it.
  const gfem::TetFormulation how = GENERATE(gfem::TetFormulation::almansi, gfem::TetFormulation::updated_lagrangian);
  const std::size_t steps = GENERATE(10, 100);
  CAPTURE(gfem::test::formulation_name(how), steps);
  gfem::test::TetMesh m = patch_mesh(how);
  // Large: a rate of deformation of 1e-6 1/s would show as beta E 1e-6 = 2e2 Pa.
  m.tets.stiffness_damping_s = 1e-3;
  gfem::TetCornerLoads loads;
  loads.resize(m.tets.size(), false);
  double largest_load = 0.0;
  turn_rigidly(m, steps, loads, largest_load);
  const double stress_scale = kSteel.young * 1e-12;  // Pa, as for the undamped turn
  INFO("largest corner load " << largest_load << " N, largest |sigma| " << largest_stress(m.tets) << " Pa");
  CHECK(largest_load < stress_scale / 9.0);
  CHECK(largest_stress(m.tets) < stress_scale);
}
