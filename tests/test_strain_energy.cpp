// The elements' strain energy (Kind::strain_energy, series.csv's
// shell_strain_energy_j and solid_strain_energy_j): a stretched bar holds
// 1/2 F^2 L / (E A), and a bar released from that stretch keeps kinetic plus
// strain energy within the central difference's bound.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "solver/elements/shell_kind.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "support/program.hpp"
#include "support/scenario_texts.hpp"
#include "support/scenarios.hpp"
#include "support/shell.hpp"

namespace {

constexpr double kLength = 1.0;   // m, along z (tets) or x (shells)
constexpr double kWidth = 0.1;    // m
constexpr double kYoung = 2e11;   // Pa
constexpr double kStrain = 1e-6;  // -, the stretch

// A steel bar 0.1 x 0.1 x 1 m of linear tetrahedra (2 x 2 x 20 cubes), its
// base z = 0 pinned when `supported`.
std::string tet_bar_toml(double poisson, bool supported) {
  std::string toml = R"([run]
dt = 1e-7
end_time = 1e-3

[[material]]
name = "steel"
young = 2e11
poisson = )" + std::to_string(poisson) + R"(
density = 7800.0

[[solid_mesh]]
name = "bar"
shape = "box"
material = "steel"
formulation = "linear"
corner = [0.0, 0.0, 0.0]
size = [0.1, 0.1, 1.0]
element_size = 0.05
)";
  if (supported) toml += "\n[[solid_mesh.support]]\nnode_set = \"z0\"\nfix = \"pinned\"\n";
  return toml;
}

// The uniaxial stretch along `axis` (0: x, 2: z) of the given strain: the
// axis stretches by it, the other two contract by nu times it (m).
gfem::Vec3 uniaxial_stretch(const gfem::Vec3& x, int axis, double poisson, double strain) {
  gfem::Vec3 u = -poisson * strain * x;
  u[axis] = strain * x[axis];
  return u;
}

// 1/2 F^2 L / (E A) for the force F = E A strain that holds the stretch (J).
double bar_energy(double area, double strain) {
  const double force = kYoung * area * strain;
  return 0.5 * force * force * kLength / (kYoung * area);
}

}  // namespace

TEST_CASE("strain energy: a stretched bar of tetrahedra holds 1/2 F^2 L / (E A)", "[tet][energy]") {
  const double poisson = GENERATE(0.0, 0.3);
  CAPTURE(poisson);
  gfem::Scenario s = gfem::test::scenario_from(tet_bar_toml(poisson, false));
  for (gfem::Vec3& x : s.model.nodes.position) x += uniaxial_stretch(x, 2, poisson, kStrain);
  gfem::Simulation sim(std::move(s.model), s.run.dt, s.run.skin);
  sim.step();  // the stresses of step 0, at rest in the stretched shape
  REQUIRE_FALSE(sim.report().failed());
  gfem::SynchronisedState state;
  sim.synchronised(state);
  const gfem::Energies e = sim.energies(state);
  const double expected = bar_energy(kWidth * kWidth, kStrain);
  const double measured = e.strain[gfem::kind_index<gfem::TetKind>];
  // The linear tetrahedron holds a uniform strain exactly: only round-off.
  INFO("U = " << measured << " J, 1/2 F^2 L / (E A) = " << expected << " J, error " << measured / expected - 1.0);
  CHECK(std::abs(measured / expected - 1.0) < 1e-9);
  CHECK(e.strain[gfem::kind_index<gfem::ShellKind>] == 0.0);
  CHECK(e.total() == Approx(measured).epsilon(1e-12));  // at rest, no gravity
}

TEST_CASE("strain energy: a stretched shell strip holds 1/2 F^2 L / (E A)", "[shell][energy]") {
  const double poisson = GENERATE(0.0, 0.3);
  const double thickness = 0.01;  // m
  CAPTURE(poisson);
  const gfem::Material steel{"steel", kYoung, poisson, 7800.0};
  gfem::test::ShellMesh m = gfem::test::rectangular_plate(kLength, kWidth, 10, 2, thickness, steel);
  // The resultants are a rate form: one step of dt with the velocity u / dt
  // puts the stretch into them. Its rate is measured on the mid-step shape
  // x - u / 2, whose lengths differ from the reference's by e / 2, so the
  // strain may differ by that much relatively, 5e-7 (measured: 2e-13).
  const double dt = 1e-7;  // s
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    const gfem::Vec3 u = uniaxial_stretch(m.nodes.position[v], 0, poisson, kStrain);
    m.nodes.position[v] += u;
    m.nodes.velocity[v] = u / dt;
  }
  auto& shells = gfem::shell_elements(m);
  gfem::ShellCornerLoads loads;
  loads.resize(shells.size());
  REQUIRE(gfem::shell_internal_forces(shells, m.materials, m.nodes, dt, 0, shells.size(), loads).failed() == 0);
  const double measured = gfem::ShellKind::strain_energy(shells, m.materials, m.nodes.position);
  const double expected = bar_energy(kWidth * thickness, kStrain);
  INFO("U = " << measured << " J, 1/2 F^2 L / (E A) = " << expected << " J, error " << measured / expected - 1.0);
  CHECK(std::abs(measured / expected - 1.0) < 5.0 * kStrain);
}

TEST_CASE("strain energy: a bar of tetrahedra released from its stretch keeps kinetic plus strain energy",
          "[tet][energy]") {
  // nu = 0: the stretch u_z = e z is the static deflection under an end
  // force F = E A e, and the base z = 0 (pinned) does not move in it.
  gfem::Scenario s = gfem::test::scenario_from(tet_bar_toml(0.0, true));
  for (gfem::Vec3& x : s.model.nodes.position) x += uniaxial_stretch(x, 2, 0.0, kStrain);
  // dt a tenth of gfem's: the kind's stable step is a lower bound of the
  // mesh's 2 / omega_max (docs/solids.md), so a_max = omega_max dt <= 0.2.
  const double stable = s.time_step.element_step[gfem::kind_index<gfem::TetKind>];
  const double dt = 0.1 * stable;
  const double a_max = 2.0 * dt / stable;
  gfem::Simulation sim(std::move(s.model), dt, s.run.skin);
  // A little more than one period 4 L / c of the first axial mode.
  const double period = 4.0 * kLength / std::sqrt(kYoung / 7800.0);
  const auto steps = static_cast<std::uint64_t>(1.25 * period / dt);
  gfem::SynchronisedState state;
  double first = 0.0, smallest = INFINITY, largest = 0.0, largest_kinetic = 0.0;
  for (std::uint64_t n = 0; n < steps; ++n) {
    sim.step();
    REQUIRE_FALSE(sim.report().failed());
    sim.synchronised(state);
    const gfem::Energies e = sim.energies(state);
    const double total = e.kinetic_translational + e.strain_total();
    if (n == 0) first = total;
    smallest = std::min(smallest, total);
    largest = std::max(largest, total);
    largest_kinetic = std::max(largest_kinetic, e.kinetic_translational);
  }
  // Each mode of central differences has the synchronised energy between
  // 1 - a^2/4 and 1 of a constant (tests/test_tet_stability.cpp): the total
  // stays within q = 1 - a_max^2/4 and 1/q of the first step's, 1 %.
  const double q = 1.0 - a_max * a_max / 4.0;
  INFO("energy from " << smallest / first << " to " << largest / first << " of the first step's " << first
                      << " J (1/2 F^2 L / (E A) = " << bar_energy(kWidth * kWidth, kStrain) << " J); bounds " << q
                      << " and " << 1.0 / q << "; largest kinetic " << largest_kinetic << " J");
  CHECK(first == Approx(bar_energy(kWidth * kWidth, kStrain)).epsilon(1e-9));
  CHECK(largest <= first / q * (1.0 + 1e-9));
  CHECK(smallest >= first * q * (1.0 - 1e-9));
  // The energy went through the motion: most of it was kinetic at some step.
  CHECK(largest_kinetic > 0.5 * first);
}

TEST_CASE("series.csv: the solids' strain energy and the total energy follow the existing columns", "[tet][energy][cli]") {
  using namespace gfem_test;
  const TempDir dir("strain_series");
  write_file(dir / "column.toml", "[run]\ndt = 1e-4\nend_time = 0.01\ngravity = [0.0, 0.0, -9.81]\n" +
                                      test_scenarios::kRubberColumn);
  const Result r = gfem_test::gfem(dir, "run column.toml --out out --threads 1");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const auto rows = lines_of(read_file(dir / "out" / "series.csv"));
  REQUIRE(rows.size() > 2);
  CHECK(rows[0] ==
        "t,kinetic_translational,kinetic_rotational,potential,contact_elastic,contacts,max_solid_von_mises_pa,"
        "max_solid_von_mises_element,solid_strain_energy_j,total_energy_j");
  double largest_strain = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const std::vector<double> f = fields_of(rows[k]);
    REQUIRE(f.size() == 10);
    CAPTURE(rows[k]);
    // The total is the sum of the energies before it (contacts: a count, not one).
    const double sum = f[1] + f[2] + f[3] + f[4] + f[8];
    CHECK(f[9] == Approx(sum).margin(1e-12 * (std::abs(f[3]) + f[8])));
    largest_strain = std::max(largest_strain, f[8]);
  }
  // The column sags under its weight: the strain energy is not zero.
  CHECK(largest_strain > 0.0);
}

TEST_CASE("strain energy: a clamped shell strip vibrating freely keeps kinetic plus strain energy", "[shell][energy]") {
  // A steel strip 0.25 x 0.05 m, 0.01 m thick, 10 x 2 elements, clamped at
  // x = 0, set moving in its first bending mode's velocity shape; no
  // damping. Its period 2 pi / (1.875^2 sqrt(E t^2 / (12 rho L^4))) = 7.6 ms;
  // 8000 steps of dt (below) run 2.7 ms, past a quarter of it.
  const double length = 0.25;  // m
  const gfem::Material steel{"steel", kYoung, 0.3, 7800.0};
  gfem::test::ShellMesh m = gfem::test::rectangular_plate(length, 0.05, 10, 2, 0.01, steel);
  for (std::size_t v = 0; v < m.nodes.size(); ++v) {
    const double x = m.nodes.position[v].x();
    if (x < 1e-12) m.nodes.fixed[v] = gfem::kAllDofsFixed;
    else m.nodes.velocity[v].z() = 0.01 * (1.0 - std::cos(std::numbers::pi * x / (2.0 * length)));  // m/s
  }
  auto& shells = gfem::shell_elements(m);
  // dt a tenth of the kind's step L_s / c; the one-point element's highest
  // mode is stable to about 0.9 of it (docs/shells.md), so 2 / omega_max >=
  // 0.85 L_s / c (ShellKind::stable_step_fraction) and a_max = omega_max dt <= 0.24.
  const double stable = gfem::shell_stable_time_step(shells, m.materials, m.nodes);
  gfem::UpdateParameters p;
  p.dt = 0.1 * stable;
  const double a_max = 2.0 * p.dt / (0.85 * stable);
  gfem::ShellCornerLoads loads;
  loads.resize(shells.size());
  double first = 0.0, smallest = INFINITY, largest = 0.0, largest_strain = 0.0;
  std::vector<gfem::Vec3> v_before, w_before;
  for (int n = 0; n < 8000; ++n) {
    REQUIRE(gfem::shell_internal_forces(shells, m.materials, m.nodes, p.dt, 0, shells.size(), loads).failed() == 0);
    gfem::test::gather(shells, loads, m.nodes);
    // Strain energy of step n on x(n); kinetic from v(n) = (v(n-1/2) + v(n+1/2)) / 2 (v(0) at n = 0).
    const double strain = gfem::ShellKind::strain_energy(shells, m.materials, m.nodes.position);
    v_before = m.nodes.velocity;
    w_before = m.nodes.angular_velocity;
    p.half_kick = n == 0;
    REQUIRE(gfem::update_nodes(m.nodes, p, 0, m.nodes.size()));
    double kinetic = 0.0;
    for (std::size_t v = 0; v < m.nodes.size(); ++v) {
      const gfem::Vec3 vn = n == 0 ? v_before[v] : 0.5 * (v_before[v] + m.nodes.velocity[v]);
      const gfem::Vec3 wn = n == 0 ? w_before[v] : 0.5 * (w_before[v] + m.nodes.angular_velocity[v]);
      kinetic += 0.5 * m.nodes.mass[v] * vn.squaredNorm() + 0.5 * m.nodes.rotary_inertia[v] * wn.squaredNorm();
    }
    const double total = kinetic + strain;
    if (n == 0) first = total;
    smallest = std::min(smallest, total);
    largest = std::max(largest, total);
    largest_strain = std::max(largest_strain, strain);
  }
  const double q = 1.0 - a_max * a_max / 4.0;
  INFO("energy from " << smallest / first << " to " << largest / first << " of the first step's " << first
                      << " J; bounds " << q << " and " << 1.0 / q << "; largest strain energy " << largest_strain << " J");
  CHECK(largest <= first / q);
  CHECK(smallest >= first * q);
  CHECK(largest_strain > 0.5 * first);  // the strip bent through: most of the energy was strain at some step
}
