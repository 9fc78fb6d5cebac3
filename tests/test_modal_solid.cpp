// The modal analysis of tetrahedra: a cantilever's and a free-free beam's
// bending pairs against Euler-Bernoulli, (beta_n L)^2 sqrt(E I / (rho A L^4)),
// approached from above as the mesh is refined (constant-strain tetrahedra
// are too stiff in bending); a free block's six rigid modes; effective masses summing to the
// mass that moves; the Lanczos path against the dense solver, and a shift.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>

#include "solver/structure/modal_solve.hpp"
#include "solver/structure/modal_stiffness.hpp"
#include "solver/structure/stiffness_assembly.hpp"
#include "support/modal.hpp"

namespace {

const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};
constexpr double kLength = 1.0, kDepth = 0.1;  // m: L / h = 10, square section

// The beam along x, clamped (all translations) at x = 0, n cubes over the depth.
gfem::Model cantilever(std::size_t n) {
  const double h = kDepth / double(n);
  gfem::test::TetMesh m =
      gfem::test::box_mesh(10 * n, n, n, gfem::Vec3(h, h, h), kSteel, gfem::TetFormulation::linear);
  for (std::size_t k = 0; k <= n; ++k)
    for (std::size_t j = 0; j <= n; ++j) m.nodes.fixed[m.node(0, j, k)] = gfem::kAllDofsFixed;
  return gfem::test::model_of(m);
}

double euler_bernoulli_omega(double beta_l) {
  const double area = kDepth * kDepth, inertia = kDepth * kDepth * kDepth * kDepth / 12.0;
  return beta_l * beta_l * std::sqrt(kSteel.young * inertia / (kSteel.density * area * std::pow(kLength, 4)));
}

}  // namespace

TEST_CASE("modal, tet cantilever: the first two bending pairs approach (beta_n L)^2 sqrt(E I / rho A L^4) from "
          "above", "[modal][tet][validation]") {
  const double expected[2] = {euler_bernoulli_omega(1.875104), euler_bernoulli_omega(4.694091)};
  std::vector<double> previous(4, INFINITY);  // the last mesh's four bending modes
  std::vector<double> error_before(4, INFINITY);
  for (std::size_t n : {1u, 2u, 4u}) {
    const gfem::ModalAnalysis modal = gfem::modal_analysis(cantilever(n), {8, 0.0});
    // A bending mode moves mass across the beam (y, z); torsion and
    // extension do not. The split of the cubes makes the section a little
    // anisotropic, so a pair's two modes bend about oblique axes: the first
    // four such modes are the two pairs.
    std::vector<double> bending;
    for (Eigen::Index k = 0; k < modal.modes.omega_squared.size(); ++k) {
      const double across = std::pow(modal.participation(k, 1), 2) + std::pow(modal.participation(k, 2), 2);
      if (across > 0.02 * modal.mobile_mass[1]) bending.push_back(gfem::signed_omega_rad_s(modal.modes.omega_squared[k]));
    }
    REQUIRE(bending.size() >= 4);
    for (std::size_t mode = 0; mode < 4; ++mode) {
      const double reference = expected[mode / 2];
      CAPTURE(n, mode, bending[mode], reference, bending[mode] / reference - 1.0);
      CHECK(bending[mode] > reference * (mode < 2 ? 0.99 : 0.96));  // less Timoshenko's shear and rotary inertia
      CHECK(bending[mode] < previous[mode]);
      // At least first order in h (halving h more than halves the error).
      const double error = bending[mode] / reference - 1.0;
      CHECK(error < 0.5 * error_before[mode]);
      error_before[mode] = error;
      previous[mode] = bending[mode];
    }
  }
  for (std::size_t mode = 0; mode < 4; ++mode) {
    CAPTURE(mode, previous[mode] / expected[mode / 2] - 1.0);
    CHECK(previous[mode] == Approx(expected[mode / 2]).epsilon(0.18));  // 40 x 4 x 4 cubes: +3 % .. +16 %
  }
}

// The share of a mode's kinetic energy (phi^T M phi = 1) carried by each
// cross-section's mean transverse motion: near 1 for a bending mode (the
// sections translate), near 0 for torsion (they turn about the axis) and
// for extension.
double section_translation_share(const gfem::ModalAnalysis& modal, const gfem::Model& model, Eigen::Index mode,
                                 std::size_t sections) {
  std::vector<double> mass(sections, 0.0), momentum_y(sections, 0.0), momentum_z(sections, 0.0);
  for (int u = 0; u < modal.dofs.count(); ++u) {
    const int full = modal.dofs.full_of[static_cast<std::size_t>(u)];
    const std::size_t node = static_cast<std::size_t>(full / gfem::kNodeDofs);
    const int d = full % gfem::kNodeDofs;
    const std::size_t section =
        static_cast<std::size_t>(std::lround(model.nodes.position[node].x() / kLength * double(sections - 1)));
    const double m = model.nodes.mass[node], phi = modal.modes.shapes(u, mode);
    if (d == 0) mass[section] += m;
    if (d == 1) momentum_y[section] += m * phi;
    if (d == 2) momentum_z[section] += m * phi;
  }
  double share = 0.0;  // sum over sections of (m v_mean^2), v_mean = momentum / mass
  for (std::size_t s = 0; s < sections; ++s)
    share += (momentum_y[s] * momentum_y[s] + momentum_z[s] * momentum_z[s]) / mass[s];
  return share;
}

// Timoshenko's first-order lowering of a bending frequency by shear and
// rotary inertia, 1 - (beta L)^2 (r / L)^2 (1 + E / (kappa G)) / 2, r^2 = I / A,
// kappa = 5/6: the lower bound a converged mesh may not cross.
double timoshenko_factor(double beta_l) {
  const double shear_modulus = kSteel.young / (2.0 * (1.0 + kSteel.poisson));
  const double r2_over_l2 = kDepth * kDepth / 12.0 / (kLength * kLength);
  return 1.0 - 0.5 * beta_l * beta_l * r2_over_l2 * (1.0 + kSteel.young / (5.0 / 6.0 * shear_modulus));
}

TEST_CASE("modal, free-free tet beam: after the six rigid modes, the first two bending pairs converge from "
          "above to (beta_n L)^2 sqrt(E I / rho A L^4), beta_n L = 4.730041, 7.853205, less shear and rotary inertia",
          "[modal][tet][validation]") {
  const double beta_l[2] = {4.730041, 7.853205};
  std::vector<double> previous(4, INFINITY), error_before(4, INFINITY);
  // One cube through the depth mixes torsion into the second pair (the
  // split's anisotropy, their frequencies near each other): two and four.
  for (std::size_t n : {2u, 4u}) {
    const double h = kDepth / double(n);
    const gfem::Model model = gfem::test::model_of(
        gfem::test::box_mesh(10 * n, n, n, gfem::Vec3(h, h, h), kSteel, gfem::TetFormulation::linear));
    const gfem::ModalAnalysis modal = gfem::modal_analysis(model, {13, 0.0});
    const double first_elastic = gfem::signed_omega_rad_s(modal.modes.omega_squared[6]);
    for (Eigen::Index k = 0; k < 6; ++k) {
      CAPTURE(n, k, gfem::signed_omega_rad_s(modal.modes.omega_squared[k]), first_elastic);
      CHECK(std::abs(gfem::signed_omega_rad_s(modal.modes.omega_squared[k])) < 1e-4 * first_elastic);
    }
    std::vector<double> bending;  // the elastic modes whose sections translate
    for (Eigen::Index k = 6; k < modal.modes.omega_squared.size(); ++k) {
      const double share = section_translation_share(modal, model, k, 10 * n + 1);
      CAPTURE(n, k, share, gfem::signed_omega_rad_s(modal.modes.omega_squared[k]));
      CHECK((share > 0.8 || share < 0.05));  // bending, or torsion / extension: nothing between
      if (share > 0.8) bending.push_back(gfem::signed_omega_rad_s(modal.modes.omega_squared[k]));
    }
    REQUIRE(bending.size() >= 4);
    for (std::size_t mode = 0; mode < 4; ++mode) {
      const double reference = euler_bernoulli_omega(beta_l[mode / 2]);
      const double error = bending[mode] / reference - 1.0;
      CAPTURE(n, mode, bending[mode], reference, error, timoshenko_factor(beta_l[mode / 2]));
      CHECK(bending[mode] > reference * timoshenko_factor(beta_l[mode / 2]));
      CHECK(bending[mode] < previous[mode]);
      // At least first order in h, against the shear-corrected value the mesh converges to.
      const double above_timoshenko = bending[mode] / (reference * timoshenko_factor(beta_l[mode / 2])) - 1.0;
      CHECK(above_timoshenko < 0.5 * error_before[mode]);
      previous[mode] = bending[mode];
      error_before[mode] = above_timoshenko;
    }
  }
  for (std::size_t mode = 0; mode < 4; ++mode) {
    CAPTURE(mode, previous[mode] / euler_bernoulli_omega(beta_l[mode / 2]) - 1.0);
    CHECK(previous[mode] == Approx(euler_bernoulli_omega(beta_l[mode / 2])).epsilon(0.15));  // 40 x 4 x 4: -2 % .. +12 %
  }
}

TEST_CASE("modal, free tet block: six rigid modes at zero within round-off, then the elastic ones", "[modal][tet]") {
  const gfem::Model model = gfem::test::model_of(
      gfem::test::box_mesh(4, 3, 2, gfem::Vec3(0.05, 0.05, 0.05), kSteel, gfem::TetFormulation::linear));
  const gfem::ModalAnalysis modal = gfem::modal_analysis(model, {8, 0.0});
  const double first_elastic = gfem::signed_omega_rad_s(modal.modes.omega_squared[6]);
  CHECK(first_elastic > 0.0);
  for (Eigen::Index k = 0; k < 6; ++k) {
    const double omega = gfem::signed_omega_rad_s(modal.modes.omega_squared[k]);
    CAPTURE(k, omega, first_elastic, modal.modes.method);
    CHECK(std::abs(omega) < 1e-4 * first_elastic);
  }
  CHECK(gfem::signed_omega_rad_s(modal.modes.omega_squared[7]) >= first_elastic);
}

TEST_CASE("modal: the effective masses of all the modes sum to the mass that moves, per direction", "[modal]") {
  // A 3 x 2 x 1 block held at its bottom corners' nodes, and a free 3 x 2
  // plate (rotations too): every mode, from the dense solver.
  gfem::test::TetMesh block =
      gfem::test::box_mesh(3, 2, 1, gfem::Vec3(0.1, 0.1, 0.1), kSteel, gfem::TetFormulation::linear);
  block.nodes.fixed[block.node(0, 0, 0)] = gfem::kAllDofsFixed;
  block.nodes.fixed[block.node(3, 2, 0)] = 0x01;  // x only
  const bool plate = GENERATE(false, true);
  const gfem::Model model = plate ? gfem::test::model_of(gfem::test::rectangular_plate(0.3, 0.2, 3, 2, 0.01, kSteel))
                                  : gfem::test::model_of(block);
  const int unknowns = gfem::structural_dofs(model).count();
  const gfem::ModalAnalysis modal = gfem::modal_analysis(model, {unknowns, 0.0});
  REQUIRE(modal.modes.omega_squared.size() == unknowns);
  double supported_mass = 0.0;
  for (std::size_t v = 0; v < model.nodes.size(); ++v)
    if (model.nodes.fixed[v] & 0x01) supported_mass += model.nodes.mass[v];
  for (int d = 0; d < 3; ++d) {
    const double sum = modal.participation.col(d).squaredNorm();
    CAPTURE(plate, d, sum, modal.mobile_mass[d], modal.element_mass_kg);
    CHECK(sum == Approx(modal.mobile_mass[d]).epsilon(1e-10));
  }
  // Along x the held nodes' mass does not move; along y and z only one is held.
  CHECK(modal.mobile_mass[0] == Approx(modal.element_mass_kg - supported_mass).epsilon(1e-12));
}

TEST_CASE("modal: Spectra's shift-invert Lanczos gives the dense solver's lowest modes, and those nearest a shift",
          "[modal]") {
  const gfem::Model model = cantilever(1);
  const gfem::StructuralDofs dofs = gfem::structural_dofs(model);
  const Eigen::SparseMatrix<double> k = gfem::modal_stiffness(model, dofs);
  const Eigen::VectorXd mass = gfem::lumped_mass(model, dofs);
  const gfem::ModalModes all = gfem::solve_modes(k, mass, {dofs.count(), 0.0});
  REQUIRE(all.method.find("dense") != std::string::npos);
  // Lowest six; then the two nearest a frequency between modes 4 and 5 (1-based 5 and 6).
  const double between_hz = 0.5 * (gfem::signed_frequency_hz(all.omega_squared[4]) + gfem::signed_frequency_hz(all.omega_squared[5]));
  const double shift_hz = GENERATE_COPY(0.0, between_hz);
  const gfem::ModalModes lanczos = gfem::solve_modes(k, mass, {shift_hz == 0.0 ? 6 : 2, shift_hz});
  CAPTURE(shift_hz, lanczos.method);
  REQUIRE(lanczos.method.find("Lanczos") != std::string::npos);
  const Eigen::Index first = shift_hz == 0.0 ? 0 : 4;
  for (Eigen::Index m = 0; m < lanczos.omega_squared.size(); ++m) {
    CAPTURE(m, lanczos.omega_squared[m], all.omega_squared[first + m]);
    CHECK(lanczos.omega_squared[m] == Approx(all.omega_squared[first + m]).epsilon(1e-9));
    CHECK(lanczos.shapes.col(m).dot(mass.asDiagonal() * lanczos.shapes.col(m)) == Approx(1.0).epsilon(1e-9));
  }
}

TEST_CASE("modal: a request the solver cannot meet is refused with a ModalSolveError naming why", "[modal]") {
  const gfem::Model model = cantilever(1);
  const gfem::StructuralDofs dofs = gfem::structural_dofs(model);
  const Eigen::SparseMatrix<double> k = gfem::modal_stiffness(model, dofs);
  Eigen::VectorXd mass = gfem::lumped_mass(model, dofs);
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(gfem::solve_modes(k, mass, {0, 0.0}), Contains("0 modes asked for"));
  CHECK_THROWS_WITH(gfem::solve_modes(k, mass, {4, -1.0}), Contains("shift_hz = -1"));
  CHECK_THROWS_WITH(gfem::solve_modes(k, mass, {4, std::numeric_limits<double>::quiet_NaN()}), Contains("must be finite"));
  // Lanczos stopped after one restart (24 modes of a free block need three):
  const gfem::Model block = gfem::test::model_of(
      gfem::test::box_mesh(6, 4, 4, gfem::Vec3(0.05, 0.05, 0.05), kSteel, gfem::TetFormulation::linear));
  CHECK_NOTHROW(gfem::modal_analysis(block, {24, 0.0, 3}));
  CHECK_THROWS_WITH(gfem::modal_analysis(block, {24, 0.0, 1}), Contains("did not converge") && Contains("of 24 modes after"));
  mass[7] = 0.0;
  CHECK_THROWS_AS(gfem::solve_modes(k, mass, {4, 0.0}), gfem::ModalSolveError);
  CHECK_THROWS_WITH(gfem::solve_modes(k, mass, {4, 0.0}), Contains("unknown 7 has mass 0"));
  CHECK_THROWS_WITH(gfem::solve_modes(Eigen::SparseMatrix<double>(0, 0), Eigen::VectorXd(), {4, 0.0}),
                    Contains("no unknowns"));
}
