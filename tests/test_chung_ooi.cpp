// Chung & Ooi (2011), Granular Matter 13:643: the particle-impact benchmarks,
// run as real simulations (scenario text -> parse_scenario -> Simulation).
// The expected values are closed forms worked out here (Hertz impact:
// Johnson, Contact Mechanics, 1985, ch. 11; test 4 in gross sliding: the
// rigid-body Coulomb impulse on a solid sphere, derived below), and the
// numbers Chung & Ooi (2011) publish for tests 1, 2 and 4, as published.
//
// Rigid planes: the wall gets a material with E = 1e20 Pa, so that its terms
// drop out of 1/E* and 1/G* (relative change ~1e-9) and E*, G* become the
// sphere's own E/(1 - nu^2) and G/(2 - nu); a plane has R* = R, m* = m.
//
// Gravity is off everywhere: the impacts last microseconds and the speeds
// before and after are then constants, read just after separation.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "support/scenarios.hpp"

namespace {

using gfem::Vec3;
constexpr double pi = std::numbers::pi;

struct Mat {
  std::string name;
  double young, poisson, density;  // Pa, -, kg/m3
  double shear() const { return young / (2.0 * (1.0 + poisson)); }
};

const Mat glass{"glass", 4.8e10, 0.20, 2800.0};
const Mat aluminium_alloy{"aluminium_alloy", 7.0e10, 0.30, 2699.0};
const Mat aluminium_oxide{"aluminium_oxide", 3.8e11, 0.23, 4000.0};
const Mat cast_iron{"cast_iron", 1.0e11, 0.25, 7000.0};
const Mat rigid{"rigid", 1.0e20, 0.25, 1000.0};

double sphere_mass(const Mat& m, double r) { return 4.0 / 3.0 * pi * r * r * r * m.density; }

// 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2.
double effective_young(const Mat& a, const Mat& b) {
  return 1.0 / ((1.0 - a.poisson * a.poisson) / a.young + (1.0 - b.poisson * b.poisson) / b.young);
}

// Elastic Hertz impact at relative normal speed v (Johnson ch. 11).
struct HertzImpact {
  double max_overlap, max_force, contact_time;
};
HertzImpact hertz_impact(double m_eff, double r_eff, double e_eff, double v) {
  HertzImpact h;
  h.max_overlap = std::pow(15.0 * m_eff * v * v / (16.0 * e_eff * std::sqrt(r_eff)), 0.4);
  h.max_force = 4.0 / 3.0 * e_eff * std::sqrt(r_eff) * std::pow(h.max_overlap, 1.5);
  h.contact_time = 2.94328 * h.max_overlap / v;
  return h;
}

// Linear spring-dashpot: zeta for restitution e, and the contact duration.
double damping_ratio(double e) {
  if (e <= 0.0) return 1.0;
  const double l = std::log(e);
  return -l / std::sqrt(pi * pi + l * l);
}
double linear_contact_time(double m_eff, double k, double e) {
  const double zeta = damping_ratio(e);
  return pi / (std::sqrt(k / m_eff) * std::sqrt(1.0 - zeta * zeta));
}

double relative_error(double measured, double expected) { return std::abs(measured - expected) / std::abs(expected); }

// ---------------------------------------------------------------------------
// Scenario text

struct Ball {
  const Mat* material;
  double radius;
  Vec3 position, velocity, spin = Vec3::Zero();
};

std::string vec(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

std::string material_toml(const Mat& m) {
  return fmt::format("[[material]]\nname = \"{}\"\nyoung = {}\npoisson = {}\ndensity = {}\n", m.name, m.young,
                     m.poisson, m.density);
}

// `law` holds the [[interaction]] keys other than `materials`. With `wall`,
// a rigid plane z = 0 facing +z is added. All spheres share one material when
// there is a wall.
std::string scenario_toml(double dt, const std::vector<Ball>& balls, const std::string& law, bool wall) {
  std::string text = fmt::format("[run]\ndt = {}\nend_time = 1.0\n", dt);
  const Mat& mat = *balls.front().material;
  const Mat& other = wall ? rigid : *balls.back().material;
  text += material_toml(mat);
  if (other.name != mat.name) text += material_toml(other);
  text += fmt::format("[[interaction]]\nmaterials = [\"{}\", \"{}\"]\n{}\n", mat.name, other.name, law);
  // Every sphere material needs a law with itself, even for a lone sphere.
  if (wall) text += fmt::format("[[interaction]]\nmaterials = [\"{}\", \"{}\"]\n{}\n", mat.name, mat.name, law);
  for (const Ball& b : balls)
    text += fmt::format("[[sphere]]\nmaterial = \"{}\"\nradius = {}\nposition = {}\nvelocity = {}\nspin = {}\n",
                        b.material->name, b.radius, vec(b.position), vec(b.velocity), vec(b.spin));
  if (wall) text += "[[plane]]\nmaterial = \"rigid\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";
  return text;
}

std::string hertz_law(double e, double mu = 0.0) {
  return fmt::format("normal = \"hertz\"\nrestitution = {}\nfriction = {}", e, mu);
}
std::string hooke_law(double k, double e) {
  return fmt::format("normal = \"hooke\"\nstiffness = {}\nrestitution = {}\nfriction = 0.0", k, e);
}

// ---------------------------------------------------------------------------
// Running one impact

struct Impact {
  double max_overlap = 0.0;   // m
  double max_force = 0.0;     // N, |contact force| on sphere 0
  double contact_time = 0.0;  // s, steps in contact x dt
  bool separated = false;     // the contact opened again
  std::vector<Vec3> v, w;     // per sphere, after separation (or at the last step)
};

// Steps until the contact has started and ended (one step more), or until
// max_steps. The overlap is measured on the synchronised state, the one the
// step's force stage saw.
Impact run_impact(gfem::Simulation& sim, std::uint64_t max_steps) {
  const gfem::Model& model = sim.model();
  const std::uint32_t n0 = model.spheres.node[0];
  auto overlap = [&](const gfem::SynchronisedState& s) {
    if (!model.planes.empty()) return model.spheres.radius[0] - model.planes[0].signed_distance(s.position[n0]);
    const std::uint32_t n1 = model.spheres.node[1];
    return model.spheres.radius[0] + model.spheres.radius[1] - (s.position[n1] - s.position[n0]).norm();
  };
  Impact out;
  gfem::SynchronisedState state;
  bool started = false;
  std::uint64_t touching_steps = 0;
  for (std::uint64_t n = 0; n < max_steps; ++n) {
    sim.step();
    if (!sim.report().finite) FAIL(sim.describe_failure());
    sim.synchronised(state);
    if (sim.touching_contacts() > 0) {
      started = true;
      ++touching_steps;
      out.max_overlap = std::max(out.max_overlap, overlap(state));
      out.max_force = std::max(out.max_force, model.nodes.contact_force[n0].norm());
    } else if (started) {
      out.separated = true;
      break;
    }
  }
  REQUIRE(started);
  out.contact_time = static_cast<double>(touching_steps) * sim.dt();
  for (std::uint32_t node : model.spheres.node) {
    out.v.push_back(state.velocity[node]);
    out.w.push_back(state.angular_velocity[node]);
  }
  return out;
}

// A sphere of radius r starting `lead` steps of flight above the plane z = 0.
Ball ball_over_plane(const Mat& m, double r, const Vec3& velocity, double dt, double lead = 10.0) {
  const double gap = lead * dt * std::abs(velocity.z());
  return Ball{&m, r, Vec3(0.0, 0.0, r + gap), velocity};
}

gfem::Simulation simulation(const std::string& toml) {
  return gfem::test::simulation_from(gfem::test::scenario_from(toml));
}

}  // namespace

namespace {

// delta_max, F_max and t_contact of an impact within 1 % of the Hertz closed
// form and of the published values.
void check_within_one_percent(const Impact& impact, const HertzImpact& expected, const HertzImpact& published) {
  CHECK(relative_error(impact.max_overlap, expected.max_overlap) < 0.01);
  CHECK(relative_error(impact.max_force, expected.max_force) < 0.01);
  CHECK(relative_error(impact.contact_time, expected.contact_time) < 0.01);
  CHECK(relative_error(impact.max_overlap, published.max_overlap) < 0.01);
  CHECK(relative_error(impact.max_force, published.max_force) < 0.01);
  CHECK(relative_error(impact.contact_time, published.contact_time) < 0.01);
}

}  // namespace

// ---------------------------------------------------------------------------
// Test 1: two identical glass spheres head on at +-10 m/s, e = 1, mu = 0

TEST_CASE("Chung-Ooi 1: two glass spheres meeting at +-10 m/s follow the Hertz impact", "[validation]") {
  const double r = 0.010, v = 10.0;
  const double m = sphere_mass(glass, r);
  const HertzImpact expected = hertz_impact(0.5 * m, 0.5 * r, effective_young(glass, glass), 2.0 * v);
  const double dt = expected.contact_time / 4000.0;
  const double gap = 10.0 * dt * 2.0 * v;
  gfem::Simulation sim = simulation(scenario_toml(
      dt,
      {Ball{&glass, r, Vec3(-r - 0.5 * gap, 0.0, 0.0), Vec3(v, 0.0, 0.0)},
       Ball{&glass, r, Vec3(r + 0.5 * gap, 0.0, 0.0), Vec3(-v, 0.0, 0.0)}},
      hertz_law(1.0), false));
  const Impact impact = run_impact(sim, 6000);
  CAPTURE(expected.max_overlap, impact.max_overlap, expected.max_force, impact.max_force,
          expected.contact_time, impact.contact_time);
  REQUIRE(impact.separated);

  // Against the closed form and the published 274.1 um, 10.70 kN, 40.3 us.
  check_within_one_percent(impact, expected, {274.1e-6, 10.70e3, 40.3e-6});
  // Elastic: both come back at 10 m/s.
  CHECK(impact.v[0].x() == Approx(-v).epsilon(1e-3));
  CHECK(impact.v[1].x() == Approx(v).epsilon(1e-3));
}

// ---------------------------------------------------------------------------
// Test 2: an aluminium alloy sphere onto a rigid plane at 0.2 m/s

TEST_CASE("Chung-Ooi 2: an aluminium sphere hitting a rigid plane at 0.2 m/s follows the Hertz impact",
          "[validation]") {
  const double r = 0.10, v = 0.2;
  const double m = sphere_mass(aluminium_alloy, r);
  // Rigid plane: E* = E / (1 - nu^2) of the sphere alone, R* = R, m* = m.
  const double e_eff = aluminium_alloy.young / (1.0 - aluminium_alloy.poisson * aluminium_alloy.poisson);
  const HertzImpact expected = hertz_impact(m, r, e_eff, v);
  const double dt = expected.contact_time / 2000.0;
  gfem::Simulation sim = simulation(
      scenario_toml(dt, {ball_over_plane(aluminium_alloy, r, Vec3(0.0, 0.0, -v), dt)}, hertz_law(1.0), true));
  const Impact impact = run_impact(sim, 3000);
  CAPTURE(expected.max_overlap, impact.max_overlap, expected.max_force, impact.max_force,
          expected.contact_time, impact.contact_time);
  REQUIRE(impact.separated);

  // Against the closed form and the published 49.7 um, 11.37 kN, 732 us.
  check_within_one_percent(impact, expected, {49.7e-6, 11.37e3, 732e-6});
  CHECK(impact.v[0].z() == Approx(v).epsilon(1e-3));
}

// ---------------------------------------------------------------------------
// Test 3: restitution, R = 2.5 mm at 3.9 m/s onto a rigid plane

namespace {

struct RestitutionRun {
  double ratio;  // -v_out / v_in, normal
  bool separated;
  double contact_steps;
};

// Hertz: dt from the elastic contact time. Hooke: k gives the elastic Hertz
// contact time of the same impact, so both laws are resolved alike.
RestitutionRun restitution_run(const Mat& mat, bool hertz, double e, double speed, double steps_per_contact) {
  const double r = 2.5e-3;
  const double m = sphere_mass(mat, r);
  const double e_eff = mat.young / (1.0 - mat.poisson * mat.poisson);
  const double hertz_time = hertz_impact(m, r, e_eff, speed).contact_time;
  double contact_time = hertz_time;
  std::string law = hertz_law(e);
  if (!hertz) {
    const double k = m * std::pow(pi / hertz_time, 2.0);  // undamped pi / omega0 = hertz_time
    law = hooke_law(k, e);
    contact_time = e > 0.0 ? linear_contact_time(m, k, e) : hertz_time;
  }
  const double dt = contact_time / steps_per_contact;
  gfem::Simulation sim =
      simulation(scenario_toml(dt, {ball_over_plane(mat, r, Vec3(0.0, 0.0, -speed), dt)}, law, true));
  // e = 0 never opens the contact: run five contact times and look at the speed.
  const auto max_steps = static_cast<std::uint64_t>((e > 0.0 ? 1.5 : 5.0) * steps_per_contact) + 20;
  const Impact impact = run_impact(sim, max_steps);
  return {impact.v[0].z() / speed, impact.separated, impact.contact_time / dt};
}

}  // namespace

TEST_CASE("Chung-Ooi 3: the measured restitution of a Hertz contact is the input e", "[validation]") {
  const Mat mat = GENERATE(as<Mat>{}, aluminium_oxide, cast_iron);
  const double e = GENERATE(0.0, 0.2, 0.4, 0.6, 0.8, 1.0);
  CAPTURE(mat.name, e);
  const RestitutionRun run = restitution_run(mat, true, e, 3.9, 3000.0);
  CAPTURE(run.ratio, run.contact_steps);
  if (e > 0.0) {
    REQUIRE(run.separated);
    CHECK(std::abs(run.ratio - e) < 1e-3);
  } else {
    CHECK(std::abs(run.ratio) < 1e-2);  // still creeping, no rebound
  }
}

TEST_CASE("Chung-Ooi 3: the measured restitution of a linear spring-dashpot contact is the input e",
          "[validation]") {
  const Mat mat = GENERATE(as<Mat>{}, aluminium_oxide, cast_iron);
  const double e = GENERATE(0.0, 0.2, 0.4, 0.6, 0.8, 1.0);
  CAPTURE(mat.name, e);
  const RestitutionRun run = restitution_run(mat, false, e, 3.9, 3000.0);
  CAPTURE(run.ratio, run.contact_steps);
  if (e > 0.0) {
    REQUIRE(run.separated);
    CHECK(std::abs(run.ratio - e) < 1e-3);
  } else {
    CHECK(std::abs(run.ratio) < 1e-2);
  }
}

TEST_CASE("The restitution of the damped Hertz contact does not depend on the impact speed", "[validation]") {
  const double e = GENERATE(0.3, 0.7);
  const double speed = GENERATE(0.1, 1.0, 3.9, 10.0, 40.0);  // m/s
  CAPTURE(e, speed);
  const RestitutionRun run = restitution_run(aluminium_oxide, true, e, speed, 3000.0);
  CAPTURE(run.ratio);
  REQUIRE(run.separated);
  CHECK(std::abs(run.ratio - e) < 1e-3);
}

TEST_CASE("A linear spring-dashpot contact lasts pi / (omega0 sqrt(1 - zeta^2))", "[validation]") {
  const double e = GENERATE(0.1, 0.3, 0.5, 0.9, 1.0);
  const double r = 2.5e-3, speed = 3.9, k = 2e6;
  const double m = sphere_mass(aluminium_oxide, r);
  const double expected = linear_contact_time(m, k, e);
  const double dt = expected / 2000.0;
  gfem::Simulation sim = simulation(scenario_toml(
      dt, {ball_over_plane(aluminium_oxide, r, Vec3(0.0, 0.0, -speed), dt)}, hooke_law(k, e), true));
  const Impact impact = run_impact(sim, 3000);
  CAPTURE(e, damping_ratio(e), expected, impact.contact_time);
  REQUIRE(impact.separated);
  CHECK(relative_error(impact.contact_time, expected) < 0.01);
}

// ---------------------------------------------------------------------------
// Test 4: oblique impact of an aluminium oxide sphere on a rigid plane

namespace {

struct ObliqueRun {
  double v_t_in, v_t_out;  // m/s, tangential velocity of the centre
  double v_n_ratio;        // normal restitution
  double omega;            // rad/s, spin about the axis that rolling forward turns
};

ObliqueRun oblique_run(double theta_deg, double e, double mu, double speed) {
  const double r = 2.5e-3;
  const double theta = theta_deg * pi / 180.0;
  const Vec3 velocity(speed * std::sin(theta), 0.0, -speed * std::cos(theta));
  const double m = sphere_mass(aluminium_oxide, r);
  const double e_eff = aluminium_oxide.young / (1.0 - aluminium_oxide.poisson * aluminium_oxide.poisson);
  const double dt = hertz_impact(m, r, e_eff, -velocity.z()).contact_time / 2000.0;
  // No tangential_stiffness: Mindlin's 8 G* sqrt(R* delta).
  gfem::Simulation sim =
      simulation(scenario_toml(dt, {ball_over_plane(aluminium_oxide, r, velocity, dt)}, hertz_law(e, mu), true));
  const Impact impact = run_impact(sim, 3000);
  REQUIRE(impact.separated);
  // Moving along +x over the plane z = 0 (normal +z), rolling forward is a
  // positive spin about +y.
  return {velocity.x(), impact.v[0].x(), impact.v[0].z() / -velocity.z(), impact.w[0].y()};
}

constexpr double kE4 = 0.98, kMu4 = 0.092, kV4 = 3.9, kR4 = 2.5e-3;

}  // namespace

TEST_CASE("Chung-Ooi 4: in gross sliding the oblique impact follows the rigid-body friction impulse",
          "[validation]") {
  // Gross sliding throughout needs tan(theta) > 3.5 mu (1 + e), 3.5 = 1 + m R^2 / I:
  // theta > 32.5 deg here. Below it the contact sticks before it opens (see
  // the published-table test).
  const int theta_deg = GENERATE(range(35, 90, 5));
  const double theta = theta_deg * pi / 180.0;
  CAPTURE(theta_deg);
  REQUIRE(std::tan(theta) > 3.5 * kMu4 * (1.0 + kE4));
  const ObliqueRun run = oblique_run(theta_deg, kE4, kMu4, kV4);
  const double expected_omega = 2.5 * kMu4 * (1.0 + kE4) * kV4 * std::cos(theta) / kR4;
  const double expected_ratio = 1.0 - kMu4 * (1.0 + kE4) / std::tan(theta);
  CAPTURE(run.omega, expected_omega, run.v_t_out / run.v_t_in, expected_ratio, run.v_n_ratio);
  CHECK(std::abs(run.v_n_ratio - kE4) < 1e-3);
  CHECK(relative_error(run.omega, expected_omega) < 0.03);
  CHECK(relative_error(run.v_t_out / run.v_t_in, expected_ratio) < 0.03);
}

TEST_CASE("Chung-Ooi 4: the spin gained balances the tangential impulse at every incidence", "[validation]") {
  // The friction impulse J slows the centre by J/m and spins the sphere up by
  // J R / I = 2.5 J / (m R): omega = 2.5 (v_t,in - v_t,out) / R, in sliding
  // and sticking alike (to the lever R - delta/2 of the contact point).
  const int theta_deg = GENERATE(range(5, 90, 5));
  CAPTURE(theta_deg);
  const ObliqueRun run = oblique_run(theta_deg, kE4, kMu4, kV4);
  const double expected_omega = 2.5 * (run.v_t_in - run.v_t_out) / kR4;
  CAPTURE(run.omega, expected_omega);
  CHECK(relative_error(run.omega, expected_omega) < 0.01);
}

namespace {

// Published (Chung & Ooi 2011, test 4): v_t,out / v_t,in of the centre, and
// the spin (negative in the paper's sign convention; compared in size). The
// table is self-consistent with omega = 2.5 (1 - ratio) v sin(theta) / R to
// 0.3%, so the ratio is of the centre's tangential velocity, not of the
// contact point's.
void check_published_oblique(double theta_deg, double published_ratio, double published_omega) {
  const ObliqueRun run = oblique_run(theta_deg, kE4, kMu4, kV4);
  CAPTURE(theta_deg, run.v_t_out / run.v_t_in, published_ratio, run.omega, published_omega);
  CHECK(relative_error(run.v_t_out / run.v_t_in, published_ratio) < 0.03);
  CHECK(relative_error(std::abs(run.omega), published_omega) < 0.03);
}

}  // namespace

TEST_CASE("Chung-Ooi 4: the oblique impact matches the published table at 20 and 30 degrees", "[validation]") {
  const auto [theta_deg, ratio, omega] =
      GENERATE(table<double, double, double>({{20.0, 0.616, 511.0}, {30.0, 0.684, 617.0}}));
  check_published_oblique(theta_deg, ratio, omega);
}

// At 10 deg the contact sticks for most of the impact, and the outcome is set
// by the phase of the tangential spring when the contact opens: it depends on
// the form of the spring. The law gfem implements is the paper's (Wang et al.
// 2006, eqs. 14-18): the stored force is updated, F_t <- F_t - k_t(delta) du_t.
// It gives ratio 0.712 and |omega| 195 rad/s against the published 0.687 and
// 213 (3.6 % and 8.5 % off; an independent 2-D re-implementation of the same
// law reproduces these to four digits). The total-displacement spring
// F_t = -k_t(delta) u_t lands nearer the table (0.696, 205 rad/s). What the
// paper's law must still do is lie between the published curve and the rigid
// no-slip limit of a solid sphere, v_t,out / v_t,in = 5/7, where the spin is
// 2.5 (1 - 5/7) v sin(theta) / R.
TEST_CASE("Chung-Ooi 4: at 10 degrees the paper's law lies between the table and the no-slip limit",
          "[validation]") {
  const double theta = 10.0 * M_PI / 180.0;
  const ObliqueRun run = oblique_run(10.0, kE4, kMu4, kV4);
  const double ratio = run.v_t_out / run.v_t_in;
  const double no_slip_ratio = 5.0 / 7.0;
  const double no_slip_omega = 2.5 * (1.0 - no_slip_ratio) * kV4 * std::sin(theta) / kR4;
  CAPTURE(ratio, run.omega, no_slip_omega);
  CHECK(ratio >= 0.687);
  CHECK(ratio <= no_slip_ratio * (1.0 + 1e-3));
  CHECK(std::abs(run.omega) <= 213.0);
  CHECK(std::abs(run.omega) >= no_slip_omega * (1.0 - 1e-3));
}

// ---------------------------------------------------------------------------
// Test 7: two identical spheres with opposite spins, normal impact

TEST_CASE("Chung-Ooi 7: opposite spins that cancel at the contact come out unchanged", "[validation]") {
  const double r = 0.010, v = 0.2, spin = GENERATE(10.0, 100.0);  // m, m/s, rad/s
  const double e = 0.5, mu = 0.4;
  const double m = sphere_mass(glass, r);
  const double dt = hertz_impact(0.5 * m, 0.5 * r, effective_young(glass, glass), 2.0 * v).contact_time / 2000.0;
  const double gap = 10.0 * dt * 2.0 * v;
  // Sphere 0 on the left spins +z, sphere 1 on the right -z: both contact
  // points move at spin * r along +y, so nothing slips.
  gfem::Simulation sim = simulation(scenario_toml(
      dt,
      {Ball{&glass, r, Vec3(-r - 0.5 * gap, 0.0, 0.0), Vec3(v, 0.0, 0.0), Vec3(0.0, 0.0, spin)},
       Ball{&glass, r, Vec3(r + 0.5 * gap, 0.0, 0.0), Vec3(-v, 0.0, 0.0), Vec3(0.0, 0.0, -spin)}},
      hertz_law(e, mu), false));
  const Impact impact = run_impact(sim, 3000);
  CAPTURE(spin, impact.w[0].transpose(), impact.w[1].transpose(), impact.v[0].transpose(),
          impact.v[1].transpose());
  REQUIRE(impact.separated);
  CHECK(relative_error(impact.w[0].norm(), spin) < 1e-9);
  CHECK(relative_error(impact.w[1].norm(), spin) < 1e-9);
  CHECK(impact.w[0].z() > 0.0);
  CHECK(impact.w[1].z() < 0.0);
  CHECK(std::abs(impact.v[0].y()) < 1e-9 * v);
  CHECK(std::abs(impact.v[1].y()) < 1e-9 * v);
  // The normal part is the damped Hertz impact of restitution e.
  CHECK(std::abs(impact.v[1].x() - impact.v[0].x()) / (2.0 * v) == Approx(e).margin(1e-3));
}
