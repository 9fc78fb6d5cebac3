// bench/compare.sh modal: 20 modes of scenarios/hopper.toml's shells (the
// hopper and the bin, about 33 000 unknowns; the ore carries none), timed
// by stage and printed. Hidden: a benchmark, seconds in Release.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <sstream>

#include "scenarios/scenario.hpp"
#include "solver/structure/modal_solve.hpp"
#include "solver/structure/modal_stiffness.hpp"
#include "solver/structure/stiffness_assembly.hpp"
#include "support/paths.hpp"
#include "support/program.hpp"
#include "tasks/modal_analysis.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_CASE("modal bench: 20 modes of the hopper's shells", "[.][modal_bench]") {
  const gfem::Scenario s = gfem::load_scenario(std::filesystem::path(gfem_test::gfem_source_dir()) / "scenarios/hopper.toml");
  // The stages one by one (what run_modal_analysis does in one call)...
  auto start = std::chrono::steady_clock::now();
  const gfem::StructuralDofs dofs = gfem::structural_dofs(s.model);
  const Eigen::SparseMatrix<double> k = gfem::modal_stiffness(s.model, dofs);
  const Eigen::VectorXd mass = gfem::lumped_mass(s.model, dofs);
  const double assembly_s = seconds_since(start);
  start = std::chrono::steady_clock::now();
  const gfem::ModalModes modes = gfem::solve_modes(k, mass, {20, 0.0});
  const double solve_s = seconds_since(start);
  // ... and the whole run, files and all.
  gfem_test::TempDir dir("modal_bench");
  std::ostringstream report;
  start = std::chrono::steady_clock::now();
  const gfem::ModalRunSummary run = gfem::run_modal_analysis(s.model, {20, 0.0}, dir.path(), report);
  const double run_s = seconds_since(start);
  fmt::print("{}", report.str());
  fmt::print("modal_bench: unknowns {} nonzeros {} | assembly {:.3f} s, eigensolution {:.3f} s | run_modal_analysis "
             "{:.3f} s (of which solve {:.3f} s) | lowest {:.6g} Hz, 20th {:.6g} Hz | {}\n",
             dofs.count(), k.nonZeros(), assembly_s, solve_s, run_s, run.solve_seconds,
             gfem::signed_frequency_hz(modes.omega_squared[0]), gfem::signed_frequency_hz(modes.omega_squared[19]),
             modes.method);
  std::fflush(stdout);
  // Both walls are clamped (top rim, floor edges): no rigid mode, and no
  // spurious drilling mode among the 20.
  CHECK(modes.omega_squared[0] > 0.0);
  for (Eigen::Index m = 0; m < 20; ++m) CHECK(run.analysis.rotational_share[m] < 0.5);
  CHECK((run.analysis.modes.omega_squared - modes.omega_squared).cwiseAbs().maxCoeff() == 0.0);
}
