// JKR adhesion (cohesion = "jkr", solver/contact/jkr.hpp) against the closed
// forms of Johnson, Kendall & Roberts (1971), derived here. With w the work
// of adhesion, E* and R* as for Hertz and a the contact radius:
//   delta(a) = a^2 / R* - sqrt(2 pi w a / E*),  F(a) = 4 E* a^3 / (3 R*) - sqrt(8 pi w E* a^3).
// dF/da = 0 at a^3 = 9 pi w R*^2 / (8 E*), where F = -3/2 pi w R* (the
// pull-off force of a force-controlled pull); d(delta)/da = 0 at
// a_c^3 = pi w R*^2 / (8 E*), where the displacement-controlled contact
// breaks: delta_c = -3 a_c^2 / R*, F = -5/6 pi w R*. F = 0 at
// a0^3 = 9 pi w R*^2 / (2 E*), delta0 = a0^2 / (3 R*): a sphere at rest on a
// wall, without gravity, sits there.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include <unistd.h>

#include "solver/contact/contact_forces.hpp"
#include "solver/contact/contact_law.hpp"
#include "solver/contact/jkr.hpp"
#include "solver/state_hash.hpp"
#include "support/input.hpp"
#include "support/scenarios.hpp"
#include "tasks/checkpoint.hpp"
#include "tasks/thread_limit.hpp"

using namespace gfem::test::input;

namespace {

constexpr double pi = std::numbers::pi;
// A soft adhesive solid (a rubber of 10 MPa), spheres of 1 mm: a_c / R about 1 %.
constexpr double kYoung = 1e7, kPoisson = 0.3, kDensity = 1000.0, kWork = 0.1;  // Pa, -, kg/m3, J/m2
constexpr double kRadius = 1e-3;                                                 // m

// E* of two bodies of the material: 1 / E* = 2 (1 - nu^2) / E.
double effective_young() { return kYoung / (2.0 * (1.0 - kPoisson * kPoisson)); }

double overlap_at(const gfem::JkrParameters& p, double a) {
  return a * a / p.r_eff - std::sqrt(2.0 * pi * p.work_of_adhesion * a / p.effective_young);
}
double force_at(const gfem::JkrParameters& p, double a) {
  return 4.0 * p.effective_young * a * a * a / (3.0 * p.r_eff) -
         std::sqrt(8.0 * pi * p.work_of_adhesion * p.effective_young * a * a * a);
}

// Two spheres (or one on a floor) of the soft material with JKR, at rest,
// no gravity; `extra` goes into the [[interaction]].
std::string jkr_toml(double dt, double end_time, const std::string& bodies, const std::string& extra = "") {
  return fmt::format(R"([run]
dt = {}
end_time = {}
gravity = [0.0, 0.0, 0.0]
initial_overlap_tolerance = 0.01

[[material]]
name = "rubber"
young = {}
poisson = {}
density = {}

[[interaction]]
materials = ["rubber", "rubber"]
normal = "hertz"
restitution = 0.3
cohesion = "jkr"
work_of_adhesion = {}
{}
{})",
                     dt, end_time, kYoung, kPoisson, kDensity, kWork, extra, bodies);
}

std::string sphere_at(double x, double z, double vx = 0.0) {
  return fmt::format("[[sphere]]\nmaterial = \"rubber\"\nradius = {}\nposition = [{:.17g}, 0.0, {:.17g}]\n"
                     "velocity = [{:.17g}, 0.0, 0.0]\n\n",
                     kRadius, x, z, vx);
}

const std::string kFloor = "[[plane]]\nmaterial = \"rubber\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n";

// Two spheres side by side along x whose pair the contact kernel sees at
// prescribed overlaps, at rest (no dashpot force): the pair list comes from
// one real step with the spheres a little apart.
struct PrescribedPair {
  gfem::Simulation sim;
  gfem::PairList pairs;

  PrescribedPair()
      : sim(gfem::test::simulation_from(
            gfem::test::scenario_from(jkr_toml(1e-6, 1.0, sphere_at(0.0, 0.0) + sphere_at(2.0 * kRadius + 1e-5, 0.0))))) {
    sim.step();
    pairs = sim.contacts().sphere_pairs;
    REQUIRE(pairs.size() == 1);
  }
  // The normal force at `overlap` (m; > 0 pushes apart), and whether the pair touches.
  std::pair<double, bool> at(double overlap) {
    gfem::Model& m = sim.model();
    m.nodes.position[m.spheres.node[1]] = gfem::Vec3(2.0 * kRadius - overlap, 0.0, 0.0);
    gfem::compute_sphere_contacts(m, pairs, 1e-6, 0, 1);
    return {-pairs.record[0].force.x(), pairs.engaged[0] != 0};
  }
};

gfem::JkrParameters pair_parameters() { return {kWork, effective_young(), 0.5 * kRadius}; }

}  // namespace

TEST_CASE("jkr: the force at an overlap is F(a) of the contact radius a with delta(a) = delta", "[contact][cohesion]") {
  const gfem::JkrParameters p = pair_parameters();
  const double a_c = std::cbrt(pi * kWork * p.r_eff * p.r_eff / (8.0 * p.effective_young));
  const double ratio = GENERATE(1.0001, 1.01, 1.3, 2.0, 4.0, 10.0, 40.0);  // a / a_c
  const double a = ratio * a_c;
  const double delta = overlap_at(p, a);
  const gfem::JkrState s = gfem::jkr_state(p, delta);
  CAPTURE(ratio, a, delta, s.contact_radius, s.force, force_at(p, a));
  CHECK(s.contact_radius == Approx(a).epsilon(ratio < 1.001 ? 1e-6 : 1e-11));
  CHECK(s.force == Approx(force_at(p, a)).epsilon(ratio < 1.001 ? 1e-6 : 1e-10));
  // dF/d(delta) by the chain rule on the closed forms.
  const double h = 1e-7 * a;
  const double slope = (force_at(p, a + h) - force_at(p, a - h)) / (overlap_at(p, a + h) - overlap_at(p, a - h));
  if (ratio > 1.001) CHECK(s.stiffness == Approx(slope).epsilon(1e-5));
  CHECK(gfem::jkr_critical_radius(p) == Approx(a_c).epsilon(1e-14));
  CHECK(gfem::jkr_separation_overlap(p) == Approx(overlap_at(p, a_c)).epsilon(1e-12));
}

TEST_CASE("jkr: the energy is the work of F from first touch, zero at delta = 0", "[contact][cohesion][energy]") {
  const gfem::JkrParameters p = pair_parameters();
  CHECK(std::abs(gfem::jkr_state(p, 0.0).energy) < 1e-12 * gfem::jkr_pull_off_force(p) * -gfem::jkr_separation_overlap(p));
  // Trapezoids of F over a fine walk of delta from 0 to delta_end.
  const double delta_end = GENERATE(-0.9, 0.5, 3.0);  // in units of |delta_c|
  const double end = delta_end * -gfem::jkr_separation_overlap(p);
  const int n = 20000;
  double work = 0.0;
  for (int k = 0; k < n; ++k) {
    const double d0 = end * k / n, d1 = end * (k + 1) / n;
    work += 0.5 * (gfem::jkr_state(p, d0).force + gfem::jkr_state(p, d1).force) * (d1 - d0);
  }
  CAPTURE(delta_end, work);
  CHECK(gfem::jkr_state(p, end).energy == Approx(work).epsilon(1e-5));
}

TEST_CASE("jkr: pulled apart slowly, two spheres hold 3/2 pi w R* and let go at delta_c with 5/6 pi w R*",
          "[contact][cohesion]") {
  PrescribedPair pair;
  const gfem::JkrParameters p = pair_parameters();
  const double a_c = std::cbrt(pi * kWork * p.r_eff * p.r_eff / (8.0 * p.effective_young));
  const double delta_c = -3.0 * a_c * a_c / p.r_eff;
  const double step = -delta_c * 5e-6;  // m, the displacement increment
  // Pressed to |delta_c|, then pulled apart until the contact breaks.
  double overlap = 0.0, most_tensile = 0.0, last_touching = 0.0, force_at_break = 0.0;
  REQUIRE(pair.at(-delta_c).second);
  bool broke = false;
  for (overlap = -delta_c; overlap > 2.0 * delta_c; overlap -= step) {
    const auto [force, touching] = pair.at(overlap);
    if (!touching) {
      broke = true;
      break;
    }
    most_tensile = std::min(most_tensile, force);
    last_touching = overlap;
    force_at_break = force;
  }
  REQUIRE(broke);
  const double pull_off = 1.5 * pi * kWork * p.r_eff;
  const double break_force = 5.0 / 6.0 * pi * kWork * p.r_eff;
  const double pull_off_error = -most_tensile / pull_off - 1.0, break_error = -force_at_break / break_force - 1.0;
  CAPTURE(most_tensile, pull_off, pull_off_error, last_touching, delta_c, force_at_break, break_error);
  CHECK(-most_tensile == Approx(pull_off).epsilon(0.01));
  CHECK(last_touching >= delta_c);
  CHECK(last_touching - delta_c <= step);
  CHECK(-force_at_break == Approx(break_force).epsilon(0.01));
  CHECK(pair.at(last_touching).first == 0.0);  // broken: forgotten, it needs to touch again
}

TEST_CASE("jkr: approaching spheres feel nothing at negative overlap, receding ones are pulled", "[contact][cohesion]") {
  PrescribedPair pair;
  const gfem::JkrParameters p = pair_parameters();
  const double half_way = 0.5 * gfem::jkr_separation_overlap(p);  // m, < 0
  for (int k = 10; k >= 1; --k) {  // approaching: from 2 half_way to half_way / 5
    const auto [force, touching] = pair.at(k * 0.2 * half_way);
    CAPTURE(k, force);
    CHECK(force == 0.0);
    CHECK_FALSE(touching);
  }
  REQUIRE(pair.at(1e-9).second);  // first touch
  const auto [receding, touching] = pair.at(half_way);
  const double expected = gfem::jkr_state(p, half_way).force;
  CAPTURE(receding, expected);
  CHECK(touching);
  CHECK(expected < 0.0);
  CHECK(receding == Approx(expected).epsilon(1e-12));
}

TEST_CASE("jkr: a sphere set on a floor without gravity comes to rest at delta0 = a0^2 / (3 R)", "[contact][cohesion]") {
  const double e_star = effective_young();
  const double a0 = std::cbrt(9.0 * pi * kWork * kRadius * kRadius / (2.0 * e_star));
  const double delta0 = a0 * a0 / kRadius - std::sqrt(2.0 * pi * kWork * a0 / e_star);
  REQUIRE(delta0 == Approx(a0 * a0 / (3.0 * kRadius)).epsilon(1e-12));
  // Set down at half that overlap, at rest: pulled in, it rings down (e = 0.3).
  gfem::Simulation sim = gfem::test::simulation_from(
      gfem::test::scenario_from(jkr_toml(1e-5, 1.0, sphere_at(0.0, kRadius - 0.5 * delta0) + kFloor)));
  for (int n = 0; n < 3000; ++n) sim.step();
  const gfem::Model& m = sim.model();
  const double overlap = kRadius - m.nodes.position[m.spheres.node[0]].z();
  const double speed = m.nodes.velocity[m.spheres.node[0]].norm();
  CAPTURE(overlap, delta0, speed);
  CHECK(overlap == Approx(delta0).epsilon(1e-6));
  CHECK(sim.touching_contacts() == 1);
}

TEST_CASE("jkr: bad jkr keys are refused at the key", "[contact][cohesion][input]") {
  const std::string good = jkr_toml(1e-6, 1e-5, sphere_at(0.0, 0.0));
  (void)accepted(good);
  const std::string missing = with(good, "work_of_adhesion = 0.1\n", "");
  require_refused(missing, spot_of(missing, "cohesion = \"jkr\"", "\"jkr\""), {"needs work_of_adhesion", "J/m2"});
  const std::string hooke = with(good, "normal = \"hertz\"", "normal = \"hooke\"\nstiffness = 1e5");
  require_refused(hooke, spot_of(hooke, "cohesion = \"jkr\"", "\"jkr\""), {"normal = \"hertz\"", "hooke"});
  const std::string negative = with(good, "work_of_adhesion = 0.1", "work_of_adhesion = -0.1");
  require_refused(negative, spot_of(negative, "work_of_adhesion = -0.1", "-0.1"), {"work_of_adhesion"});
  const std::string orphan = with(good, "cohesion = \"jkr\"\n", "");
  require_refused(orphan, spot_of(orphan, "work_of_adhesion = 0.1", "0.1"), {"name the model"});
  const std::string clipped = with(good, "work_of_adhesion = 0.1", "work_of_adhesion = 0.1\nclip_attraction = true");
  require_refused(clipped, spot_of(clipped, "clip_attraction = true", "true"), {"pull"});
}

TEST_CASE("jkr: a skin shorter than |delta_c| is refused at the interaction", "[contact][cohesion][input]") {
  // |delta_c| at R* = R of a sphere on the floor.
  const double reach = -gfem::jkr_separation_overlap({kWork, effective_young(), kRadius});
  const std::string toml = with(jkr_toml(1e-6, 1e-5, sphere_at(0.0, 2.0 * kRadius) + kFloor),
                                "gravity = [0.0, 0.0, 0.0]", fmt::format("gravity = [0.0, 0.0, 0.0]\nskin = {:.6g}", 0.5 * reach));
  require_refused(toml, spot_of(toml, "cohesion = \"jkr\"", "\"jkr\""), {"skin", "delta_c"});
}

TEST_CASE("jkr: a run resumed with contacts held in tension ends in the same bits", "[contact][cohesion][checkpoint]") {
  // Two spheres touching, thrown apart at 2 cm/s each: the contact
  // stretches into negative overlap and holds there for some steps.
  const std::string toml = jkr_toml(1e-6, 1.0, sphere_at(0.0, 0.0, -0.02) + sphere_at(2.0 * kRadius - 1e-7, 0.0, 0.02));
  const gfem::Scenario scenario = gfem::test::scenario_from(toml);
  // Find a step where the pair touches at negative overlap.
  gfem::Simulation probe = gfem::test::simulation_from(scenario);
  std::uint64_t restart_step = 0;
  for (std::uint64_t n = 1; n < 20000 && restart_step == 0; ++n) {
    probe.step();
    const gfem::Model& m = probe.model();
    const double overlap = 2.0 * kRadius - (m.nodes.position[m.spheres.node[1]] - m.nodes.position[m.spheres.node[0]]).norm();
    if (overlap < 0.0 && probe.touching_contacts() == 1) restart_step = n;
  }
  REQUIRE(restart_step > 0);
  const std::uint64_t last_step = restart_step + 3000;
  gfem::Simulation whole = gfem::test::simulation_from(scenario);
  while (whole.steps() < last_step) whole.step();
  gfem::Simulation first_part = gfem::test::simulation_from(scenario);
  while (first_part.steps() < restart_step) first_part.step();
  REQUIRE(first_part.touching_contacts() == 1);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / fmt::format("gfem_test_jkr_{}.gfem", ::getpid());
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = scenario.source_crc;
  gfem::write_checkpoint(file, first_part, identity, {});
  gfem::Simulation resumed = gfem::test::simulation_from(scenario);
  gfem::restore(resumed, gfem::read_checkpoint(file, identity, scenario.model));
  std::filesystem::remove(file);
  while (resumed.steps() < last_step) resumed.step();
  CAPTURE(restart_step);
  CHECK(fmt::format("{:016x}", gfem::state_hash(resumed.model().nodes)) ==
        fmt::format("{:016x}", gfem::state_hash(whole.model().nodes)));
}

TEST_CASE("jkr: a facet wall of a jkr pair's material is refused at the interaction", "[contact][cohesion][input]") {
  const std::string plate = R"(
[[shell_mesh]]
name = "floor"
shape = "plate"
facets = "triangles"
rigid = true
material = "rubber"
thickness = 0.001
corner = [-0.01, -0.01, 0.0]
edge_a = [0.02, 0.0, 0.0]
edge_b = [0.0, 0.02, 0.0]
)";
  const std::string toml = jkr_toml(1e-6, 1e-5, sphere_at(0.0, 2.0 * kRadius) + plate);
  require_refused(toml, spot_of(toml, "cohesion = \"jkr\"", "\"jkr\""), {"facet walls", "rubber", "sjkr"});
}

TEST_CASE("jkr: gfem check's step is 2 sqrt(m* / (2 E* a)) at the deepest contact of a bounce from rest",
          "[contact][cohesion][check]") {
  // Two spheres set touching at rest, undamped (e = 1): adhesion pulls them
  // in, and they ring between first touch and the deepest overlap, where
  // the energy the check solves for (zero: they start at rest) is met. The
  // run's deepest overlap gives a by the law, the check's step 2 E* a.
  const gfem::JkrParameters p = pair_parameters();
  const double start = -1e-4 * gfem::jkr_separation_overlap(p);  // m, barely touching
  const std::string toml = with(jkr_toml(2e-7, 1.0, sphere_at(0.0, 0.0) + sphere_at(2.0 * kRadius - start, 0.0)),
                                "restitution = 0.3", "restitution = 1.0");
  const gfem::Scenario scenario = gfem::test::scenario_from(toml);
  gfem::Simulation sim = gfem::test::simulation_from(scenario);
  double deepest = 0.0;
  for (int n = 0; n < 4000; ++n) {
    sim.step();
    const gfem::Model& m = sim.model();
    deepest = std::max(deepest, 2.0 * kRadius - (m.nodes.position[m.spheres.node[1]] - m.nodes.position[m.spheres.node[0]]).norm());
  }
  const double a = gfem::jkr_state(p, deepest).contact_radius;
  const double m_eff = 0.5 * kDensity * 4.0 / 3.0 * pi * kRadius * kRadius * kRadius;
  const double expected = 2.0 * std::sqrt(m_eff / (2.0 * p.effective_young * a));
  CAPTURE(deepest, a, expected, scenario.time_step.critical_contact_step);
  CHECK(deepest > gfem::jkr_rest_radius(p) * gfem::jkr_rest_radius(p) / (3.0 * p.r_eff));  // beyond the rest overlap
  CHECK(scenario.time_step.critical_contact_step == Approx(expected).epsilon(1e-3));
}

TEST_CASE("jkr: an undamped bounce on a floor keeps its energy in contact and loses V(delta_c) at the break",
          "[contact][cohesion][energy]") {
  // With e = 1 the force is conservative on the branch; a snap-in keeps the
  // energy (the potential is continuous at delta = 0) and the break at
  // delta_c drops V(delta_c) = int_0^delta_c F d(delta), by Simpson's rule
  // over a from a1 (first touch, delta(a1) = 0) to a_c on the closed forms:
  // 1/2 m v_out^2 = 1/2 m v_in^2 - V(delta_c).
  const gfem::JkrParameters p{kWork, effective_young(), kRadius};
  const double a1 = std::cbrt(2.0 * pi * kWork * kRadius * kRadius / p.effective_young);
  const double a_c = std::cbrt(pi * kWork * kRadius * kRadius / (8.0 * p.effective_young));
  REQUIRE(std::abs(overlap_at(p, a1)) < 1e-12 * kRadius);
  const auto work_rate = [&](double a) {  // F d(delta)/da
    const double h = 1e-6 * a;
    return force_at(p, a) * (overlap_at(p, a + h) - overlap_at(p, a - h)) / (2.0 * h);
  };
  const int n = 2000;  // even
  double held = work_rate(a1) + work_rate(a_c);
  for (int k = 1; k < n; ++k) held += (k % 2 ? 4.0 : 2.0) * work_rate(a1 + (a_c - a1) * k / n);
  held *= (a_c - a1) / (3.0 * n);  // J, V(delta_c) > 0
  const double mass = kDensity * 4.0 / 3.0 * pi * kRadius * kRadius * kRadius;
  const double v_in = 0.05;  // m/s: 1/2 m v^2 about 10 V(delta_c)
  const std::string toml = with(jkr_toml(1e-7, 1.0, fmt::format("[[sphere]]\nmaterial = \"rubber\"\nradius = {}\n"
                                                                "position = [0.0, 0.0, {:.17g}]\nvelocity = [0.0, 0.0, {}]\n\n",
                                                                kRadius, kRadius + 1e-7, -v_in) + kFloor),
                                "restitution = 0.3", "restitution = 1.0");
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  // While it touches, kinetic and contact energy keep their sum.
  const double energy_in = 0.5 * mass * v_in * v_in;
  double drift = 0.0;  // J, the largest |total - energy_in| in contact
  bool touched = false;
  gfem::SynchronisedState state;
  for (int step = 0; step < 40000 && !(touched && sim.touching_contacts() == 0); ++step) {
    sim.step();
    if (sim.touching_contacts() == 0) continue;
    touched = true;
    sim.synchronised(state);
    drift = std::max(drift, std::abs(sim.energies(state).total() - energy_in));
  }
  REQUIRE(touched);
  const double drift_of_held = drift / held;
  CAPTURE(drift, drift_of_held);
  CHECK(drift < 0.01 * held);
  REQUIRE(sim.touching_contacts() == 0);
  const gfem::Vec3 v = sim.model().nodes.velocity[sim.model().spheres.node[0]];
  const double expected = std::sqrt(v_in * v_in - 2.0 * held / mass);
  CAPTURE(held, energy_in, v.z(), expected);
  CHECK(v.z() == Approx(expected).epsilon(1e-3));
  CHECK(v.z() < v_in * (1.0 - 0.01));  // the loss is seen: about 5 % of the speed
}

TEST_CASE("jkr: Mindlin's k_t is 8 G* a at the JKR contact radius, not at Hertz's sqrt(R* delta)", "[contact][cohesion]") {
  gfem::ContactLaw given(gfem::NormalModel::hertz);
  given.friction = 0.5;
  given.cohesion = {gfem::CohesionModel::jkr, 0.0, kWork};
  const gfem::Material rubber{"rubber", kYoung, kPoisson, kDensity};
  const gfem::ContactLaw law = gfem::make_contact_law(given, rubber, rubber);
  // 1 / G* = 2 (2 - nu) / G, G = E / (2 (1 + nu)).
  const double g_star = kYoung / (2.0 * (1.0 + kPoisson)) / (2.0 * (2.0 - kPoisson));
  const gfem::JkrParameters p = pair_parameters();
  const double ratio = GENERATE(1.5, 4.0, 20.0);  // a / a_c
  const double a = ratio * gfem::jkr_critical_radius(p);
  CAPTURE(ratio, a);
  CHECK(gfem::tangential_stiffness(law, p.r_eff, overlap_at(p, a)) == Approx(8.0 * g_star * a).epsilon(1e-10));
}

TEST_CASE("jkr: sticky grains poured into a box end in the same bits on 1 and 2 threads",
          "[contact][cohesion][determinism]") {
  // The frictional grains of the checkpoint tests with JKR (w = 1 J/m2):
  // contacts snap in, stretch into tension and break in every step.
  const std::string toml =
      with(gfem::test::frictional_grains_toml("0.02", "[0.06, 0.06, 0.08]"), "friction = 0.4\n",
           "friction = 0.4\ncohesion = \"jkr\"\nwork_of_adhesion = 1.0\n") +
      gfem::test::open_box_toml("grain", gfem::Vec3::Zero(), gfem::Vec3(0.06, 0.06, 0.2));
  const gfem::Scenario scenario = gfem::test::scenario_from(toml);
  std::uint64_t hashes[2];
  std::uint64_t in_tension = 0;  // pair-steps engaged at negative overlap, on one thread
  for (const int threads : {1, 2}) {
    const gfem::ThreadLimit limit(threads);
    gfem::Simulation sim = gfem::test::simulation_from(scenario);
    while (sim.steps() < 1000) {
      sim.step();
      if (threads != 1) continue;
      const gfem::Model& m = sim.model();
      const gfem::PairList& pairs = sim.contacts().sphere_pairs;
      for (std::size_t q = 0; q < pairs.size(); ++q) {
        if (!pairs.engaged[q]) continue;
        const std::uint32_t i = pairs.first[q], j = pairs.second[q];
        const double gap = (m.nodes.position[m.spheres.node[j]] - m.nodes.position[m.spheres.node[i]]).norm() -
                           m.spheres.radius[i] - m.spheres.radius[j];
        in_tension += gap > 0.0;
      }
    }
    hashes[threads - 1] = gfem::state_hash(sim.model().nodes);
  }
  CAPTURE(in_tension);
  REQUIRE(in_tension > 100);
  CHECK(fmt::format("{:016x}", hashes[0]) == fmt::format("{:016x}", hashes[1]));
}
