// The second pass of solid-shell contact (docs/solids.md, "Contact between
// bodies"): a shell's mid-surface nodes against the solids' faces, their
// contact surface half a thickness off. A strip falling edge-on onto a block
// is stopped (and passes through with the pass removed), action equals
// reaction at every step, a strip lying on a block carries its weight, and
// a plate sliding on a block gives the same bits on any thread count and
// after a restart.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "support/solid_contact.hpp"
#include "solver/state_hash.hpp"
#include "support/scenarios.hpp"
#include "tasks/checkpoint.hpp"
#include "tasks/thread_limit.hpp"

namespace {

using namespace gfem::test::solid_contact;
using gfem::Vec3;

// A rubber block 0.04 x 0.04 x 0.02 m (cells of 1 cm) pinned at its base,
// top at z = 0.02; a shell strip of thickness 2 mm (elements of 5 mm). E =
// 1e7 Pa, rho = 1000 kg/m3: c = 100 m/s.
constexpr double kYoung = 1e7, kDensity = 1000.0, kThickness = 0.002, kTop = 0.02;

std::string block_toml() {
  return box_toml("block", Vec3::Zero(), {0.04, 0.04, kTop}, 0.01, Vec3::Zero(),
                  "\n[[solid_mesh.support]]\nnode_set = \"z0\"\nfix = \"pinned\"\n");
}

// The strip stands upright in the plane y = 0.015, between the block's rows
// of nodes (y = 0.01, 0.02: 5 mm off, more than t/2), so that no node of the
// block comes near its facets: only the strip's own nodes can stop it. Its
// lower edge starts 0.5 mm above where its contact surface meets the top.
std::string edge_on_toml(double end_time) {
  return fmt::format("[run]\ndt = 5e-6\nend_time = {}\n", end_time) +
         rubber_toml(kYoung, kDensity, 0.0, 1.0) + block_toml() +
         plate_toml("strip", {0.005, 0.015, kTop + 0.5 * kThickness + 5e-4}, {0.03, 0.0, 0.0}, {0.0, 0.0, 0.01},
                    kThickness, 0.005);
}

void remove_shell_contact_nodes(gfem::ContactNodes& c) {
  gfem::ContactNodes kept;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (gfem::is_shell_contact_node(c, k)) continue;
    kept.node.push_back(c.node[k]);
    kept.body.push_back(c.body[k]);
    kept.material.push_back(c.material[k]);
    kept.penalty_eigenvalue.push_back(c.penalty_eigenvalue[k]);
    kept.half_thickness.push_back(c.half_thickness[k]);
  }
  c = std::move(kept);
}

struct EdgeImpact {
  double lowest_node_z = std::numeric_limits<double>::infinity();  // m, the strip's lowest node, over the run
  double final_velocity = 0.0;   // m/s, the strip's mean vertical velocity at the end
  std::uint32_t shell_node_contacts = 0;  // contacts of the strip's nodes, summed over the steps
  double worst_imbalance = 0.0;  // |sum of all contact forces| / |force on the strip|, worst step
  double strip_mass = 0.0;       // kg
  double edge_stiffness = 0.0;   // N/m, k = m* lambda summed over the strip's nodes in contact, largest step
};

constexpr double kImpactSpeed = 0.5;  // m/s, downwards

EdgeImpact drop_strip_edge_on(bool shell_pass) {
  gfem::Scenario s = gfem::test::scenario_from(edge_on_toml(4e-3));
  if (!shell_pass) remove_shell_contact_nodes(s.model.contact_nodes);
  const Body strip = body_of(s, 0), block = body_of(s, 1);  // shells are read first
  for (std::uint32_t v = strip.first; v < strip.first + strip.count; ++v)
    s.model.nodes.velocity[v] = {0.0, 0.0, -kImpactSpeed};
  gfem::Simulation sim = gfem::test::simulation_from(s);
  EdgeImpact out;
  const auto& cn = sim.model().contact_nodes;
  const std::uint64_t steps = gfem::steps_to_reach(s.run.end_time, s.run.dt);
  while (sim.steps() < steps) {
    sim.step();
    const auto& nodes = sim.model().nodes;
    for (std::uint32_t v = strip.first; v < strip.first + strip.count; ++v)
      out.lowest_node_z = std::min(out.lowest_node_z, nodes.position[v].z());
    const auto& list = sim.contacts().node_contacts;
    double stiffness = 0.0;
    for (std::size_t p = 0; p < list.size(); ++p)
      if (list.pairs.engaged[p] && gfem::is_shell_contact_node(cn, list.pairs.first[p])) {
        ++out.shell_node_contacts;
        const std::uint32_t rank = list.pairs.first[p];
        stiffness += nodes.mass[cn.node[rank]] * cn.penalty_eigenvalue[rank];  // k with m* <= m: an upper bound
      }
    out.edge_stiffness = std::max(out.edge_stiffness, stiffness);
    const Vec3 on_strip = contact_force_on(nodes, strip), on_block = contact_force_on(nodes, block);
    if (on_strip.norm() > 0.0)
      out.worst_imbalance = std::max(out.worst_imbalance, (on_strip + on_block).norm() / on_strip.norm());
  }
  out.strip_mass = mass_of(sim.model().nodes, strip);
  out.final_velocity = momentum_of(sim.model().nodes, strip).z() / out.strip_mass;
  return out;
}

}  // namespace

TEST_CASE("a shell strip falling edge-on onto a block is stopped by its own nodes' contacts", "[solid][shell][contact]") {
  const EdgeImpact with = drop_strip_edge_on(true);
  // The strip's edge meets the top when its nodes are t/2 above it. Stiff in
  // its plane, the strip is a mass M on its edge springs sum k (each k = m*
  // lambda <= m lambda, the block's side of m* is heavy): it sinks about
  // v0 sqrt(M / sum k) into them, far less than t/2, so its nodes stay
  // above the top.
  const double rigid_strip_depth = kImpactSpeed * std::sqrt(with.strip_mass / with.edge_stiffness);
  const double depth = kTop + 0.5 * kThickness - with.lowest_node_z;
  CAPTURE(with.lowest_node_z, depth, rigid_strip_depth, with.final_velocity, with.shell_node_contacts);
  REQUIRE(rigid_strip_depth < 0.5 * kThickness);
  CHECK(with.shell_node_contacts > 0);
  CHECK(depth > 0.5 * rigid_strip_depth);
  CHECK(depth < 1.5 * rigid_strip_depth);
  CHECK(with.lowest_node_z > kTop);
  CHECK(with.final_velocity > 0.0);  // it bounced (e = 1)
}

TEST_CASE("without the shell nodes' pass the same strip cuts into the block unseen", "[solid][shell][contact]") {
  const EdgeImpact without = drop_strip_edge_on(false);
  CAPTURE(without.lowest_node_z, without.final_velocity);
  CHECK(without.shell_node_contacts == 0);
  // Free motion for 4 ms at 0.5 m/s: 2 mm down from 1.5 mm above the top,
  // so its nodes end 0.5 mm inside the block, its lower face 1.5 mm.
  const double expected = kTop + 0.5 * kThickness + 5e-4 - kImpactSpeed * 4e-3;
  CHECK(without.lowest_node_z == Approx(expected).margin(1e-12));
  CHECK(without.lowest_node_z < kTop);
  CHECK(without.final_velocity == Approx(-kImpactSpeed).epsilon(1e-9));
}

TEST_CASE("the forces of shell nodes on solid faces balance at every step", "[solid][shell][contact]") {
  const EdgeImpact with = drop_strip_edge_on(true);
  CAPTURE(with.worst_imbalance);
  CHECK(with.worst_imbalance < 1e-12);
}

namespace {

// A strip 0.03 x 0.01 m lying flat on the block's top, its nodes offset
// from the block's by 2.5 mm in x and y (both passes act: the strip's nodes
// on the block's faces and the block's top nodes on the strip's facets),
// under gravity with mass damping. Its weight M g must come to rest on the
// block.
std::string lying_toml() {
  return "[run]\ndt = 1e-5\nend_time = 0.06\ngravity = [0.0, 0.0, -9.81]\nmass_damping = 200.0\n" +
         rubber_toml(kYoung, kDensity, 0.3, 0.5) + block_toml() +
         plate_toml("strip", {0.0075, 0.0125, kTop + 0.5 * kThickness + 1e-4}, {0.03, 0.0, 0.0},
                    {0.0, 0.01, 0.0}, kThickness, 0.005);
}

}  // namespace

TEST_CASE("a shell strip lying on a block under gravity rests with the reaction equal to its weight",
          "[solid][shell][contact]") {
  const gfem::Scenario s = gfem::test::scenario_from(lying_toml());
  const Body strip = body_of(s, 0);  // shells are read first
  gfem::Simulation sim = gfem::test::simulation_from(s);
  const std::uint64_t steps = gfem::steps_to_reach(s.run.end_time, s.run.dt);
  // The mean contact force over the last 2 ms against the weight: their
  // difference is the strip's momentum change over the window and its mass
  // damping, |mean - M g| <= M (2 v_max / T + alpha v_max).
  constexpr std::uint64_t kWindowSteps = 400;
  Vec3 summed = Vec3::Zero();
  double fastest = 0.0;
  while (sim.steps() < steps) {
    sim.step();
    if (sim.steps() + kWindowSteps < steps) continue;  // (the window's steps only)
    const auto& nodes = sim.model().nodes;
    summed += contact_force_on(nodes, strip);
    for (std::uint32_t v = strip.first; v < strip.first + strip.count; ++v)
      fastest = std::max(fastest, nodes.velocity[v].norm());
  }
  const Vec3 reaction = summed / static_cast<double>(kWindowSteps + 1);
  const auto& nodes = sim.model().nodes;
  const double mass = mass_of(nodes, strip), weight = mass * 9.81;
  const double window = static_cast<double>(kWindowSteps) * s.run.dt;
  const double allowed = mass * (2.0 * fastest / window + s.model.mass_damping * fastest);
  std::uint32_t by_shell_nodes = 0;
  const auto& list = sim.contacts().node_contacts;
  for (std::size_t p = 0; p < list.size(); ++p)
    by_shell_nodes += list.pairs.engaged[p] && gfem::is_shell_contact_node(sim.model().contact_nodes, list.pairs.first[p]);
  CAPTURE(weight, reaction.z(), reaction.x(), reaction.y(), fastest, allowed, by_shell_nodes);
  CHECK(by_shell_nodes > 0);
  REQUIRE(allowed < 1e-2 * weight);  // at rest: the bound is tight
  CHECK(std::abs(reaction.z() - weight) < allowed);
  CHECK(std::abs(reaction.x()) < allowed);
  CHECK(std::abs(reaction.y()) < allowed);
}

namespace {

// A 6 x 6 cm plate of 2 mm elements (961 nodes) falling flat at 0.5 m/s and
// sliding at 0.1 m/s, with friction, onto an 8 x 8 x 2 cm block pinned at
// its base, off its nodes: both passes, tangential history on the shell
// nodes, and enough nodes and contacts that 2 and 4 threads split the
// stages.
gfem::Scenario sliding_plate() {
  gfem::Scenario s = gfem::test::scenario_from(
      "[run]\ndt = 5e-6\nend_time = 1e-3\n" + rubber_toml(kYoung, kDensity, 0.3, 0.5) +
      box_toml("block", Vec3::Zero(), {0.08, 0.08, kTop}, 0.01, Vec3::Zero(),
               "\n[[solid_mesh.support]]\nnode_set = \"z0\"\nfix = \"pinned\"\n") +
      plate_toml("plate", {0.0105, 0.0115, kTop + 0.5 * kThickness + 5e-5}, {0.06, 0.0, 0.0}, {0.0, 0.06, 0.0},
                 kThickness, 0.002));
  const Body plate = body_of(s, 0);
  for (std::uint32_t v = plate.first; v < plate.first + plate.count; ++v) s.model.nodes.velocity[v] = {0.1, 0.0, -0.5};
  return s;
}

std::uint64_t hash_after(gfem::Simulation& sim, std::uint64_t steps, std::uint64_t* shell_contacts = nullptr) {
  std::uint64_t touching = 0;
  while (sim.steps() < steps) {
    sim.step();
    const auto& list = sim.contacts().node_contacts;
    for (std::size_t p = 0; p < list.size(); ++p)
      touching += list.pairs.engaged[p] && gfem::is_shell_contact_node(sim.model().contact_nodes, list.pairs.first[p]);
  }
  if (shell_contacts) *shell_contacts = touching;
  return gfem::state_hash(sim.model().nodes);
}

}  // namespace

TEST_CASE("shell nodes on solid faces give the same state hash on 1, 2 and 4 threads",
          "[solid][shell][contact][determinism]") {
  constexpr std::uint64_t kSteps = 100;  // contact from about step 10
  const gfem::Scenario s = sliding_plate();
  REQUIRE(s.model.nodes.size() > 1024);
  std::uint64_t serial = 0, shell_contacts = 0;
  {
    const gfem::ThreadLimit limit(1);
    gfem::Simulation sim = gfem::test::simulation_from(s);
    serial = hash_after(sim, kSteps, &shell_contacts);
  }
  CAPTURE(shell_contacts);
  REQUIRE(shell_contacts > 1000);
  const int threads = GENERATE(2, 4);
  CAPTURE(threads);
  const gfem::ThreadLimit limit(threads);
  gfem::Simulation sim = gfem::test::simulation_from(s);
  CHECK(fmt::format("{:016x}", hash_after(sim, kSteps)) == fmt::format("{:016x}", serial));
}

TEST_CASE("shell nodes on solid faces resume from a checkpoint to the same bits", "[solid][shell][contact][checkpoint]") {
  constexpr std::uint64_t kRestart = 30, kLast = 100;  // at step 30 the plate presses on the block
  const gfem::Scenario s = sliding_plate();
  gfem::Simulation whole = gfem::test::simulation_from(s);
  const std::uint64_t expected = hash_after(whole, kLast);
  gfem::Simulation first_part = gfem::test::simulation_from(s);
  hash_after(first_part, kRestart);
  std::size_t shell_histories = 0;
  const auto& list = first_part.contacts().node_contacts;
  for (std::size_t p = 0; p < list.size(); ++p)
    shell_histories += list.pairs.engaged[p] && gfem::is_shell_contact_node(s.model.contact_nodes, list.pairs.first[p]) &&
                       list.pairs.history[p].force.squaredNorm() > 0.0;
  CAPTURE(shell_histories);
  REQUIRE(shell_histories > 500);  // sliding shell nodes carry tangential history
  const auto file = std::filesystem::temp_directory_path() / fmt::format("gfem_test_shell_nodes_{}.gfem", ::getpid());
  gfem::CheckpointIdentity identity;
  identity.scenario_crc = s.source_crc;
  gfem::write_checkpoint(file, first_part, identity, {});
  gfem::Simulation resumed = gfem::test::simulation_from(s);
  gfem::restore(resumed, gfem::read_checkpoint(file, identity, s.model));
  std::filesystem::remove(file);
  CHECK(fmt::format("{:016x}", hash_after(resumed, kLast)) == fmt::format("{:016x}", expected));
}

TEST_CASE("a shell node's friction on a solid face has the moment of its face's offset", "[solid][shell][contact]") {
  // The node touches with its face, h = t/2 off the mid-surface along the
  // contact normal n (node towards the face): the force F on it has the
  // moment (h n) x F, zero for the normal part, h |F_t| for the friction.
  const gfem::Scenario s = sliding_plate();
  gfem::Simulation sim = gfem::test::simulation_from(s);
  hash_after(sim, 30);  // pressing and sliding
  const auto& cn = sim.model().contact_nodes;
  const auto& list = sim.contacts().node_contacts;
  std::size_t checked = 0;
  double worst = 0.0;
  for (std::size_t p = 0; p < list.size(); ++p) {
    const std::uint32_t rank = list.pairs.first[p];
    if (!list.pairs.engaged[p] || !gfem::is_shell_contact_node(cn, rank)) continue;
    const gfem::ForceRecord& r = list.pairs.record[p];
    const Vec3 n = list.pairs.history[p].normal;
    const Vec3 tangential = r.force - r.force.dot(n) * n;
    const double h = cn.half_thickness[rank];
    REQUIRE(h == Approx(0.5 * kThickness));
    const Vec3 expected = (h * n).cross(tangential);
    if (tangential.norm() > 0.0) ++checked;
    worst = std::max(worst, (r.torque_first - expected).norm() / (h * r.force.norm()));
  }
  CAPTURE(checked, worst);
  REQUIRE(checked > 500);
  CHECK(worst < 1e-12);
}
