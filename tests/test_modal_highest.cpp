// gfem check's highest mode: omega_max of the assembled K and the lumped M
// against the dense eigensolver, and the element-wise stable steps below
// 2 / omega_max.
#include <catch2/catch.hpp>

#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "solver/elements/shell_kind.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "solver/structure/highest_mode.hpp"
#include "solver/structure/stiffness_assembly.hpp"
#include "support/modal.hpp"
#include "support/program.hpp"
#include "support/scenario_texts.hpp"
#include "support/scenarios.hpp"

namespace {

const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};

// The largest eigenvalue of M^-1/2 K M^-1/2 from the dense solver.
double dense_highest_omega(const gfem::Model& model) {
  const gfem::StructuralDofs dofs = gfem::structural_dofs(model);
  const Eigen::VectorXd scale = gfem::lumped_mass(model, dofs).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd a =
      scale.asDiagonal() * Eigen::MatrixXd(gfem::unknowns_block(gfem::assemble_stiffness(model), dofs)) * scale.asDiagonal();
  return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff());
}

template <class Kind>
double smallest_element_step(const gfem::Model& model) {
  const auto& arrays = model.elements.of<Kind>();
  double step = INFINITY;
  for (std::size_t e = 0; e < arrays.size(); ++e)
    step = std::min(step, Kind::stable_step(arrays, e, model.materials, model.nodes));
  return step;
}

}  // namespace

TEST_CASE("highest mode: omega_max of a tet block and a shell plate is the dense solver's, and above the element "
          "estimate's 2 / step", "[modal][check]") {
  const bool shells = GENERATE(false, true);
  CAPTURE(shells);
  gfem::test::TetMesh block = gfem::test::box_mesh(3, 2, 2, gfem::Vec3(0.1, 0.07, 0.05), kSteel, gfem::TetFormulation::linear);
  block.nodes.fixed[0] = gfem::kAllDofsFixed;
  const gfem::Model model = shells ? gfem::test::model_of(gfem::test::rectangular_plate(0.4, 0.3, 4, 3, 0.01, kSteel))
                                   : gfem::test::model_of(block);
  const std::optional<gfem::HighestMode> mode = gfem::highest_mode(model, gfem::kCheckHighestModeUnknowns);
  REQUIRE(mode);
  const double dense = dense_highest_omega(model);
  CAPTURE(mode->omega_rad_s, dense, mode->method);
  CHECK(mode->omega_rad_s == Approx(dense).epsilon(1e-5));
  // The element estimate is the element's own bound (about 2 / omega_max of
  // one element; an assembled mesh's omega_max is no higher than its
  // elements' largest): the exact step is at least the kind's fraction of it.
  const double element_step = shells ? smallest_element_step<gfem::ShellKind>(model) : smallest_element_step<gfem::TetKind>(model);
  const double fraction = shells ? gfem::ShellKind::stable_step_fraction : gfem::TetKind::stable_step_fraction;
  CAPTURE(element_step, mode->stable_step_s());
  CHECK(mode->stable_step_s() >= fraction * element_step);
  CHECK_FALSE(gfem::highest_mode(model, 10));  // above the limit: not computed
}

TEST_CASE("gfem check prints the elements' highest frequency and its step against dt and the element estimate",
          "[modal][check][cli]") {
  const std::string toml = "[run]\ndt = 1e-4\nend_time = 0.02\n" + test_scenarios::kRubberColumn;
  const gfem_test::TempDir dir("modal_check");
  gfem_test::write_file(dir / "column.toml", toml);
  const gfem_test::Result r = gfem_test::gfem(dir, "check column.toml");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  const std::optional<gfem::HighestMode> mode =
      gfem::highest_mode(gfem::test::scenario_from(toml).model, gfem::kCheckHighestModeUnknowns);
  REQUIRE(mode);
  CHECK_THAT(r.out, Catch::Matchers::Contains(fmt::format("highest_frequency_hz: {:.6g} (omega_max {:.6g} 1/s",
                                                          mode->omega_rad_s / (2.0 * std::numbers::pi), mode->omega_rad_s)));
  CHECK_THAT(r.out, Catch::Matchers::Contains(fmt::format("highest_mode_step_s: {:.6g} (2 / omega_max, undamped; dt is {:.3g} of it",
                                                          mode->stable_step_s(), 1e-4 / mode->stable_step_s())));
}
