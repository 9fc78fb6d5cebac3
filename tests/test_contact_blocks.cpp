// The sphere-sphere contact stage sends touching pairs of one Hooke or Hertz
// law through the law four at a time (solver/contact/contact_law_lanes.hpp) and the
// rest one by one. Which pairs share a block depends on the threads' ranges,
// so a pair's force and history must have the same bits either way.
#include <catch2/catch.hpp>

#include <random>

#include "solver/contact/contact_forces.hpp"
#include "support/scenarios.hpp"

namespace {

// What the laws of two_blocks add: nothing, seed 001's dashpots
// (contact_dashpots.hpp, which the lanes run), or rolling resistance (which
// sends its law's pairs down the one-contact path).
enum class Extras { none, dashpots, rolling };

// Two hcp blocks of different materials side by side (squeezed by 1 % in
// the test, so that neighbours overlap): ore-ore (Hertz, Mindlin friction), ore-steel
// (Hooke, fixed k_t) and steel-steel (Winkler) pairs interleave in the list.
gfem::Scenario two_blocks(Extras extras) {
  std::string ore_ore, ore_steel = "restitution = 0.7\n";
  if (extras == Extras::dashpots) {
    ore_ore = "tangential_damping_ratio = 0.2\n";
    ore_steel = "normal_damping = 5.0\ntangential_damping = 0.5\n";
  } else if (extras == Extras::rolling) {
    ore_ore = "rolling_model = \"epsd\"\nrolling_friction = 0.3\nrolling_damping_ratio = 0.2\n";
    ore_steel += "rolling_model = \"constant_torque\"\nrolling_friction = 0.1\n";
  }
  return gfem::test::scenario_from(R"(
[run]
dt = 1e-6
end_time = 1.0
gravity = [0.0, 0.0, 0.0]
initial_overlap_tolerance = 0.5
)" + gfem::test::kOreAndSteelMaterialsToml + R"(
[[interaction]]
materials = ["ore", "ore"]
normal = "hertz"
restitution = 0.5
friction = 0.5
)" + ore_ore + R"([[interaction]]
materials = ["ore", "steel"]
normal = "hooke"
stiffness = 1e7
friction = 0.3
tangential_stiffness = 2e6
)" + ore_steel + R"([[interaction]]
materials = ["steel", "steel"]
normal = "winkler"
stiffness = 1e13
restitution = 0.6
friction = 0.4
[[sphere_block]]
material = "ore"
radius = 0.005
lattice = "hcp"
min = [0.0, 0.0, 0.0]
max = [0.05, 0.04, 0.03]
[[sphere_block]]
material = "steel"
radius = 0.005
lattice = "hcp"
min = [0.05, 0.0, 0.0]
max = [0.08, 0.04, 0.03]
)");
}

}  // namespace

TEST_CASE("sphere contacts in blocks of four have the bits of each contact alone", "[contact][determinism]") {
  const Extras extras = GENERATE(Extras::none, Extras::dashpots, Extras::rolling);
  CAPTURE(static_cast<int>(extras));
  gfem::Simulation sim = gfem::test::simulation_from(two_blocks(extras));
  for (auto& x : sim.model().nodes.position) x *= 0.99;
  sim.step();  // builds the pair list and the histories
  gfem::Model& model = sim.model();
  const gfem::PairList built = sim.contacts().sphere_pairs;
  REQUIRE(built.size() > 100);

  // Spins and velocities of every size, and histories of every kind: none,
  // slightly tilted from the pair's normal, and nearly reversed (the rare
  // rotation, which sends its whole block down the one-contact path).
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (std::size_t v = 0; v < model.nodes.size(); ++v)
    for (int d = 0; d < 3; ++d) {
      model.nodes.velocity[v][d] = 0.5 * unit(random);
      model.nodes.angular_velocity[v][d] = (v % 97 == 0 ? 3e4 : 50.0) * unit(random);  // some twist > 0.01 rad
    }
  gfem::PairList pairs = built;
  std::size_t reversed = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const gfem::Vec3 d = model.nodes.position[model.spheres.node[pairs.second[p]]] -
                         model.nodes.position[model.spheres.node[pairs.first[p]]];
    const gfem::Vec3 n = d.normalized();
    gfem::TangentialHistory& h = pairs.history[p];
    switch (p % 23) {
      case 0: h = {}; break;
      case 11: h.normal = -(n + 0.1 * n.unitOrthogonal()).normalized(); ++reversed; break;
      default: h.normal = (n + 0.01 * unit(random) * n.unitOrthogonal()).normalized(); break;
    }
    if (p % 23 != 0) h.force = 0.01 * n.unitOrthogonal().cross(n) * unit(random);
    if (p % 23 != 0) pairs.rolling[p] = 1e-5 * n.unitOrthogonal() * unit(random);  // read by epsd only
    pairs.engaged[p] = p % 23 != 0;
  }
  REQUIRE(reversed > 0);

  gfem::PairList together = pairs;
  const gfem::ContactTally all = gfem::compute_sphere_contacts(model, together, 1e-6, 0, together.size());
  REQUIRE(all.touching > 100);
  gfem::PairList alone = pairs;
  gfem::ContactTally sum;
  for (std::size_t p = 0; p < alone.size(); ++p) sum += gfem::compute_sphere_contacts(model, alone, 1e-6, p, p + 1);
  CHECK(sum.touching == all.touching);
  CHECK(sum.excessive_overlaps == all.excessive_overlaps);

  std::size_t differing = 0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const gfem::ForceRecord &a = together.record[p], &b = alone.record[p];
    const bool same = a.touching == b.touching && a.force == b.force && a.torque_first == b.torque_first &&
                      a.torque_second == b.torque_second && a.elastic_energy == b.elastic_energy &&
                      together.history[p].force == alone.history[p].force &&
                      together.history[p].normal == alone.history[p].normal &&
                      together.rolling[p] == alone.rolling[p] &&
                      together.engaged[p] == alone.engaged[p];
    if (!same) {
      ++differing;
      UNSCOPED_INFO("pair " << p << " (" << pairs.first[p] << ", " << pairs.second[p] << ") differs");
    }
  }
  CHECK(differing == 0);
}
