// Contact detection: the Verlet list with skin never misses a touching pair,
// is sorted by pair key, rebuilds only when needed, and carries history.
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>

#include "solver/contact/pair_list.hpp"
#include "solver/detection/rebuild.hpp"
#include "support/scenarios.hpp"

namespace {

// A cloud of spheres of mixed radii with random velocities, no gravity; the
// first `large` of them five to ten times the size of the rest.
std::string cloud(unsigned seed, int count, int large = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::string toml = R"(
[run]
dt = 2e-5
end_time = 0.02

[[material]]
name = "m"
young = 1e7
poisson = 0.3
density = 1000.0

[[interaction]]
materials = ["m", "m"]
normal = "hooke"
stiffness = 500.0
restitution = 0.9
friction = 0.3
)";
  std::vector<std::pair<gfem::Vec3, double>> placed;
  while (static_cast<int>(placed.size()) < count) {
    const gfem::Vec3 x(0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng));
    const double r = static_cast<int>(placed.size()) < large ? 0.03 + 0.01 * u(rng) : 0.004 + 0.004 * u(rng);
    bool free = true;
    for (const auto& [y, ry] : placed) free = free && (x - y).norm() > r + ry;
    if (!free) continue;
    placed.emplace_back(x, r);
    toml += "[[sphere]]\nmaterial = \"m\"\nradius = " + std::to_string(r) + "\nposition = [" + std::to_string(x.x()) +
            ", " + std::to_string(x.y()) + ", " + std::to_string(x.z()) + "]\nvelocity = [" +
            std::to_string(2.0 * u(rng) - 1.0) + ", " + std::to_string(2.0 * u(rng) - 1.0) + ", " +
            std::to_string(2.0 * u(rng) - 1.0) + "]\n";
  }
  return toml;
}

bool listed(const gfem::PairList& pairs, std::uint64_t key) {
  return std::binary_search(pairs.key.begin(), pairs.key.end(), key);
}

}  // namespace

TEST_CASE("the Verlet list holds every touching pair at every step", "[detection]") {
  const unsigned seed = GENERATE(1u, 2u, 3u);
  // Large spheres are paired outside the grid (pair_detection.hpp).
  const int large = GENERATE(0, 3);
  CAPTURE(seed, large);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(cloud(seed, 300, large)));
  REQUIRE(sim.contacts().sizes.large.size() == static_cast<std::size_t>(large));
  std::uint64_t touching_seen = 0;
  for (int step = 0; step < 1000; ++step) {
    sim.step();
    // The force stage of this step saw the positions before the update: the
    // list is checked against the positions the next step will see.
    touching_seen += gfem::test::require_touching_pairs_listed(sim, step);
  }
  CHECK(touching_seen > 100);
  CHECK(sim.contacts().rebuild_count > 2);
}

TEST_CASE("spheres far from the rest keep the grid's cells small and still find their contacts", "[detection]") {
  // Spheres thrown far out (out of a hopper, rolling away on the ground)
  // must not stretch the grid: its cells would widen to keep their count
  // bounded and fill with hundreds of spheres each.
  const double far = GENERATE(3.0, 40.0);  // m
  CAPTURE(far);
  std::string toml = cloud(4, 300);
  // Two pairs of spheres far away on two sides, 0.5 mm apart and closing at 1 m/s.
  const auto sphere = [](double x, double y, double z, double vx) {
    return "[[sphere]]\nmaterial = \"m\"\nradius = 0.006\nposition = [" + std::to_string(x) + ", " +
           std::to_string(y) + ", " + std::to_string(z) + "]\nvelocity = [" + std::to_string(vx) + ", 0.0, 0.0]\n";
  };
  toml += sphere(far, 0.1, 0.1, -0.5) + sphere(far - 0.0125, 0.1, 0.1, 0.5);
  toml += sphere(0.1, -far, 0.1, -0.5) + sphere(0.1 - 0.0125, -far, 0.1, 0.5);
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  const auto& s = sim.model().spheres;
  for (int step = 0; step < 200; ++step) {
    sim.step();
    // The cloud alone widens its cells a little (300 spheres, at most about
    // 2 cells each); a grid stretched to the far spheres would widen them
    // tenfold or more.
    const double range = 2.0 * sim.contacts().sizes.grid_radius + sim.contacts().skin;
    CAPTURE(range, sim.contacts().grid.cell_size);
    REQUIRE(sim.contacts().grid.cell_size < 2.0 * range);
    const auto& pairs = sim.contacts().sphere_pairs;
    const auto& x = sim.model().nodes.position;
    for (std::uint32_t i = 0; i < s.size(); ++i)
      for (std::uint32_t j = i + 1; j < s.size(); ++j) {
        const double gap = (x[s.node[j]] - x[s.node[i]]).norm() - s.radius[i] - s.radius[j];
        if (gap < 0.0 && !sim.report().rebuilt) {
          INFO("step " << step << " pair " << i << "," << j << " gap " << gap);
          REQUIRE(listed(pairs, gfem::pair_key(i, j)));
        }
      }
  }
  const std::uint32_t n = static_cast<std::uint32_t>(s.size());
  CHECK(listed(sim.contacts().sphere_pairs, gfem::pair_key(n - 4, n - 3)));
  CHECK(listed(sim.contacts().sphere_pairs, gfem::pair_key(n - 2, n - 1)));
}

TEST_CASE("a list of spheres at rest is built once", "[detection]") {
  std::string toml = cloud(4, 50);
  for (std::size_t at = toml.find("velocity"); at != std::string::npos; at = toml.find("velocity", at + 1))
    toml.replace(toml.find('[', at), toml.find(']', at) - toml.find('[', at) + 1, "[0.0, 0.0, 0.0]");
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(toml));
  for (int step = 0; step < 200; ++step) sim.step();
  CHECK(sim.contacts().rebuild_count == 1);
}

TEST_CASE("history is carried by pair key across a rebuild", "[detection]") {
  gfem::PairList previous, fresh;
  const std::vector<std::uint64_t> old_keys{gfem::pair_key(0, 1), gfem::pair_key(0, 5), gfem::pair_key(2, 3)};
  previous.resize(old_keys.size());
  previous.key = old_keys;
  for (std::size_t k = 0; k < old_keys.size(); ++k) {
    previous.history[k].force = gfem::Vec3(1.0 + k, 0.0, 0.0);
    previous.history[k].normal = gfem::Vec3::UnitZ();
  }
  const std::vector<std::uint64_t> new_keys{gfem::pair_key(0, 1), gfem::pair_key(0, 2), gfem::pair_key(2, 3),
                                            gfem::pair_key(4, 9)};
  fresh.resize(new_keys.size());
  fresh.key = new_keys;
  fresh.history[1].force = gfem::Vec3(9.0, 9.0, 9.0);  // stale slot content must not survive
  gfem::carry_history(previous, fresh);
  CHECK(fresh.history[0].force.x() == 1.0);
  CHECK(fresh.history[1].force.isZero());
  CHECK(fresh.history[1].normal.isZero());
  CHECK(fresh.history[2].force.x() == 3.0);
  CHECK(fresh.history[3].force.isZero());
}

TEST_CASE("a rebuild clears stale records and engages exactly the pairs that carry history", "[detection]") {
  // The contact stage skips pairs that are apart and not engaged, and the
  // gather skips their records: a fresh list must hold nothing stale there.
  gfem::PairList previous, fresh;
  previous.resize(1);
  previous.key = {gfem::pair_key(0, 1)};
  previous.history[0].normal = gfem::Vec3::UnitX();
  previous.history[0].force = gfem::Vec3(0.0, 2.0, 0.0);
  fresh.resize(2);
  fresh.key = {gfem::pair_key(0, 1), gfem::pair_key(1, 2)};
  for (std::size_t p = 0; p < 2; ++p) {  // what a reused slot may hold from an older list
    fresh.record[p].force = gfem::Vec3(5.0, 5.0, 5.0);
    fresh.record[p].touching = true;
    fresh.engaged[p] = 1;
  }
  gfem::carry_history(previous, fresh);
  CHECK(fresh.engaged[0] == 1);
  CHECK(fresh.engaged[1] == 0);
  for (std::size_t p = 0; p < 2; ++p) {
    CAPTURE(p);
    CHECK_FALSE(fresh.record[p].touching);
    CHECK(fresh.record[p].force.isZero());
  }
}

TEST_CASE("two spheres that touch and part leave their pair clear and disengaged", "[detection][contact]") {
  // An oblique impact, so that the pair builds up tangential history too.
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(R"(
[run]
dt = 1e-6
end_time = 1.0
gravity = [0.0, 0.0, 0.0]
[[material]]
name = "steel"
young = 2.1e11
poisson = 0.3
density = 7800.0
[[interaction]]
materials = ["steel", "steel"]
normal = "hertz"
restitution = 0.8
friction = 0.5
[[sphere]]
material = "steel"
radius = 0.01
position = [-0.0101, -0.002, 0.0]
velocity = [0.5, 0.3, 0.0]
[[sphere]]
material = "steel"
radius = 0.01
position = [0.0101, 0.002, 0.0]
velocity = [-0.5, -0.3, 0.0]
)"));
  bool touched = false, parted = false;
  for (int step = 0; step < 20000 && !parted; ++step) {
    sim.step();
    const gfem::PairList& pairs = sim.contacts().sphere_pairs;
    REQUIRE(pairs.size() == 1);
    CHECK(pairs.engaged[0] == pairs.record[0].touching);
    parted = touched && !pairs.record[0].touching;
    touched = touched || pairs.record[0].touching;
  }
  const gfem::PairList& pairs = sim.contacts().sphere_pairs;
  REQUIRE(parted);
  CHECK(pairs.engaged[0] == 0);
  CHECK(pairs.history[0].normal.isZero());
  CHECK(pairs.history[0].force.isZero());
}

TEST_CASE("a rebuild gives the same lists, history and gather maps however the spheres are split", "[detection]") {
  // solver/detection/rebuild.hpp: each sphere fills its own slots, so the
  // order in which ranges run, and their sizes, change nothing.
  const std::size_t chunk = GENERATE(std::size_t{1}, std::size_t{7}, std::size_t{100});
  CAPTURE(chunk);
  const std::string plane = "[[plane]]\nmaterial = \"grain\"\npoint = [0.0, -0.0005, 0.0]\nnormal = [0.0, 1.0, 0.0]\n";
  gfem::Simulation sim =
      gfem::test::simulation_from(gfem::test::scenario_from(gfem::test::pile_in_shell_bin_toml(true) + plane));
  for (int step = 0; step < 400; ++step) sim.step();  // until pairs carry history
  gfem::ContactState serial = sim.contacts(), split = sim.contacts();
  gfem::rebuild_contact_lists(serial, sim.model(), gfem::serial_loop);
  gfem::rebuild_contact_lists(split, sim.model(), [&](std::size_t n, const gfem::RangeBody& body) {
    for (std::size_t end = n; end > 0;) {  // last range first
      const std::size_t begin = end > chunk ? end - chunk : 0;
      body(begin, end);
      end = begin;
    }
  });
  const auto same_list = [](const gfem::PairList& a, const gfem::PairList& b) {
    REQUIRE(a.key == b.key);
    CHECK(a.first == b.first);
    CHECK(a.second == b.second);
    CHECK(a.engaged == b.engaged);
    for (std::size_t p = 0; p < a.size(); ++p) {
      CAPTURE(p);
      CHECK(a.history[p].force == b.history[p].force);
      CHECK(a.history[p].normal == b.history[p].normal);
    }
  };
  REQUIRE(serial.sphere_pairs.size() > 0);
  REQUIRE(serial.plane_pairs.size() > 0);
  REQUIRE(serial.facet_contacts.size() > 0);
  CHECK(std::count(serial.sphere_pairs.engaged.begin(), serial.sphere_pairs.engaged.end(), 1) > 0);
  same_list(serial.sphere_pairs, split.sphere_pairs);
  same_list(serial.plane_pairs, split.plane_pairs);
  same_list(serial.facet_contacts.pairs, split.facet_contacts.pairs);
  CHECK(serial.facet_contacts.sphere_start == split.facet_contacts.sphere_start);
  CHECK(serial.sphere_incidence.entry == split.sphere_incidence.entry);
  CHECK(serial.plane_incidence.entry == split.plane_incidence.entry);
  CHECK(serial.facet_incidence.start == split.facet_incidence.start);
  CHECK(serial.facet_incidence.entry == split.facet_incidence.entry);
  CHECK(split.rebuild_count == sim.contacts().rebuild_count + 1);
}
