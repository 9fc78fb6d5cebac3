// The explicit shell kernel against its own linear stiffness and against
// rigid motion, and its stable time step.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <random>

#include "support/shell.hpp"

namespace {

const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};

// One distorted quad, turned and moved out of the xy plane so that the
// local frame is not the global one.
// warp_m lifts the third corner off the plane of the other three.
gfem::test::ShellMesh distorted_element(double thickness_m, double warp_m = 0.0) {
  gfem::test::ShellMesh m;
  m.materials = {kSteel};
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.7, gfem::Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const gfem::Vec3 shift(0.4, -1.2, 2.0);
  const gfem::Vec3 flat[4] = {{0.0, 0.0, 0.0}, {1.1, 0.15, 0.0}, {1.25, 0.9, warp_m}, {-0.05, 1.0, 0.0}};
  for (const auto& p : flat) m.nodes.add(turn * p + shift, 0.0, 0.0);
  gfem::shell_elements(m).add({0, 1, 2, 3}, thickness_m, 0);
  gfem::add_shell_lumped_mass(gfem::shell_elements(m), m.materials, m.nodes);
  return m;
}

}  // namespace

TEST_CASE("shell kernel: one step from rest gives the internal force K u", "[shell]") {
  const unsigned seed = GENERATE(1u, 2u, 3u);
  const double thickness = GENERATE(0.01, 0.3);
  const double warp = GENERATE(0.0, 0.05);
  CAPTURE(seed, thickness, warp);
  gfem::test::ShellMesh m = distorted_element(thickness, warp);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double amplitude = 1e-9;  // m and rad: the O(u) geometry change stays below 1e-8 relative
  Eigen::VectorXd u(24);
  for (int d = 0; d < 24; ++d) u[d] = amplitude * uniform(random);

  const double dt = 1e-6;  // s; the increment dt * (u / dt) is u whatever dt is
  for (int i = 0; i < 4; ++i) {
    m.nodes.velocity[i] = u.segment<3>(6 * i) / dt;
    m.nodes.angular_velocity[i] = u.segment<3>(6 * i + 3) / dt;
  }
  gfem::ShellCornerLoads loads;
  loads.resize(1);
  const gfem::ShellTally tally = gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, dt, 0, 1, loads);
  REQUIRE(tally.inverted == 0);
  REQUIRE(tally.non_finite == 0);

  const Eigen::VectorXd ku = gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes, 0.0) * u;
  Eigen::VectorXd internal(24);
  for (int i = 0; i < 4; ++i) {
    internal.segment<3>(6 * i) = -loads.force[0][i];
    internal.segment<3>(6 * i + 3) = -loads.moment[0][i];
  }
  const double difference = (internal - ku).cwiseAbs().maxCoeff() / ku.cwiseAbs().maxCoeff();
  INFO("max |f - K u| / max |K u| = " << difference);
  CHECK(difference < 1e-6);
}

TEST_CASE("shell kernel: stiffness damping adds beta K v to the forces, not to the resultants", "[shell]") {
  // One step from rest with v = u / dt: the forces are K u + beta K v =
  // (1 + beta / dt) K u, the resultants those of K u alone.
  const double beta_over_dt = GENERATE(0.5, 3.0);
  CAPTURE(beta_over_dt);
  gfem::test::ShellMesh m = distorted_element(0.05, 0.02);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd u(24);
  for (int d = 0; d < 24; ++d) u[d] = 1e-9 * uniform(random);
  const double dt = 1e-6;  // s
  for (int i = 0; i < 4; ++i) {
    m.nodes.velocity[i] = u.segment<3>(6 * i) / dt;
    m.nodes.angular_velocity[i] = u.segment<3>(6 * i + 3) / dt;
  }
  gfem::ShellElements undamped = gfem::shell_elements(m);
  gfem::shell_elements(m).stiffness_damping_s = beta_over_dt * dt;
  gfem::ShellCornerLoads loads, undamped_loads;
  loads.resize(1);
  undamped_loads.resize(1);
  REQUIRE(gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, dt, 0, 1, loads).inverted == 0);
  REQUIRE(gfem::shell_internal_forces(undamped, m.materials, m.nodes, dt, 0, 1, undamped_loads).inverted == 0);
  const Eigen::VectorXd ku = gfem::shell_stiffness(undamped, m.materials, m.nodes, 0.0) * u;
  Eigen::VectorXd internal(24);
  for (int i = 0; i < 4; ++i) {
    internal.segment<3>(6 * i) = -loads.force[0][i];
    internal.segment<3>(6 * i + 3) = -loads.moment[0][i];
  }
  const double difference = (internal - (1.0 + beta_over_dt) * ku).cwiseAbs().maxCoeff() /
                            ((1.0 + beta_over_dt) * ku.cwiseAbs().maxCoeff());
  INFO("max |f - (1 + beta/dt) K u| / max |(1 + beta/dt) K u| = " << difference);
  CHECK(difference < 1e-6);  // as for K u alone: the O(u) geometry change
  CHECK(gfem::shell_elements(m).state[0].resultant == undamped.state[0].resultant);
  // The stable step: (2/omega)(sqrt(1 + xi^2) - xi) with omega = 2 / (L_s / c), xi = beta omega / 2.
  const double step = gfem::shell_element_stable_step(undamped, 0, m.materials, m.nodes);
  const double xi = beta_over_dt * dt / step;
  CHECK(gfem::shell_element_stable_step(gfem::shell_elements(m), 0, m.materials, m.nodes) ==
        Approx(step * (std::sqrt(1.0 + xi * xi) - xi)).epsilon(1e-12));
}

TEST_CASE("shell kernel: a large rigid rotation and translation make no stress", "[shell]") {
  const double warp = GENERATE(0.0, 0.05);
  gfem::test::ShellMesh m = distorted_element(0.05, warp);
  const std::size_t steps = GENERATE(100, 2000);
  CAPTURE(steps, warp);
  const gfem::Vec3 axis = gfem::Vec3(1.0, 2.0, -3.0).normalized();
  const gfem::Vec3 travel(0.3, -0.2, 0.5);  // m over the run
  const double total_angle = std::numbers::pi / 2.0, dt = 1e-4;
  std::vector<gfem::Vec3> reference = m.nodes.position;
  const gfem::Vec3 centre = 0.25 * (reference[0] + reference[1] + reference[2] + reference[3]);
  gfem::ShellCornerLoads loads;
  loads.resize(1);
  double largest_force = 0.0, largest_moment = 0.0;
  for (std::size_t k = 1; k <= steps; ++k) {
    const double s = double(k) / double(steps);
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(s * total_angle, axis).toRotationMatrix();
    for (int i = 0; i < 4; ++i) {
      const gfem::Vec3 x = centre + s * travel + rotation * (reference[i] - centre);
      m.nodes.velocity[i] = (x - m.nodes.position[i]) / dt;
      // The spin that matches the chord velocity on the mid-step geometry
      // (Cayley): 2 tan(dtheta / 2) / dt, not dtheta / dt (they differ by
      // dtheta^3 / 12 a step).
      m.nodes.angular_velocity[i] = axis * (2.0 * std::tan(0.5 * total_angle / double(steps)) / dt);
      m.nodes.position[i] = x;
    }
    const gfem::ShellTally tally = gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, dt, 0, 1, loads);
    REQUIRE(tally.inverted + tally.non_finite == 0);
    for (int i = 0; i < 4; ++i) {
      largest_force = std::max(largest_force, loads.force[0][i].norm());
      largest_moment = std::max(largest_moment, loads.moment[0][i].norm());
    }
  }
  // Scale: the force of a membrane strain of 1e-9 over a unit edge, E t 1e-9.
  const double force_scale = kSteel.young * 0.05 * 1e-9;
  INFO("largest corner force " << largest_force << " N, moment " << largest_moment << " N m");
  CHECK(largest_force < force_scale);
  CHECK(largest_moment < force_scale * 0.05);
  for (double r : gfem::shell_elements(m).state[0].resultant) CHECK(std::abs(r) < force_scale);
}

namespace {

// omega_max of lumped M and K on the DOFs for which keep(dof) is true (rad/s).
template <class Keep>
double highest_frequency(const gfem::test::ShellMesh& m, Keep keep) {
  const Eigen::MatrixXd k = Eigen::MatrixXd(gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes, 0.0));
  std::vector<int> dofs;
  for (int d = 0; d < int(k.rows()); ++d)
    if (keep(d)) dofs.push_back(d);
  Eigen::MatrixXd a(dofs.size(), dofs.size());
  for (std::size_t r = 0; r < dofs.size(); ++r)
    for (std::size_t c = 0; c < dofs.size(); ++c) {
      const auto mass = [&](int d) { return d % 6 < 3 ? m.nodes.mass[d / 6] : m.nodes.rotary_inertia[d / 6]; };
      a(r, c) = k(dofs[r], dofs[c]) / std::sqrt(mass(dofs[r]) * mass(dofs[c]));
    }
  return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues().maxCoeff());
}

}  // namespace

TEST_CASE("shell rotary inertia keeps the rotational modes inside the stable step", "[shell]") {
  // One free element, translations held: the rotational subsystem (bending,
  // transverse shear, their hourglass terms) against the lumped rotary
  // inertia m (A/8 + t^2/12), from thin to thicker than the element is wide.
  const double thickness = GENERATE(0.001, 0.05, 0.3, 1.0);
  const int shape = GENERATE(0, 1, 2);
  CAPTURE(thickness, shape);
  gfem::test::ShellMesh m;
  m.materials = {kSteel};
  const gfem::Vec3 corners[3][4] = {
      {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
      {{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {0, 1, 0}},
      {{0, 0, 0}, {1.1, 0.15, 0}, {1.25, 0.9, 0}, {-0.05, 1.0, 0}}};
  for (const auto& p : corners[shape]) m.nodes.add(p, 0.0, 0.0);
  gfem::shell_elements(m).add({0, 1, 2, 3}, thickness, 0);
  gfem::add_shell_lumped_mass(gfem::shell_elements(m), m.materials, m.nodes);
  const double dt = gfem::shell_stable_time_step(gfem::shell_elements(m), m.materials, m.nodes);
  const double rotational = highest_frequency(m, [](int d) { return d % 6 >= 3; });
  const double all = highest_frequency(m, [](int) { return true; });
  INFO("rotational omega_max dt = " << rotational * dt << ", all DOFs " << all * dt);
  CHECK(rotational * dt <= 2.0);
}

TEST_CASE("shell stable step bounds the highest frequency of a free plate mesh", "[shell]") {
  // The element bound is not sharp: a lone square's dilatation mode has
  // omega dt = 2 sqrt(1 + nu) at dt = L_s / c; the assembled mesh is what
  // the central difference must keep below omega dt = 2.
  const double thickness = GENERATE(0.01, 0.1);
  const std::size_t nx = GENERATE(4, 8);
  CAPTURE(thickness, nx);
  const gfem::test::ShellMesh m = gfem::test::rectangular_plate(1.0, 1.0, nx, nx, thickness, kSteel);
  const double dt = gfem::shell_stable_time_step(gfem::shell_elements(m), m.materials, m.nodes);
  const double all = highest_frequency(m, [](int) { return true; });
  // Measured at dt = L_s / c: omega_max dt = 2.014 (4 x 4) and 2.006 (8 x 8),
  // from the dilatation of the free corner elements; the safety factor 0.9
  // used for runs keeps it at 1.81.
  INFO("omega_max L_s / c = " << all * dt);
  CHECK(all * dt <= 2.05);
  CHECK(all * 0.9 * dt <= 2.0);
}

TEST_CASE("shell plate vibrating freely at 0.9 of the stable step keeps its energy", "[shell]") {
  // Simply supported 8 x 8 plate, random small initial velocities on the free
  // DOFs (every mode excited). For a linear system the central difference
  // conserves H = 1/2 v(n+1/2)' M v(n+1/2) + 1/2 u(n)' K u(n+1) exactly.
  const double thickness = GENERATE(0.01, 0.1);
  CAPTURE(thickness);
  gfem::test::ShellMesh m = gfem::test::rectangular_plate(1.0, 1.0, 8, 8, thickness, kSteel);
  for (std::size_t j = 0; j <= 8; ++j)
    for (std::size_t i = 0; i <= 8; ++i)
      if (i == 0 || j == 0 || i == 8 || j == 8) m.nodes.fixed[m.node(i, j)] = 0x07;
  const Eigen::SparseMatrix<double> k = gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes, 0.0);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const std::size_t n = m.nodes.size();
  for (std::size_t v = 0; v < n; ++v)
    for (int d = 0; d < 3; ++d) {
      if (!(m.nodes.fixed[v] & (1u << d))) m.nodes.velocity[v][d] = 1e-4 * uniform(random);  // m/s
      if (d < 2) m.nodes.angular_velocity[v][d] = 1e-3 * uniform(random);                  // rad/s
    }
  const double dt = 0.9 * gfem::shell_stable_time_step(gfem::shell_elements(m), m.materials, m.nodes);
  // The rate form reads the stored velocities as v(-1/2): the unstrained
  // configuration is x(-1) = x(0) - dt v(-1/2), and u(0) = dt v(-1/2).
  std::vector<gfem::Vec3> reference(n);
  Eigen::VectorXd u(6 * n), u_next(6 * n);
  for (std::size_t v = 0; v < n; ++v) {
    reference[v] = m.nodes.position[v] - dt * m.nodes.velocity[v];
    u.segment<3>(6 * v) = dt * m.nodes.velocity[v];
    u.segment<3>(6 * v + 3) = dt * m.nodes.angular_velocity[v];
  }
  gfem::ShellCornerLoads loads;
  loads.resize(gfem::shell_elements(m).size());
  gfem::UpdateParameters p;
  p.dt = dt;
  auto kinetic = [&] {
    double e = 0.0;
    for (std::size_t v = 0; v < n; ++v)
      e += 0.5 * m.nodes.mass[v] * m.nodes.velocity[v].squaredNorm() +
           0.5 * m.nodes.rotary_inertia[v] * m.nodes.angular_velocity[v].squaredNorm();
    return e;
  };
  double first = 0.0, lowest = INFINITY, highest = 0.0;
  const int steps = 20000;
  for (int s = 0; s < steps; ++s) {
    gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, dt, 0, gfem::shell_elements(m).size(), loads);
    gfem::test::gather(gfem::shell_elements(m), loads, m.nodes);
    REQUIRE(gfem::update_nodes(m.nodes, p, 0, n));
    for (std::size_t v = 0; v < n; ++v) {
      u_next.segment<3>(6 * v) = m.nodes.position[v] - reference[v];
      u_next.segment<3>(6 * v + 3) = u.segment<3>(6 * v + 3) + dt * m.nodes.angular_velocity[v];
    }
    const double h = kinetic() + 0.5 * u.dot(k * u_next);
    if (s == 0) first = h;
    lowest = std::min(lowest, h);
    highest = std::max(highest, h);
    u = u_next;
  }
  INFO("H from " << lowest / first << " to " << highest / first << " of its first value over " << steps
                 << " steps");
  CHECK(lowest > (1.0 - 1e-4) * first);
  CHECK(highest < (1.0 + 1e-4) * first);
}

TEST_CASE("shell element has no zero-energy mode beyond rigid motion and drilling", "[shell]") {
  // 24 DOFs: 6 rigid motions and the 3 corner drilling modes that leave the
  // mean theta_z unchanged (the one-point drilling stiffness holds only the
  // mean against omega) are the only zero eigenvalues; the drilling
  // regulariser of the static solver leaves the 6 rigid motions. The
  // hourglass control removes the 5 spurious modes of the one-point element.
  const double drilling = GENERATE(0.0, gfem::kShellDrillingFraction);
  const double thickness = GENERATE(0.01, 0.3);
  const double warp = GENERATE(0.0, 0.05);
  CAPTURE(drilling, thickness, warp);
  gfem::test::ShellMesh m = distorted_element(thickness, warp);
  const Eigen::MatrixXd k = Eigen::MatrixXd(gfem::shell_stiffness(gfem::shell_elements(m), m.materials, m.nodes, drilling));
  // Rotations scaled by a length so that all DOFs have comparable units.
  Eigen::VectorXd scale(24);
  for (int d = 0; d < 24; ++d) scale[d] = d % 6 < 3 ? 1.0 : 1.0 / thickness;
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scale.asDiagonal() * k * scale.asDiagonal()).eigenvalues();
  const double largest = eigenvalues.maxCoeff();
  // The drilling penalty is 1e-6 G t A: count below 1e-9 of the largest.
  int zero = 0;
  for (int i = 0; i < 24; ++i) zero += eigenvalues[i] < 1e-10 * largest;
  INFO("eigenvalues / largest: " << (eigenvalues / largest).transpose());
  CHECK(zero == (drilling > 0.0 ? 6 : 9));
}

TEST_CASE("shell kernel: a stressed element turned rigidly keeps its resultants", "[shell]") {
  // Corotational frame: the resultants stay in the local frame, the corner
  // forces turn with the element (warped, so that the corners sit off the
  // mean plane).
  gfem::test::ShellMesh m = distorted_element(0.05, 0.05);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const double dt = 1e-4;
  for (int i = 0; i < 4; ++i) {
    m.nodes.velocity[i] = gfem::Vec3(uniform(random), uniform(random), uniform(random)) * (1e-7 / dt);
    m.nodes.angular_velocity[i] = gfem::Vec3(uniform(random), uniform(random), uniform(random)) * (1e-7 / dt);
    m.nodes.position[i] += dt * m.nodes.velocity[i];
  }
  gfem::ShellCornerLoads loads;
  loads.resize(1);
  gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, dt, 0, 1, loads);
  const auto initial = gfem::shell_elements(m).state[0].resultant;
  const auto initial_force = loads.force[0];
  const std::vector<gfem::Vec3> reference = m.nodes.position;
  const gfem::Vec3 centre = 0.25 * (reference[0] + reference[1] + reference[2] + reference[3]);
  const gfem::Vec3 axis = gfem::Vec3(-2.0, 1.0, 0.5).normalized();
  const double total_angle = 2.0, steps = 1000;
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(k / steps * total_angle, axis).toRotationMatrix();
    for (int i = 0; i < 4; ++i) {
      const gfem::Vec3 x = centre + rotation * (reference[i] - centre);
      m.nodes.velocity[i] = (x - m.nodes.position[i]) / dt;
      m.nodes.angular_velocity[i] = axis * (2.0 * std::tan(0.5 * total_angle / steps) / dt);
      m.nodes.position[i] = x;
    }
    gfem::shell_internal_forces(gfem::shell_elements(m), m.materials, m.nodes, dt, 0, 1, loads);
  }
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(total_angle, axis).toRotationMatrix();
  double force_scale = 0.0;
  for (int i = 0; i < 4; ++i) force_scale = std::max(force_scale, initial_force[i].norm());
  for (std::size_t r = 0; r < gfem::kShellResultantCount; ++r) {
    CAPTURE(r);
    CHECK(gfem::shell_elements(m).state[0].resultant[r] == Approx(initial[r]).margin(1e-9 * std::abs(initial[r]) + 1e-12));
  }
  // Round-off of 1000 frame updates: about 2e-9 of the force.
  for (int i = 0; i < 4; ++i) CHECK((loads.force[0][i] - turn * initial_force[i]).norm() < 1e-8 * force_scale);
}

TEST_CASE("shell transverse shear on a parallelogram is BLT's one-point shear", "[shell]") {
  // The edge-tied (MITC4) centre shear equals dw/dx + (1/4) sum theta_y and
  // dw/dy - (1/4) sum theta_x whenever opposite edges are parallel.
  const std::array<gfem::Vec3, 4> corner{gfem::Vec3(0.0, 0.0, 0.0), gfem::Vec3(1.3, 0.2, 0.0),
                                         gfem::Vec3(1.7, 1.1, 0.0), gfem::Vec3(0.4, 0.9, 0.0)};
  const gfem::ShellGeometry g = gfem::shell_geometry(corner);
  const gfem::ShellOperator op = gfem::shell_operator(g, 0.1, kSteel);
  for (int i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK(op.strain(gfem::kShellShear, 6 * i + 2) == Approx(g.b1[i]).margin(1e-14));
    CHECK(op.strain(gfem::kShellShear, 6 * i + 4) == Approx(0.25).margin(1e-14));
    CHECK(op.strain(gfem::kShellShear, 6 * i + 3) == Approx(0.0).margin(1e-14));
    CHECK(op.strain(gfem::kShellShear + 1, 6 * i + 2) == Approx(g.b2[i]).margin(1e-14));
    CHECK(op.strain(gfem::kShellShear + 1, 6 * i + 3) == Approx(-0.25).margin(1e-14));
    CHECK(op.strain(gfem::kShellShear + 1, 6 * i + 4) == Approx(0.0).margin(1e-14));
  }
}
