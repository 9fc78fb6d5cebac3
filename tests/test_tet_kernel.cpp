// The tetrahedron's kernel against its own element stiffness, its mass, its
// failure records, its quality measure, and its stable step against the
// element's highest eigenvalue.
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <iomanip>
#include <limits>
#include <random>

#include "solver/elements/tet/tet_geometry.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "solver/integration/central_difference.hpp"
#include "support/tet.hpp"

namespace {

const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};

const auto kAllFormulations = {gfem::TetFormulation::updated_lagrangian, gfem::TetFormulation::almansi,
                               gfem::TetFormulation::linear};

// One distorted element, turned and moved off the axes.
gfem::test::TetMesh distorted_element(gfem::TetFormulation how) {
  gfem::test::TetMesh m;
  m.materials = {kSteel};
  const gfem::Mat3 turn = Eigen::AngleAxisd(0.7, gfem::Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const gfem::Vec3 shift(0.4, -1.2, 2.0);
  const gfem::Vec3 shape[4] = {{0.0, 0.0, 0.0}, {1.1, 0.15, -0.1}, {0.2, 0.9, 0.05}, {0.3, 0.25, 0.7}};
  for (const auto& p : shape) m.nodes.add(turn * p + shift, 0.0, 0.0);
  m.tets.add({0, 1, 2, 3}, 0, how, m.nodes);
  gfem::add_tet_lumped_mass(m.tets, m.materials, m.nodes);
  return m;
}

}  // namespace

TEST_CASE("tet kernel: lumped mass is rho V0 / 4 a corner and sums to rho V", "[tet]") {
  const gfem::Vec3 h(0.3, 0.2, 0.5);
  const auto jitter = [&](const gfem::Vec3& p) {  // interior nodes off the grid, the box unchanged
    const bool inside = p.x() > 0.01 && p.x() < 0.59 && p.y() > 0.01 && p.y() < 0.39 && p.z() > 0.01 && p.z() < 0.99;
    return inside ? gfem::Vec3(p + gfem::Vec3(0.04, -0.03, 0.07)) : p;
  };
  gfem::test::TetMesh m = gfem::test::box_mesh(2, 2, 2, h, kSteel, gfem::TetFormulation::almansi, jitter);
  double mass = 0.0;
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    mass += m.nodes.mass[v];
    CHECK(m.nodes.rotary_inertia[v] == 0.0);
  }
  const double expected = kSteel.density * (2 * h.x()) * (2 * h.y()) * (2 * h.z());
  CAPTURE(mass, expected);
  CHECK(std::abs(mass - expected) < 1e-13 * expected);
  // The interior node's share: a quarter of the volume of its elements.
  const std::uint32_t centre = m.node(1, 1, 1);
  double around = 0.0;
  for (std::size_t e = 0; e < m.tets.size(); ++e)
    for (std::uint32_t v : m.tets.nodes[e])
      if (v == centre) around += m.tets.reference[e].volume;
  CHECK(std::abs(m.nodes.mass[centre] - kSteel.density * around / 4.0) < 1e-13 * m.nodes.mass[centre]);
}

TEST_CASE("tet kernel: one step from rest with v = u / dt gives the internal force K u", "[tet]") {
  const gfem::TetFormulation how = GENERATE(values(kAllFormulations));
  const unsigned seed = GENERATE(1u, 2u, 3u);
  CAPTURE(gfem::test::formulation_name(how), seed);
  gfem::test::TetMesh m = distorted_element(how);
  std::array<gfem::Vec3, 4> reference;
  for (int a = 0; a < 4; ++a) reference[a] = m.nodes.position[a];
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  // m: linear is K u for any u, so a large one keeps x - X clear of
  // round-off; almansi and UL see O(u) geometry change, and almansi reads u
  // back from x - X, resolved to eps |X| / u.
  const double amplitude = how == gfem::TetFormulation::linear ? 1e-4
                           : how == gfem::TetFormulation::almansi ? 1e-7 : 1e-9;
  Eigen::Matrix<double, 12, 1> u;
  for (int d = 0; d < 12; ++d) u[d] = amplitude * uniform(random);
  const double dt = 1e-6;  // s; the increment dt (u / dt) is u whatever dt is
  for (int a = 0; a < 4; ++a) {
    m.nodes.position[a] += u.segment<3>(3 * a);  // x(n) = X + u after the step from rest
    m.nodes.velocity[a] = u.segment<3>(3 * a) / dt;
  }
  gfem::TetCornerLoads loads;
  loads.resize(1, false);
  const gfem::ElementTally tally = gfem::tet_internal_forces(m.tets, m.materials, m.nodes, dt, 0, 1, loads);
  REQUIRE(tally.failed() == 0);

  const Eigen::Matrix<double, 12, 1> ku = gfem::test::element_stiffness(reference, kSteel) * u;
  Eigen::Matrix<double, 12, 1> internal;
  for (int a = 0; a < 4; ++a) internal.segment<3>(3 * a) = -loads.force[0][a];
  const double difference = (internal - ku).cwiseAbs().maxCoeff() / ku.cwiseAbs().maxCoeff();
  INFO("max |f - K u| / max |K u| = " << difference);
  // linear: the same operator, to round-off; the others: K u plus O(u) geometry.
  CHECK(difference < (how == gfem::TetFormulation::linear ? 1e-10 : 1e-6));
}

TEST_CASE("tet kernel: an inverted element is skipped and reported with its signed volume", "[tet]") {
  const gfem::TetFormulation how = GENERATE(values(kAllFormulations));
  CAPTURE(gfem::test::formulation_name(how));
  gfem::test::TetMesh m;
  m.materials = {kSteel};
  const gfem::Vec3 shape[5] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  for (const auto& p : shape) m.nodes.add(p, 0.0, 0.0);
  m.tets.add({0, 1, 2, 3}, 0, how, m.nodes);
  m.tets.add({1, 2, 3, 4}, 0, how, m.nodes);     // positive volume 1/3
  m.nodes.position[4] = gfem::Vec3(0.2, 0.1, 0.15);  // pushed through the face 1-2-3 (x + y + z = 1)
  gfem::TetCornerLoads loads;
  loads.resize(2, false);
  loads.force[1][0] = gfem::Vec3(1, 2, 3);  // stale values the kernel must clear
  m.tets.state[1].stress[gfem::kTetXX] = 5.0;
  const gfem::ElementTally tally = gfem::tet_internal_forces(m.tets, m.materials, m.nodes, 1e-6, 0, 2, loads);

  std::array<gfem::Vec3, 4> x;
  for (int a = 0; a < 4; ++a) x[a] = m.nodes.position[a + 1];
  const double volume = (x[1] - x[0]).dot((x[2] - x[0]).cross(x[3] - x[0])) / 6.0;
  // The corner named: the smallest signed altitude 3 V / A_a, A_a the area
  // of the face opposite corner a.
  std::uint32_t farthest = 0;
  double smallest = std::numeric_limits<double>::infinity();
  for (std::uint32_t a = 0; a < 4; ++a) {
    std::array<gfem::Vec3, 3> face;
    for (std::uint32_t b = 0, k = 0; b < 4; ++b)
      if (b != a) face[k++] = x[b];
    const double area = 0.5 * (face[1] - face[0]).cross(face[2] - face[0]).norm();
    if (3.0 * volume / area < smallest) smallest = 3.0 * volume / area, farthest = a;
  }
  CAPTURE(volume, farthest);
  REQUIRE(volume < 0.0);
  CHECK(tally.inverted == 1);
  CHECK(tally.non_finite == 0);
  const gfem::FailureRecord& r = tally.first_failure;
  CHECK(r.kind == gfem::FailureKind::element_inverted);
  CHECK(r.index == 1);
  CHECK(r.order == 1);
  CHECK(r.value == Approx(volume).epsilon(1e-14));
  CHECK(r.limit == Approx(volume).epsilon(1e-14));
  CHECK(r.other == farthest);
  CHECK((r.position - 0.25 * (x[0] + x[1] + x[2] + x[3])).norm() < 1e-15);
  for (const gfem::Vec3& f : loads.force[1]) CHECK(f.norm() == 0.0);
  CHECK(m.tets.state[1].stress[gfem::kTetXX] == 5.0);
  CHECK(gfem::TetKind::failure_words.size_name == "volume");
  CHECK(gfem::TetKind::failure_words.corner_measure == "signed volume");
}

TEST_CASE("tet kernel: loads that come out not finite are zeroed and counted", "[tet]") {
  gfem::test::TetMesh m = distorted_element(gfem::TetFormulation::updated_lagrangian);
  m.nodes.velocity[2] = gfem::Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  gfem::TetCornerLoads loads;
  loads.resize(1, false);
  const gfem::ElementTally tally = gfem::tet_internal_forces(m.tets, m.materials, m.nodes, 1e-6, 0, 1, loads);
  CHECK(tally.non_finite == 1);
  CHECK(tally.inverted == 0);
  CHECK(tally.first_failure.kind == gfem::FailureKind::element_non_finite);
  for (const gfem::Vec3& f : loads.force[0]) CHECK(f.norm() == 0.0);
  for (double s : m.tets.state[0].stress) CHECK(s == 0.0);  // the stress is kept
}

TEST_CASE("tet quality: aspect ratio is longest edge over smallest altitude", "[tet]") {
  // Regular tetrahedron of edge a: altitude a sqrt(2/3), ratio sqrt(3/2),
  // whatever its size, place and turn.
  const double a = GENERATE(1e-3, 1.0, 40.0);
  const gfem::Mat3 turn = Eigen::AngleAxisd(1.1, gfem::Vec3(1, 2, 2).normalized()).toRotationMatrix();
  std::array<gfem::Vec3, 4> x = {gfem::Vec3(1, 1, 1), gfem::Vec3(1, -1, -1), gfem::Vec3(-1, 1, -1),
                                 gfem::Vec3(-1, -1, 1)};  // edge 2 sqrt(2)
  for (auto& p : x) p = turn * (a / (2 * std::sqrt(2.0)) * p) + gfem::Vec3(3, -2, 5);
  CHECK(gfem::tet_aspect_ratio(x) == Approx(std::sqrt(1.5)).epsilon(1e-12));
  CHECK(gfem::tet_smallest_altitude(x) == Approx(a * std::sqrt(2.0 / 3.0)).epsilon(1e-12));
  // A sliver: four nearly coplanar corners of a unit square, lifted by t.
  const double t = 1e-3;
  const std::array<gfem::Vec3, 4> sliver = {gfem::Vec3(0, 0, 0), gfem::Vec3(1, 0, 0), gfem::Vec3(1, 1, t),
                                            gfem::Vec3(0, 1, 0)};
  // Smallest altitude 3 V / largest face: V = t / 6; the largest face is
  // 1-2-3, normal (-t, -t, 1), area sqrt(1 + 2 t^2) / 2; the longest edge the
  // diagonal 0-2, sqrt(2 + t^2).
  const double altitude = 3.0 * (t / 6.0) / (0.5 * std::sqrt(1.0 + 2.0 * t * t));
  CHECK(gfem::tet_aspect_ratio(sliver) == Approx(std::sqrt(2.0 + t * t) / altitude).epsilon(1e-9));
  const std::array<gfem::Vec3, 4> flat = {gfem::Vec3(0, 0, 0), gfem::Vec3(1, 0, 0), gfem::Vec3(0, 1, 0),
                                          gfem::Vec3(1, 1, 0)};
  CHECK(std::isinf(gfem::tet_aspect_ratio(flat)));
}

namespace {

// 2 / sqrt(lambda_max) of K_e against the lumped mass rho V / 4 on every DOF (s).
double critical_step(const std::array<gfem::Vec3, 4>& x, const gfem::Material& material) {
  const double volume = (x[1] - x[0]).dot((x[2] - x[0]).cross(x[3] - x[0])) / 6.0;
  const Eigen::Matrix<double, 12, 12> k = gfem::test::element_stiffness(x, material);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> solver(k, Eigen::EigenvaluesOnly);
  const double lambda_max = solver.eigenvalues().maxCoeff() / (material.density * volume / 4.0);
  return 2.0 / std::sqrt(lambda_max);
}

std::vector<std::array<gfem::Vec3, 4>> test_shapes() {
  using gfem::Vec3;
  std::vector<std::array<Vec3, 4>> shapes;
  shapes.push_back({Vec3(1, 1, 1), Vec3(1, -1, -1), Vec3(-1, 1, -1), Vec3(-1, -1, 1)});  // regular
  shapes.push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)});        // corner of a cube
  for (double t : {0.3, 1e-1, 1e-2, 1e-3}) {
    shapes.push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, t), Vec3(0, 1, 0)});        // sliver
    shapes.push_back({Vec3(0, 0, 0), Vec3(t, 0, 0), Vec3(0, t, 0), Vec3(0, 0, 1)});        // needle
    shapes.push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 0.866, 0), Vec3(0.5, 0.29, t)});  // cap
    shapes.push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, t, 0), Vec3(0.5, 0, t)});    // wedge (spindle)
    shapes.push_back({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, t, 0), Vec3(1, 0, t)});        // spade
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  while (shapes.size() < 400) {
    std::array<Vec3, 4> x;
    for (auto& p : x) p = Vec3(uniform(random), uniform(random), uniform(random));
    if (std::abs(gfem::tet_shape(x).volume) > 1e-5) shapes.push_back(x);
  }
  for (auto& x : shapes)
    if (gfem::tet_shape(x).volume < 0.0) std::swap(x[2], x[3]);
  return shapes;
}

}  // namespace

TEST_CASE("tet stable step: 1/(c_d sqrt(sum 1/h_a^2)) stays below 2/omega_max of the element", "[tet]") {
  const double poisson = GENERATE(0.0, 0.3, 0.45, 0.499);
  CAPTURE(poisson);
  const gfem::Material material{"m", 2.0e11, poisson, 7800.0};
  double worst = std::numeric_limits<double>::infinity();  // min of critical / stable step
  double loosest = 0.0;      // max of critical / stable step
  double altitude_rule = 0.0;  // max of (h_min / c_d) / critical: above 1, h_min / c_d is not safe
  for (const auto& x : test_shapes()) {
    gfem::test::TetMesh m;
    m.materials = {material};
    for (const auto& p : x) m.nodes.add(p, 0.0, 0.0);
    m.tets.add({0, 1, 2, 3}, 0, gfem::TetFormulation::linear, m.nodes);
    const double step = gfem::TetKind::stable_step(m.tets, 0, m.materials, m.nodes);
    const double critical = critical_step(x, material);
    worst = std::min(worst, critical / step);
    loosest = std::max(loosest, critical / step);
    altitude_rule = std::max(altitude_rule,
                             gfem::tet_smallest_altitude(x) / gfem::dilatational_wave_speed(material) / critical);
  }
  INFO(std::setprecision(15) << "critical / stable step: worst " << worst << ", loosest " << loosest
                                        << "; (h_min / c_d) / critical up to " << altitude_rule);
  CHECK(worst >= 1.0 - 1e-12);
  CHECK(loosest < 4.0);  // the bound is not uselessly small
}

namespace {

// omega_max (1/s) and its mode of one element, free, lumped mass rho V / 4 a DOF.
struct HighestMode {
  double omega = 0.0;
  Eigen::Matrix<double, 12, 1> shape;
};
HighestMode highest_mode(const std::array<gfem::Vec3, 4>& x, const gfem::Material& material) {
  const double corner_mass = material.density * gfem::tet_shape(x).volume / 4.0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> solver(gfem::test::element_stiffness(x, material) /
                                                                             corner_mass);
  return {std::sqrt(solver.eigenvalues()[11]), solver.eigenvectors().col(11)};  // ascending
}

// Belytschko's limit of central differences with the damping force on
// v(n-1/2): (2 / omega) (sqrt(1 + xi^2) - xi), xi = beta omega / 2.
double damped_limit(double omega, double beta_s) {
  const double xi = beta_s * omega / 2.0;
  return 2.0 / omega * (std::sqrt(1.0 + xi * xi) - xi);
}

}  // namespace

TEST_CASE("tet stable step with stiffness damping stays below (2/omega_max)(sqrt(1+xi^2)-xi)", "[tet]") {
  const double xi = GENERATE(0.1, 1.0, 10.0);  // beta omega_max / 2 of each element
  CAPTURE(xi);
  const gfem::Material material{"m", 2.0e11, 0.3, 7800.0};
  double worst = std::numeric_limits<double>::infinity(), loosest = 0.0;  // of limit / step
  for (const auto& x : test_shapes()) {
    gfem::test::TetMesh m;
    m.materials = {material};
    for (const auto& p : x) m.nodes.add(p, 0.0, 0.0);
    m.tets.add({0, 1, 2, 3}, 0, gfem::TetFormulation::linear, m.nodes);
    const double omega = highest_mode(x, material).omega;
    m.tets.stiffness_damping_s = 2.0 * xi / omega;
    const double ratio = damped_limit(omega, m.tets.stiffness_damping_s) /
                         gfem::TetKind::stable_step(m.tets, 0, m.materials, m.nodes);
    worst = std::min(worst, ratio);
    loosest = std::max(loosest, ratio);
  }
  INFO(std::setprecision(15) << "damped limit / stable step: worst " << worst << ", loosest " << loosest);
  CHECK(worst >= 1.0 - 1e-12);
  // The undamped bound overestimates omega_max by at most 1.73; heavily
  // damped, the limit goes as 1 / (beta omega^2), so the ratio up to 3.
  CHECK(loosest < 4.0);
}

TEST_CASE("tet stiffness damping: the highest mode is stable just below the damped limit and grows above it",
          "[tet]") {
  const double xi = GENERATE(0.0, 0.3, 2.0);
  const double fraction = GENERATE(0.98, 1.02);  // of the damped limit
  CAPTURE(xi, fraction);
  gfem::test::TetMesh m = distorted_element(gfem::TetFormulation::linear);  // its forces are K u + beta K v
  std::array<gfem::Vec3, 4> reference;
  for (int a = 0; a < 4; ++a) reference[a] = m.nodes.position[a];
  const HighestMode mode = highest_mode(reference, kSteel);
  m.tets.stiffness_damping_s = 2.0 * xi / mode.omega;
  gfem::UpdateParameters p;
  p.dt = fraction * damped_limit(mode.omega, m.tets.stiffness_damping_s);
  p.half_kick = true;
  const double amplitude = 1e-6;  // m
  for (int a = 0; a < 4; ++a) m.nodes.position[a] += amplitude * mode.shape.segment<3>(3 * a);
  const auto modal = [&] {  // the mode's amplitude in u = x - X
    double q = 0.0;
    for (int a = 0; a < 4; ++a) q += mode.shape.segment<3>(3 * a).dot(m.nodes.position[a] - reference[a]);
    return std::abs(q);
  };
  gfem::TetCornerLoads loads;
  loads.resize(1, false);
  double late = 0.0;  // the largest amplitude over the last 100 steps, / the initial
  const int steps = 600;
  for (int n = 0; n < steps && late < 1e3; ++n) {
    REQUIRE(gfem::tet_internal_forces(m.tets, m.materials, m.nodes, p.dt, 0, 1, loads).failed() == 0);
    gfem::test::gather(m.tets, loads, m.nodes);
    REQUIRE(gfem::update_nodes(m.nodes, p, 0, m.nodes.size()));
    p.half_kick = false;
    if (n >= steps - 100 || modal() / amplitude >= 1e3) late = std::max(late, modal() / amplitude);
  }
  INFO("largest late amplitude / initial " << late);
  // Above the limit one root of the step's amplification has |r| >= 1.04
  // (xi = 2; 1.49 undamped): 600 steps grow it beyond 1e3. Below it the
  // mode keeps (undamped: u_n = u_0 cos n theta) or loses its amplitude.
  if (fraction < 1.0)
    CHECK(late <= 1.0 + 1e-9);
  else
    CHECK(late >= 1e3);
}
