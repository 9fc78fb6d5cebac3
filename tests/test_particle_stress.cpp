// The one-node element's stress (solver/elements/particle_stress.hpp): the Love-Weber
// tensor and the cross-section stress of Wang et al. (2006), eq. 22, against
// closed forms for spheres held at rest, their internal consistency over
// whole packings, their bits on 1 and 2 threads, and particles.csv.
// Expected values are derived here from the loads, never copied from output.
#include <fmt/format.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "solver/elements/particle_stress.hpp"
#include "support/scenario_texts.hpp"
#include "support/scenarios.hpp"
#include "tasks/particle_output.hpp"
#include "tasks/thread_limit.hpp"

namespace {

namespace fs = std::filesystem;
using gfem::Mat3;
using gfem::Vec3;
constexpr double pi = std::numbers::pi;

// Grains of r = 10 mm on Hooke springs, stiff enough that the overlaps stay
// near 1e-4 r, soft enough for a 1e-5 s step. The overlaps of a static
// configuration are set at the start, so the tolerance is raised.
constexpr double kRadius = 0.01;       // m
constexpr double kDensity = 2500.0;    // kg/m3
constexpr double kStiffness = 1e5;     // N/m, every Hooke law here
const double kMass = 4.0 / 3.0 * pi * kRadius * kRadius * kRadius * kDensity;  // kg
constexpr double kG = 9.81;            // m/s2

std::string hooke_grains(const std::string& gravity) {
  return fmt::format(R"(
[run]
dt = 1e-5
end_time = 1e-4
gravity = {}
initial_overlap_tolerance = 0.01

[[material]]
name = "grain"
young = 1e8
poisson = 0.3
density = {}

[[material]]
name = "steel"
young = 2.1e11
poisson = 0.29
density = 7860.0

[[interaction]]
materials = ["grain", "grain"]
normal = "hooke"
stiffness = {}
restitution = 0.5
friction = 0.0

[[interaction]]
materials = ["grain", "steel"]
normal = "hooke"
stiffness = {}
restitution = 0.5
friction = 0.0
)",
                     gravity, kDensity, kStiffness, kStiffness);
}

std::string vec(const Vec3& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

std::string sphere_at(const Vec3& x) {
  return fmt::format("\n[[sphere]]\nmaterial = \"grain\"\nradius = {}\nposition = {}\n", kRadius, vec(x));
}

std::string plane_at(const Vec3& point, const Vec3& normal) {
  return fmt::format("\n[[plane]]\nmaterial = \"steel\"\npoint = {}\nnormal = {}\n", vec(point), vec(normal));
}

// Steps `steps` times, then the stresses at the synchronised state of the
// last step (the state its force records belong to).
std::vector<gfem::ParticleStress> stresses_after(gfem::Simulation& sim, int steps, std::size_t grain = 256) {
  for (int n = 0; n < steps; ++n) sim.step();
  REQUIRE_FALSE(sim.report().failed());
  gfem::SynchronisedState state;
  sim.synchronised(state);
  return gfem::particle_stresses(sim, state, grain);
}

double largest_entry(const Mat3& m) { return m.cwiseAbs().maxCoeff(); }

// -1, 0 or 1.
double sign(double x) { return static_cast<double>((x > 0.0) - (x < 0.0)); }

}  // namespace

TEST_CASE("a sphere squeezed between two parallel planes: both stresses in closed form, along z and obliquely",
          "[stress][validation]") {
  // No gravity; the planes at +-(r - delta) n press with F = k delta each,
  // equal and opposite, so the sphere stays at rest at the origin.
  const Vec3 n = GENERATE(Vec3(0.0, 0.0, 1.0), Vec3(1.0, -2.0, 2.0) / 3.0);
  CAPTURE(n.transpose());
  const double delta = 1e-5;  // m
  const double f = kStiffness * delta;  // N
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(
      hooke_grains("[0.0, 0.0, 0.0]") + sphere_at(Vec3::Zero()) + plane_at(-(kRadius - delta) * n, n) +
      plane_at((kRadius - delta) * n, -n)));
  const auto stress = stresses_after(sim, 3);
  REQUIRE(sim.touching_contacts() == 2);

  // Love-Weber: two contacts at b = +-(r - delta/2) n carrying -+F n, so
  // sigma = -2 (r - delta/2) F / V n (x) n: a tensor rotated with n.
  const double volume = 4.0 / 3.0 * pi * std::pow(kRadius, 3);
  const double lw_axial = -2.0 * (kRadius - 0.5 * delta) * f / volume;
  const Mat3 lw_expected = lw_axial * n * n.transpose();
  INFO("Love-Weber: " << stress[0].love_weber << "\nerror / |sigma_n|: "
                      << largest_entry(stress[0].love_weber - lw_expected) / std::abs(lw_axial));
  CHECK(largest_entry(stress[0].love_weber - lw_expected) < 1e-9 * std::abs(lw_axial));
  // The textbook -3F/(2 pi r^2) takes the lever as r: agrees to delta / r.
  CHECK(lw_axial == Approx(-3.0 * f / (2.0 * pi * kRadius * kRadius)).epsilon(delta / kRadius));

  // Eq. 22: on section i the first half (b_i > 0) holds the contact at
  // +sign(n_i) (r - delta/2) n, loaded by -sign(n_i) F n; the second half the
  // other, loaded by +sign(n_i) F n. (1/(2A)) (first - second) is then
  // -sign(n_i) F n_j / A: the whole force crosses every section the chain
  // passes through, so along z it is -F/(pi r^2) and obliquely it is not n_i n_j
  // times that. Sections with n_i = 0 meet no contact.
  const double area = pi * kRadius * kRadius;
  Mat3 eq22_expected;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) eq22_expected(i, j) = -sign(n[i]) * f * n[j] / area;
  INFO("eq. 22: " << stress[0].cross_section << "\nerror / (F/A): "
                  << largest_entry(stress[0].cross_section - eq22_expected) / (f / area));
  CHECK(largest_entry(stress[0].cross_section - eq22_expected) < 1e-9 * f / area);
  if (n.z() == 1.0)
    CHECK(stress[0].cross_section(2, 2) == Approx(-f / (pi * kRadius * kRadius)).epsilon(1e-9));
}

TEST_CASE("a sphere resting under gravity on a plane or a rigid facet plate carries its weight", "[stress][validation]") {
  // One contact below the centre, at b = -(r - delta/2) e_z with
  // F = m g e_z, delta = m g / k.
  const bool facet_floor = GENERATE(false, true);
  CAPTURE(facet_floor);
  const double weight = kMass * kG;  // N
  const double delta = weight / kStiffness;
  // Over the middle of a 25 mm facet, so the plate touches with one facet.
  const Vec3 centre(0.0125, 0.0125, kRadius - delta);
  const std::string floor = facet_floor ? R"(
[[shell_mesh]]
name = "floor"
shape = "plate"
material = "steel"
rigid = true
thickness = 0.004       # m: the upper face at z = 0
element_size = 0.025    # m
corner = [-0.1, -0.1, -0.002]
edge_a = [0.2, 0.0, 0.0]
edge_b = [0.0, 0.2, 0.0]
)"
                                        : plane_at(Vec3::Zero(), Vec3::UnitZ());
  gfem::Simulation sim = gfem::test::simulation_from(
      gfem::test::scenario_from(hooke_grains(fmt::format("[0.0, 0.0, {}]", -kG)) + sphere_at(centre) + floor));
  const auto stress = stresses_after(sim, 3);
  REQUIRE(sim.touching_contacts() == 1);

  const double volume = 4.0 / 3.0 * pi * std::pow(kRadius, 3), area = pi * kRadius * kRadius;
  Mat3 lw_expected = Mat3::Zero(), eq22_expected = Mat3::Zero();
  lw_expected(2, 2) = -(kRadius - 0.5 * delta) * weight / volume;
  eq22_expected(2, 2) = (0.0 - weight) / (2.0 * area);  // nothing on the upper half
  INFO("sigma_zz: Love-Weber " << stress[0].love_weber(2, 2) << " Pa (expected " << lw_expected(2, 2)
                               << "), eq. 22 " << stress[0].cross_section(2, 2) << " Pa (expected "
                               << eq22_expected(2, 2) << ")");
  CHECK(largest_entry(stress[0].love_weber - lw_expected) < 1e-9 * std::abs(lw_expected(2, 2)));
  CHECK(largest_entry(stress[0].cross_section - eq22_expected) < 1e-9 * std::abs(eq22_expected(2, 2)));
}

TEST_CASE("in a column of spheres at rest on a floor the stress grows with depth as the weight above",
          "[stress][validation]") {
  // Sphere k (from the floor, 0-based) of N carries (N - k - 1) m g from
  // above and rests on (N - k) m g; each spring is compressed by F / k. The
  // spheres start at those overlaps, in equilibrium.
  const int count = 6;
  const double weight = kMass * kG;  // N
  auto below = [&](int k) { return (count - k) * weight; };
  auto above = [&](int k) { return (count - k - 1) * weight; };
  std::string toml = hooke_grains(fmt::format("[0.0, 0.0, {}]", -kG)) + plane_at(Vec3::Zero(), Vec3::UnitZ());
  double z = kRadius - below(0) / kStiffness;
  for (int k = 0; k < count; ++k) {
    toml += sphere_at(Vec3(0.0, 0.0, z));
    z += 2.0 * kRadius - above(k) / kStiffness;
  }
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  const auto stress = stresses_after(sim, 5);
  REQUIRE(sim.touching_contacts() == count);

  const double volume = 4.0 / 3.0 * pi * std::pow(kRadius, 3), area = pi * kRadius * kRadius;
  for (int k = 0; k < count; ++k) {
    CAPTURE(k);
    const double lever_below = kRadius - 0.5 * below(k) / kStiffness;
    const double lever_above = kRadius - 0.5 * above(k) / kStiffness;
    Mat3 lw_expected = Mat3::Zero(), eq22_expected = Mat3::Zero();
    lw_expected(2, 2) = -(lever_below * below(k) + lever_above * above(k)) / volume;
    // Upper half: -above e_z; lower half: +below e_z.
    eq22_expected(2, 2) = (-above(k) - below(k)) / (2.0 * area);
    const auto& s = stress[static_cast<std::size_t>(k)];
    INFO("sigma_zz: Love-Weber " << s.love_weber(2, 2) << " Pa, eq. 22 " << s.cross_section(2, 2)
                                 << " Pa; relative errors "
                                 << largest_entry(s.love_weber - lw_expected) / std::abs(lw_expected(2, 2)) << ", "
                                 << largest_entry(s.cross_section - eq22_expected) / std::abs(eq22_expected(2, 2)));
    CHECK(largest_entry(s.love_weber - lw_expected) < 1e-9 * std::abs(lw_expected(2, 2)));
    CHECK(largest_entry(s.cross_section - eq22_expected) < 1e-9 * std::abs(eq22_expected(2, 2)));
    if (k > 0) {
      const auto& deeper = stress[static_cast<std::size_t>(k - 1)];
      CHECK(deeper.love_weber(2, 2) < s.love_weber(2, 2));
      CHECK(deeper.cross_section(2, 2) - s.cross_section(2, 2) == Approx(-weight / area).epsilon(1e-9));
    }
  }
}

namespace {

// Frictionless Hertz grains (r 5 mm) poured into a box: every contact force
// is central, whether the sphere is at rest or not.
std::string frictionless_pile() {
  return R"(
[run]
dt = 2e-5
end_time = 0.04
gravity = [0.0, 0.0, -9.81]

[[material]]
name = "grain"
young = 1e8
poisson = 0.3
density = 2500.0

[[interaction]]
materials = ["grain", "grain"]
normal = "hertz"
restitution = 0.5
friction = 0.0

[[sphere_block]]
material = "grain"
radius = 0.005
lattice = "hcp"
min = [0.0, 0.0, 0.0]
max = [0.05, 0.05, 0.05]
gap = 1e-4
velocity = [0.3, -0.2, -0.5]
)" + gfem::test::open_box_toml("grain", Vec3(-0.001, -0.001, -0.001), Vec3(0.051, 0.051, 0.2));
}

// Frictional grains on a rigid facet floor inside four planes: sphere,
// plane and facet records, tangential forces among them.
std::string frictional_pile_on_facets() {
  return gfem::test::frictional_grains_toml("0.03", "[0.05, 0.05, 0.05]") + R"(
[[shell_mesh]]
name = "floor"
shape = "plate"
material = "grain"
rigid = true
thickness = 0.004
element_size = 0.02
corner = [-0.01, -0.01, -0.0025]
edge_a = [0.07, 0.0, 0.0]
edge_b = [0.0, 0.07, 0.0]

[[plane]]
material = "grain"
point = [-0.001, 0.0, 0.0]
normal = [1.0, 0.0, 0.0]

[[plane]]
material = "grain"
point = [0.051, 0.0, 0.0]
normal = [-1.0, 0.0, 0.0]

[[plane]]
material = "grain"
point = [0.0, -0.001, 0.0]
normal = [0.0, 1.0, 0.0]

[[plane]]
material = "grain"
point = [0.0, 0.051, 0.0]
normal = [0.0, -1.0, 0.0]
)";
}

// Steps to end_time (s), the scenario's.
void step_until(gfem::Simulation& sim, double end_time) {
  const std::uint64_t steps = gfem::steps_to_reach(end_time, sim.dt());
  while (sim.steps() < steps) sim.step();
  REQUIRE_FALSE(sim.report().failed());
}

}  // namespace

TEST_CASE("without friction the Love-Weber tensor is symmetric", "[stress]") {
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(frictionless_pile()));
  step_until(sim, 0.04);
  gfem::SynchronisedState state;
  sim.synchronised(state);
  const auto stress = gfem::particle_stresses(sim, state);
  std::size_t loaded = 0;
  double worst = 0.0;  // largest |sigma - sigma^T| over the largest |sigma|, per sphere
  for (const auto& s : stress) {
    const double size = largest_entry(s.love_weber);
    if (size == 0.0) continue;
    ++loaded;
    worst = std::max(worst, largest_entry(s.love_weber - s.love_weber.transpose()) / size);
  }
  INFO("spheres with contacts: " << loaded << " of " << stress.size() << ", worst asymmetry " << worst);
  REQUIRE(loaded > stress.size() / 2);
  // b and f are parallel up to the round-off between the positions the force
  // stage used and the synchronised ones.
  CHECK(worst < 1e-10);
}

TEST_CASE("sum of V sigma over all spheres equals the sum over contacts of branch (x) force", "[stress]") {
  // Summed here straight from the pair lists, not along the incidence maps:
  // a sphere pair gives b1 (x) f + b2 (x) (-f), a wall contact b (x) f.
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(frictional_pile_on_facets()));
  step_until(sim, 0.03);
  const auto& report = sim.report();
  INFO("touching: spheres " << report.sphere_contacts.touching << ", planes " << report.plane_contacts.touching
                            << ", facets " << report.facet_contacts.touching);
  REQUIRE(report.sphere_contacts.touching > 0);
  REQUIRE(report.plane_contacts.touching > 0);
  REQUIRE(report.facet_contacts.touching > 0);
  gfem::SynchronisedState state;
  sim.synchronised(state);
  const auto stress = gfem::particle_stresses(sim, state);

  const gfem::Model& m = sim.model();
  const auto& x = state.position;
  auto centre = [&](std::uint32_t sphere) { return x[m.spheres.node[sphere]]; };
  Mat3 by_spheres = Mat3::Zero();  // N m
  for (std::size_t s = 0; s < stress.size(); ++s)
    by_spheres += 4.0 / 3.0 * pi * std::pow(m.spheres.radius[s], 3) * stress[s].love_weber;

  Mat3 by_contacts = Mat3::Zero();  // N m
  double trace_by_contacts = 0.0;   // N m: sum b . f
  auto add = [&](const Vec3& b, const Vec3& f) {
    by_contacts += b * f.transpose();
    trace_by_contacts += b.dot(f);
  };
  const auto& sp = sim.contacts().sphere_pairs;
  for (std::size_t p = 0; p < sp.size(); ++p) {
    if (!sp.record[p].touching) continue;
    const std::uint32_t i = sp.first[p], j = sp.second[p];
    const Vec3 d = centre(j) - centre(i);
    const double overlap = m.spheres.radius[i] + m.spheres.radius[j] - d.norm();
    add((m.spheres.radius[i] - 0.5 * overlap) * d.normalized(), sp.record[p].force);
    add(-(m.spheres.radius[j] - 0.5 * overlap) * d.normalized(), -sp.record[p].force);
  }
  const auto& pp = sim.contacts().plane_pairs;
  for (std::size_t p = 0; p < pp.size(); ++p) {
    if (!pp.record[p].touching) continue;
    const gfem::Plane& plane = m.planes[pp.second[p]];
    const double r = m.spheres.radius[pp.first[p]];
    const double overlap = r - plane.signed_distance(centre(pp.first[p]));
    add(-(r - 0.5 * overlap) * plane.normal, pp.record[p].force);
  }
  const auto& fc = sim.contacts().facet_contacts;
  for (std::size_t p = 0; p < fc.size(); ++p) {
    if (!fc.pairs.record[p].touching) continue;
    const Vec3 to_wall = fc.point[p] - centre(fc.pairs.first[p]);
    const double r = m.spheres.radius[fc.pairs.first[p]];
    const double overlap = r - (to_wall.norm() - m.facets.half_thickness[fc.pairs.second[p]]);
    add((r - 0.5 * overlap) * to_wall.normalized(), fc.pairs.record[p].force);
  }
  INFO("sum over contacts:\n" << by_contacts << "\nsum over spheres:\n" << by_spheres);
  INFO("relative difference " << largest_entry(by_spheres - by_contacts) / largest_entry(by_contacts));
  CHECK(largest_entry(by_spheres - by_contacts) < 1e-12 * largest_entry(by_contacts));
  CHECK(by_spheres.trace() == Approx(trace_by_contacts).epsilon(1e-12));
  CHECK(trace_by_contacts < 0.0);  // contacts push: compression is negative
}

TEST_CASE("with friction the Love-Weber tensor's skew part is the contact torque on the sphere", "[stress]") {
  // b x f = b x f_t (f_n is along b) is the torque contact_forces.cpp gives
  // the sphere, so (V sigma)_{yz} - (V sigma)_{zy} etc. is the gathered torque.
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(frictional_pile_on_facets()));
  step_until(sim, 0.03);
  gfem::SynchronisedState state;
  sim.synchronised(state);
  const auto stress = gfem::particle_stresses(sim, state);
  const gfem::Model& m = sim.model();
  double largest_torque = 0.0, worst = 0.0;  // N m
  for (std::size_t s = 0; s < stress.size(); ++s) {
    const Mat3 moment = 4.0 / 3.0 * pi * std::pow(m.spheres.radius[s], 3) * stress[s].love_weber;
    const Vec3 skew(moment(1, 2) - moment(2, 1), moment(2, 0) - moment(0, 2), moment(0, 1) - moment(1, 0));
    const Vec3& torque = m.nodes.torque[m.spheres.node[s]];
    largest_torque = std::max(largest_torque, torque.norm());
    worst = std::max(worst, (skew - torque).norm());
  }
  INFO("largest torque " << largest_torque << " N m, largest mismatch " << worst << " N m");
  REQUIRE(largest_torque > 0.0);
  CHECK(worst < 1e-9 * largest_torque);
}

TEST_CASE("particle stresses are the same bits on 1 and 2 threads as the serial kernel", "[stress][determinism]") {
  auto on_threads = [](int threads) {
    const gfem::ThreadLimit limit(threads);
    gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(frictional_pile_on_facets()));
    step_until(sim, 0.03);
    gfem::SynchronisedState state;
    sim.synchronised(state);
    // A small grain, so that two threads do split the spheres.
    std::vector<gfem::ParticleStress> threaded = gfem::particle_stresses(sim, state, 8);
    std::vector<gfem::ParticleStress> serial(sim.model().spheres.size());
    gfem::compute_particle_stress(sim.model(), sim.contacts(), state.position, 0, serial.size(), serial);
    return std::pair(threaded, serial);
  };
  auto same_bits = [](const std::vector<gfem::ParticleStress>& a, const std::vector<gfem::ParticleStress>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t s = 0; s < a.size(); ++s)
      if (std::memcmp(a[s].love_weber.data(), b[s].love_weber.data(), 9 * sizeof(double)) != 0 ||
          std::memcmp(a[s].cross_section.data(), b[s].cross_section.data(), 9 * sizeof(double)) != 0)
        return false;
    return true;
  };
  const auto [one, one_serial] = on_threads(1);
  const auto [two, two_serial] = on_threads(2);
  CHECK(same_bits(one, one_serial));
  CHECK(same_bits(two, two_serial));
  CHECK(same_bits(one, two));
}

namespace {

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / fmt::format("gfem_stress_{}_{}", name, ::getpid())) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

}  // namespace

TEST_CASE("particles.csv is written whole at the end of a run and when it stops on request", "[stress][output]") {
  const bool stop = GENERATE(false, true);
  CAPTURE(stop);
  TempDir dir(stop ? "stop" : "end");
  gfem::Scenario scenario = gfem::test::scenario_from(frictional_pile_on_facets());
  gfem::Simulation sim = gfem::test::simulation_from(std::move(scenario));
  gfem::RunPlan plan;
  plan.end_time = 0.004;  // s, 200 steps: the block has landed on the floor
  plan.output_dir = dir.path;
  if (stop) plan.stop_requested = [] { return true; };  // stops after the first step
  const gfem::RunSummary r = gfem::run_to_end(sim, plan);
  REQUIRE_FALSE(r.failed);
  CHECK(r.interrupted == stop);

  const fs::path file = dir.path / "particles.csv";
  REQUIRE(fs::exists(file));
  CHECK_FALSE(fs::exists(dir.path / "particles.csv.tmp"));
  std::ifstream in(file);
  std::string line;
  REQUIRE(std::getline(in, line));
  CHECK(line ==
        "id,x,y,z,vx,vy,vz,radius,lw_xx_pa,lw_yy_pa,lw_zz_pa,lw_xy_pa,lw_yz_pa,lw_zx_pa,"
        "eq22_xx_pa,eq22_xy_pa,eq22_xz_pa,eq22_yx_pa,eq22_yy_pa,eq22_yz_pa,eq22_zx_pa,eq22_zy_pa,eq22_zz_pa");
  // The rows hold the state the run ended on, read back exactly.
  gfem::SynchronisedState state;
  sim.synchronised(state);
  const auto stress = gfem::particle_stresses(sim, state);
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const auto fields = split(line);
    REQUIRE(fields.size() == 23);
    const std::size_t id = std::stoul(fields[0]);
    CHECK(id == rows);
    REQUIRE(id < stress.size());
    const std::uint32_t node = sim.model().spheres.node[id];
    CHECK(std::stod(fields[3]) == state.position[node].z());
    CHECK(std::stod(fields[7]) == sim.model().spheres.radius[id]);
    CHECK(std::stod(fields[10]) == stress[id].love_weber(2, 2));
    CHECK(std::stod(fields[22]) == stress[id].cross_section(2, 2));
    ++rows;
  }
  CHECK(rows == sim.model().spheres.size());
}

TEST_CASE("a failed run's particles.csv is its last good state's table, in place of an older one", "[stress][output]") {
  // Two spheres on a spring of 1 N/m meeting at 10 m/s run through each
  // other: the overlap passes half a radius and the step fails.
  TempDir dir("failed");
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(test_scenarios::kPassingSpheres));

  gfem::RunPlan plan;
  plan.end_time = 2e-3;
  plan.output_dir = dir.path;
  const gfem::RunSummary r = gfem::run_to_end(sim, plan);
  REQUIRE(r.failed);
  CHECK(fs::exists(dir.path / "series.csv"));
  // The run falls back to its last output row and writes that state's table
  // (tests/test_reliability_failures.cpp checks its rows).
  REQUIRE(r.saved_steps);
  std::ifstream table(dir.path / "particles.csv");
  std::string header;
  std::getline(table, header);
  CHECK(header.rfind("id,x,y,z", 0) == 0);
  CHECK_FALSE(fs::exists(dir.path / "particles.csv.tmp"));
}
