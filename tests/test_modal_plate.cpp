// The modal analysis of shells: a simply supported plate against
// omega_mn = pi^2 (m^2/a^2 + n^2/b^2) sqrt(D / (rho t)), converging with the
// mesh; the corner drilling modes kept out of the lowest ones; a free
// plate's six rigid modes.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/structure/modal_solve.hpp"
#include "solver/structure/stiffness_assembly.hpp"
#include "support/modal.hpp"

namespace {

const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};
constexpr double kA = 1.2, kB = 0.8, kT = 0.01;  // m: a/t = 120, thin
constexpr gfem::DofMask bit(int k) { return static_cast<gfem::DofMask>(1u << k); }
enum : int { kUx = 0, kUy = 1, kUz = 2, kRx = 3, kRy = 4 };

// Simple support on all four edges: w and the rotation giving the slope
// along the edge; the edges' in-plane motion held too (no in-plane rigid
// modes; a flat plate's bending does not see it). Drilling free everywhere.
gfem::Model simply_supported_plate(std::size_t nx, std::size_t ny) {
  gfem::test::ShellMesh m = gfem::test::rectangular_plate(kA, kB, nx, ny, kT, kSteel);
  for (std::size_t j = 0; j <= ny; ++j)
    for (std::size_t i = 0; i <= nx; ++i) {
      gfem::DofMask& f = m.nodes.fixed[m.node(i, j)];
      if (i == 0 || i == nx) f |= bit(kUz) | bit(kRx) | bit(kUx) | bit(kUy);
      if (j == 0 || j == ny) f |= bit(kUz) | bit(kRy) | bit(kUx) | bit(kUy);
    }
  return gfem::test::model_of(m);
}

}  // namespace

TEST_CASE("modal, simply supported plate: the lowest six frequencies converge to the closed form",
          "[modal][shell][validation]") {
  const std::vector<double> expected = gfem::test::simply_supported_plate_omegas(kA, kB, kT, kSteel, 6);
  std::vector<double> worst_error;
  for (std::size_t n : {8u, 16u}) {
    const gfem::ModalAnalysis modal = gfem::modal_analysis(simply_supported_plate(3 * n / 2, n), {6, 0.0});
    // The explicit run's lumped rotary inertia m A / 8 per node (A the
    // element area, docs/shells.md) adds J = rho t A / 8 per unit area to the
    // slopes' kinetic energy: omega^2 = K / (rho t + J k^2), k^2 = omega_mn /
    // sqrt(D / rho t), so the mesh's own limit is omega_mn / sqrt(1 + A k^2 / 8),
    // which tends to omega_mn as A = (b / n)^2 goes to 0.
    const double area = (kB / double(n)) * (kB / double(n));
    const double root = std::sqrt(gfem::test::plate_rigidity(kSteel, kT) / (kSteel.density * kT));
    double worst = 0.0;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const double omega = gfem::signed_omega_rad_s(modal.modes.omega_squared[static_cast<Eigen::Index>(k)]);
      const double with_rotary_inertia = expected[k] / std::sqrt(1.0 + area * (expected[k] / root) / 8.0);
      const double error = omega / expected[k] - 1.0;
      CAPTURE(n, k, omega, expected[k], with_rotary_inertia, error, modal.rotational_share[static_cast<Eigen::Index>(k)]);
      CHECK(std::abs(error) < (n == 8 ? 0.12 : 0.035));
      CHECK(omega == Approx(with_rotary_inertia).epsilon(n == 8 ? 0.06 : 0.015));
      worst = std::max(worst, std::abs(error));
    }
    worst_error.push_back(worst);
  }
  // Second order: halving h quarters the error (0.25 would be exact).
  INFO("largest |omega / omega_mn - 1|: " << worst_error[0] << " (12 x 8), " << worst_error[1] << " (24 x 16)");
  CHECK(worst_error[1] < 0.35 * worst_error[0]);
}

TEST_CASE("modal, plate: the static drilling regulariser would put spurious drilling modes lowest; the modal one "
          "does not", "[modal][shell]") {
  const gfem::Model model = simply_supported_plate(12, 8);
  const gfem::StructuralDofs dofs = gfem::structural_dofs(model);
  const Eigen::VectorXd mass = gfem::lumped_mass(model, dofs);
  const double omega_11 = gfem::test::simply_supported_plate_omegas(kA, kB, kT, kSteel, 1)[0];
  // With the static solve's K (1e-6 G t A on each corner's theta_z - omega):
  const gfem::ModalModes static_k = gfem::solve_modes(gfem::unknowns_block(gfem::assemble_stiffness(model), dofs), mass, {6, 0.0});
  const double lowest_static = gfem::signed_omega_rad_s(static_k.omega_squared[0]);
  CAPTURE(lowest_static, omega_11, static_k.method);
  CHECK(lowest_static < 0.9 * omega_11);
  // ... a mode of the corners' rotations about the normal alone:
  const gfem::StructuralDofs& d = dofs;
  double drilling = 0.0;
  for (int u = 0; u < d.count(); ++u)
    if (d.full_of[static_cast<std::size_t>(u)] % 6 == 5) drilling += mass[u] * std::pow(static_k.shapes(u, 0), 2);
  CHECK(drilling > 0.99);
  // With the modal K every one of the lowest ten is a bending mode: little of
  // its modal mass in the rotations, and the first at omega_11.
  const gfem::ModalAnalysis modal = gfem::modal_analysis(model, {10, 0.0});
  for (Eigen::Index k = 0; k < 10; ++k) {
    CAPTURE(k, gfem::signed_omega_rad_s(modal.modes.omega_squared[k]), modal.rotational_share[k]);
    CHECK(modal.rotational_share[k] < 0.5);
  }
  CHECK(gfem::signed_omega_rad_s(modal.modes.omega_squared[0]) == Approx(omega_11).epsilon(0.05));
}

TEST_CASE("modal, free plate: six rigid modes at zero within round-off, then the elastic ones", "[modal][shell]") {
  const gfem::Model model = gfem::test::model_of(gfem::test::rectangular_plate(kA, kB, 9, 6, kT, kSteel));
  const gfem::ModalAnalysis modal = gfem::modal_analysis(model, {9, 0.0});
  const double first_elastic = gfem::signed_omega_rad_s(modal.modes.omega_squared[6]);
  for (Eigen::Index k = 0; k < 6; ++k) {
    const double omega = gfem::signed_omega_rad_s(modal.modes.omega_squared[k]);
    CAPTURE(k, omega, first_elastic);
    CHECK(std::abs(omega) < 1e-4 * first_elastic);
  }
  for (Eigen::Index k = 6; k < 9; ++k) {
    CAPTURE(k, gfem::signed_omega_rad_s(modal.modes.omega_squared[k]), modal.rotational_share[k]);
    CHECK(modal.rotational_share[k] < 0.5);
  }
  // Three of the rigid modes translate: they carry the whole mass along x, y, z.
  for (int d = 0; d < 3; ++d) {
    CAPTURE(d);
    CHECK(modal.participation.col(d).head(6).squaredNorm() == Approx(modal.mobile_mass[d]).epsilon(1e-9));
  }
  CHECK(first_elastic > 0.0);
}
