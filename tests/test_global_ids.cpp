// Stable global ids (docs/architecture.md, "Ids and keys"): every node and
// sphere gets one at creation, never reused; renumbering the sphere storage
// keeps them, and contact history and forces follow the ids, not the slots.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>

#include "solver/renumbering.hpp"
#include "solver/state_hash.hpp"
#include "support/scenarios.hpp"

namespace {

// A frictional pile in a box of planes: sphere and plane pairs with history.
std::string pile_in_planes() {
  return gfem::test::frictional_grains_toml("0.05", "[0.06, 0.06, 0.08]") +
         gfem::test::open_box_toml("grain", gfem::Vec3::Zero(), gfem::Vec3(0.06, 0.06, 0.2));
}

enum class Permutation { reverse, random };

std::vector<std::uint32_t> identity(std::size_t n);

std::vector<std::uint32_t> order_of(Permutation kind, std::size_t n) {
  std::vector<std::uint32_t> order = identity(n);
  if (kind == Permutation::reverse) std::reverse(order.begin(), order.end());
  if (kind == Permutation::random) std::shuffle(order.begin(), order.end(), std::mt19937(12));
  return order;
}

std::vector<std::uint32_t> identity(std::size_t n) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  return order;
}

// What one sphere is, by id: its own data and its node's.
struct SphereSnapshot {
  gfem::Vec3 position, velocity, spin;
  double radius, mass, inertia;
  std::uint16_t material;
  gfem::GlobalId node_id;
  bool operator==(const SphereSnapshot&) const = default;
};

std::map<gfem::GlobalId, SphereSnapshot> snapshots_by_id(const gfem::Model& m) {
  std::map<gfem::GlobalId, SphereSnapshot> out;
  for (std::size_t i = 0; i < m.spheres.size(); ++i) {
    const std::uint32_t v = m.spheres.node[i];
    out[m.spheres.id[i]] = {m.nodes.position[v], m.nodes.velocity[v], m.nodes.angular_velocity[v], m.spheres.radius[i],
                            m.nodes.mass[v], m.nodes.rotary_inertia[v], m.spheres.material[i], m.nodes.id[v]};
  }
  return out;
}

// A contact's carried state and this step's record.
struct ContactSnapshot {
  gfem::TangentialHistory history;
  gfem::ForceRecord record;
};

bool same_bits(const ContactSnapshot& a, const ContactSnapshot& b) {
  return a.history.force == b.history.force && a.history.normal == b.history.normal && a.record.force == b.record.force &&
         a.record.torque_first == b.record.torque_first && a.record.torque_second == b.record.torque_second &&
         a.record.elastic_energy == b.record.elastic_energy && a.record.touching == b.record.touching;
}

// The contacts of a list that carry history or touch, by key.
std::map<std::uint64_t, ContactSnapshot> contacts_by_key(const gfem::PairList& pairs) {
  std::map<std::uint64_t, ContactSnapshot> out;
  for (std::size_t p = 0; p < pairs.size(); ++p)
    if (!pairs.history[p].normal.isZero() || pairs.record[p].touching) out[pairs.key[p]] = {pairs.history[p], pairs.record[p]};
  return out;
}

// Every contact of `expected` is in `got` with the same bits, and no other.
void check_same_contacts(const gfem::PairList& expected, const gfem::PairList& got) {
  const auto want = contacts_by_key(expected), have = contacts_by_key(got);
  CHECK(have.size() == want.size());
  for (const auto& [key, contact] : want) {
    CAPTURE(key >> 32, key & 0xffffffffu);
    const auto it = have.find(key);
    REQUIRE(it != have.end());
    CHECK(same_bits(it->second, contact));
  }
}

std::size_t with_history(const gfem::PairList& pairs) {
  return static_cast<std::size_t>(
      std::count_if(pairs.history.begin(), pairs.history.end(), [](const auto& h) { return !h.force.isZero(); }));
}

}  // namespace

TEST_CASE("nodes and spheres get ids at creation, in creation order, never reused", "[ids]") {
  gfem::Model m = gfem::test::scenario_from(gfem::test::pile_in_shell_bin_toml()).model;
  REQUIRE(m.spheres.size() > 100);
  REQUIRE(m.nodes.size() > m.spheres.size());  // the bin's nodes too
  std::vector<gfem::GlobalId> positions(m.nodes.size());
  std::iota(positions.begin(), positions.end(), 0u);
  CHECK(m.nodes.id == positions);
  CHECK(m.nodes.next_id == m.nodes.size());
  positions.resize(m.spheres.size());
  CHECK(m.spheres.id == positions);
  CHECK(m.spheres.next_id == m.spheres.size());

  const gfem::GlobalId next_sphere = m.spheres.next_id, next_node = m.nodes.next_id;
  gfem::permute_spheres(m, order_of(Permutation::reverse, m.spheres.size()));
  const std::size_t added = m.add_sphere(gfem::Vec3(1.0, 1.0, 1.0), 0.005, 0);
  CHECK(m.spheres.id[added] == next_sphere);
  CHECK(m.nodes.id[m.spheres.node[added]] == next_node);
  CHECK(m.spheres.next_id == next_sphere + 1);
}

TEST_CASE("permuting the spheres moves every sphere's data with its id", "[ids]") {
  const Permutation kind = GENERATE(Permutation::reverse, Permutation::random);
  CAPTURE(static_cast<int>(kind));
  gfem::Simulation sim = gfem::test::simulation_from(gfem::test::scenario_from(gfem::test::pile_in_shell_bin_toml()));
  for (int n = 0; n < 50; ++n) sim.step();  // velocities and spins that differ
  gfem::Model m = sim.model();
  const auto before = snapshots_by_id(m);
  const gfem::Model original = m;
  const auto order = order_of(kind, m.spheres.size());

  gfem::permute_spheres(m, order);
  CHECK(m.spheres.id != original.spheres.id);
  CHECK(snapshots_by_id(m) == before);
  CHECK(m.spheres.node == original.spheres.node);  // the data moved, not the slots
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    if (std::find(m.spheres.node.begin(), m.spheres.node.end(), v) != m.spheres.node.end()) continue;
    CAPTURE(v);
    REQUIRE(m.nodes.id[v] == original.nodes.id[v]);  // the bin's nodes stay
    REQUIRE(m.nodes.position[v] == original.nodes.position[v]);
  }
  std::vector<std::uint32_t> inverse(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) inverse[order[k]] = static_cast<std::uint32_t>(k);
  gfem::permute_spheres(m, inverse);
  CHECK(m.spheres.id == original.spheres.id);
  CHECK(m.nodes.position == original.nodes.position);
  CHECK(m.nodes.mass == original.nodes.mass);
  CHECK(m.nodes.id == original.nodes.id);
}

TEST_CASE("an order that is not a permutation of the spheres is refused", "[ids]") {
  gfem::Model m = gfem::test::scenario_from(pile_in_planes()).model;
  const std::size_t n = m.spheres.size();
  std::vector<std::uint32_t> repeated = identity(n), short_one = identity(n - 1), out_of_range = identity(n);
  repeated[3] = 4;
  out_of_range[0] = static_cast<std::uint32_t>(n);
  for (const auto* bad : {&repeated, &short_one, &out_of_range})
    CHECK_THROWS_AS(gfem::permute_spheres(m, *bad), std::invalid_argument);
  CHECK(m.spheres.id == gfem::test::scenario_from(pile_in_planes()).model.spheres.id);
}

TEST_CASE("the state hash follows the ids, not the storage", "[ids][determinism]") {
  gfem::Model m = gfem::test::scenario_from(pile_in_planes()).model;
  const std::uint64_t before = gfem::state_hash(m.nodes);
  gfem::permute_spheres(m, order_of(Permutation::random, m.spheres.size()));
  CHECK(gfem::state_hash(m.nodes) == before);
  std::swap(m.nodes.id[m.spheres.node[0]], m.nodes.id[m.spheres.node[1]]);  // two nodes trade names
  CHECK(gfem::state_hash(m.nodes) != before);
}

// Two runs of one scenario to the same step, one of them renumbered: the
// rebuild after it must find every contact's history by key, and since the
// lists are in key order and the gather sums along them, every contact's
// force and every node's total are the same bits; so is every later state.
TEST_CASE("contact history and forces follow the ids when the sphere storage is permuted", "[ids][determinism][detection]") {
  const bool shells = GENERATE(false, true);
  const Permutation kind = GENERATE(Permutation::reverse, Permutation::random);
  CAPTURE(shells, static_cast<int>(kind));
  const gfem::Scenario scenario = gfem::test::scenario_from(shells ? gfem::test::pile_in_shell_bin_toml() : pile_in_planes());
  gfem::Simulation plain = gfem::test::simulation_from(scenario), permuted = gfem::test::simulation_from(scenario);
  for (int n = 0; n < 1800; ++n) {
    plain.step();
    permuted.step();
  }
  const auto& pc = permuted.contacts();
  REQUIRE(with_history(pc.sphere_pairs) > 20);
  REQUIRE(with_history(shells ? pc.facet_contacts.pairs : pc.plane_pairs) > 5);

  const std::uint64_t rebuilds = plain.contacts().rebuild_count;
  plain.renumber_spheres(identity(plain.model().spheres.size()));  // the same rebuild, nothing moved
  permuted.renumber_spheres(order_of(kind, permuted.model().spheres.size()));
  CHECK(snapshots_by_id(permuted.model()) == snapshots_by_id(plain.model()));
  plain.step();
  permuted.step();
  REQUIRE(permuted.contacts().rebuild_count == rebuilds + 1);
  REQUIRE(plain.contacts().rebuild_count == rebuilds + 1);

  check_same_contacts(plain.contacts().sphere_pairs, pc.sphere_pairs);
  check_same_contacts(plain.contacts().plane_pairs, pc.plane_pairs);
  check_same_contacts(plain.contacts().facet_contacts.pairs, pc.facet_contacts.pairs);
  const auto& a = plain.model();
  const auto& b = permuted.model();
  std::vector<std::uint32_t> position_in_b(b.spheres.size());
  for (std::uint32_t i = 0; i < b.spheres.size(); ++i) position_in_b[b.spheres.id[i]] = i;
  for (std::uint32_t i = 0; i < a.spheres.size(); ++i) {
    CAPTURE(a.spheres.id[i]);
    const std::uint32_t va = a.spheres.node[i], vb = b.spheres.node[position_in_b[a.spheres.id[i]]];
    REQUIRE(a.nodes.force[va] == b.nodes.force[vb]);
    REQUIRE(a.nodes.torque[va] == b.nodes.torque[vb]);
  }
  CHECK(a.spheres.id != b.spheres.id);  // the storage did change
  for (int n = 0; n < 300; ++n) {
    plain.step();
    permuted.step();
  }
  CHECK(fmt::format("{:016x}", gfem::state_hash(b.nodes)) == fmt::format("{:016x}", gfem::state_hash(a.nodes)));
}
