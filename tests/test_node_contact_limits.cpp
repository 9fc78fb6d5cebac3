// Node-to-surface contacts in the energy sums and their failure
// (docs/solids.md, "Contact between bodies"): an elastic block bouncing on
// a plane conserves its total energy within the explicit step's error, and
// a node driven through a solid's face ends the run naming it.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "support/program.hpp"
#include "support/solid_contact.hpp"
#include "solver/elements/tet/tet_kernel.hpp"
#include "support/scenarios.hpp"
#include "tasks/failure_report.hpp"

namespace {

using namespace gfem::test::solid_contact;
using gfem::Vec3;
using Catch::Matchers::Contains;

constexpr double kYoung = 1e7, kDensity = 1000.0, kGravity = 9.81;

// A 2 x 2 x 2 cm block of 1 cm cells, the linear formulation (its strain
// energy is the exact potential of its forces), falling at 0.5 m/s from
// 0.2 mm onto the plane z = 0 under gravity; no damping (e = 1), no friction.
std::string bouncing_block_toml() {
  return "[run]\ndt = 1e-6\nend_time = 2e-3\ngravity = [0.0, 0.0, -9.81]\n" +
         rubber_toml(kYoung, kDensity, 0.0, 1.0) +
         "\n[[plane]]\nmaterial = \"rubber\"\npoint = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n" +
         box_toml("block", {0.0, 0.0, 2e-4}, {0.02, 0.02, 0.02}, 0.01, {0.0, 0.0, -0.5}, "formulation = \"linear\"\n");
}

}  // namespace

TEST_CASE("an elastic block bouncing on a plane keeps its total energy, the node contacts' springs included",
          "[solid][contact][energy]") {
  gfem::Scenario s = gfem::test::scenario_from(bouncing_block_toml());
  // The highest frequency of the block with its contact springs (Weyl, as
  // the stable-step check): omega_max^2 = lambda_mesh + lambda_contact. At
  // dt = 0.1 (2 / omega_max) the central difference's energy error is of
  // order (omega_max dt)^2 = 0.04 of the energy in motion (kinetic at the
  // impact); that is the bound.
  double smallest_step = std::numeric_limits<double>::infinity();
  const auto& tets = gfem::solid_elements(s.model);
  for (std::size_t e = 0; e < tets.size(); ++e)
    smallest_step = std::min(smallest_step, gfem::tet_element_stable_step(tets, e, s.model.materials, s.model.nodes));
  const double omega_max =
      std::sqrt(4.0 / (smallest_step * smallest_step) + gfem::contact_penalty_eigenvalue(s.model.contact_nodes));
  const double dt = 0.1 * 2.0 / omega_max;
  gfem::Simulation sim(std::move(s.model), dt, s.run.skin);
  gfem::SynchronisedState state;
  const auto total_energy = [&](double& contact_elastic) {
    sim.synchronised(state);
    const gfem::Energies e = sim.energies(state);
    contact_elastic = e.contact_elastic;
    return e.total();  // the tetrahedra's strain energy included
  };
  sim.step();
  double contact = 0.0;
  const double initial = total_energy(contact);
  const double mass = mass_of(sim.model().nodes, {0, static_cast<std::uint32_t>(sim.model().nodes.size())});
  const double impact_speed = std::sqrt(0.25 + 2.0 * kGravity * 2e-4);
  const double bound = std::pow(omega_max * dt, 2) * 0.5 * mass * impact_speed * impact_speed;
  double worst = 0.0, largest_contact_energy = 0.0, worst_without_contacts = 0.0;
  bool rebounded = false;
  const std::uint64_t steps = static_cast<std::uint64_t>(std::ceil(2e-3 / dt));
  while (sim.steps() < steps) {
    sim.step();
    const double total = total_energy(contact);
    worst = std::max(worst, std::abs(total - initial));
    worst_without_contacts = std::max(worst_without_contacts, std::abs(total - contact - initial));
    largest_contact_energy = std::max(largest_contact_energy, contact);
    rebounded = rebounded || (sim.report().node_contacts.touching == 0 && largest_contact_energy > 0.0 &&
                              momentum_of(sim.model().nodes, {0, static_cast<std::uint32_t>(sim.model().nodes.size())}).z() > 0.0);
  }
  CAPTURE(dt, omega_max * dt, bound, worst, worst / bound, largest_contact_energy, worst_without_contacts);
  REQUIRE(rebounded);  // the run went through the whole contact
  CHECK(worst < bound);
  // The springs' energy matters: leaving it out breaks the same bound.
  CHECK(worst_without_contacts > bound);
}

namespace {

// A 2 x 2 x 1 cm block of 1 cm cells driven at v onto a pinned 4 x 4 x 2 cm
// one, off its nodes. The faces' longest edge is a cell's diagonal, L =
// sqrt(2) cm; at v dt = 0.3 L a node that crosses a face is deeper than
// L / 2 by its third step behind it (the penalty takes about 5 % of v a
// step at that depth): through the face.
constexpr double kCell = 0.01, kFastDt = 5e-6;
const double kFastSpeed = 0.3 * std::sqrt(2.0) * kCell / kFastDt;  // 849 m/s

std::string fast_impact_toml(double speed) {
  return fmt::format("[run]\ndt = {}\nend_time = 2e-4\n", kFastDt) + rubber_toml(kYoung, kDensity, 0.0, 1.0) +
         box_toml("base", Vec3::Zero(), {0.04, 0.04, 0.02}, kCell, Vec3::Zero(),
                  "\n[[solid_mesh.support]]\nnode_set = \"z0\"\nfix = \"pinned\"\n") +
         box_toml("bullet", {0.0105, 0.0115, 0.0201}, {0.02, 0.02, 0.01}, kCell, {0.0, 0.0, -speed});
}

}  // namespace

TEST_CASE("a node driven through a solid's face fails the step, naming the node and the face",
          "[solid][contact][failure]") {
  gfem::Scenario s = gfem::test::scenario_from(fast_impact_toml(kFastSpeed));
  gfem::Simulation sim = gfem::test::simulation_from(s);
  // The bullet reaches the top after 1e-4 m / v, well within 10 steps.
  while (sim.steps() < 10 && !sim.report().failed()) sim.step();
  REQUIRE(sim.report().failed());
  const gfem::FailureRecord& f = sim.report().node_contacts.first_failure;
  CHECK(f.kind == gfem::FailureKind::node_through_face);
  CHECK(f.value > f.limit);
  CHECK(f.limit == Approx(0.5 * std::sqrt(2.0) * kCell).epsilon(1e-6));
  // Either body's nodes may go through the other's face (both passes):
  // the base's top nodes through the bullet's lower faces, or the reverse.
  const auto& cn = sim.model().contact_nodes;
  const auto rank = std::find(cn.node.begin(), cn.node.end(), f.index) - cn.node.begin();
  REQUIRE(rank < static_cast<std::ptrdiff_t>(cn.size()));
  CHECK(sim.model().facets.body[f.other] != gfem::kNoBody);
  CHECK(sim.model().facets.body[f.other] != cn.body[rank]);
  const std::string text = sim.describe_failure();
  CAPTURE(text);
  CHECK_THAT(text, Contains(fmt::format("node {} ", f.index)) && Contains(fmt::format("through face {} ", f.other)) &&
                       Contains("[[solid_mesh]] #1") && Contains("step "));
}

TEST_CASE("the same block at 1 m/s touches without failing", "[solid][contact][failure]") {
  // Penalty depth about v / sqrt(lambda): hundredths of a millimetre, far from L / 2.
  gfem::Scenario s = gfem::test::scenario_from(fast_impact_toml(1.0));
  gfem::Simulation sim = gfem::test::simulation_from(s);
  std::uint32_t touching = 0;
  while (sim.steps() < 60 && !sim.report().failed()) {
    sim.step();
    touching = std::max(touching, sim.report().node_contacts.touching);
  }
  CHECK_FALSE(sim.report().failed());
  CHECK(touching > 0);
}

TEST_CASE("gfem run ends with exit 3 when a node goes through a face", "[solid][contact][failure][cli]") {
  const gfem_test::TempDir dir("node_through_face");
  gfem_test::write_file(dir / "impact.toml", fast_impact_toml(kFastSpeed));
  const gfem_test::Result r = gfem_test::gfem(dir, "run impact.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 3);
  CHECK_THAT(r.err, Contains("has gone") && Contains("through face") && Contains("step "));
}
