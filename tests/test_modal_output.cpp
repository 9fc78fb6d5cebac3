// The modal run's outputs: modes.csv as the analysis found the modes, the
// printed table, and the output folder's rules (a second run replaces its
// own files and keeps the user's).
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "support/modal_scenario.hpp"
#include "support/program.hpp"
#include "support/scenarios.hpp"
#include "tasks/modal_analysis.hpp"
#include "tasks/output_manifest.hpp"

namespace {

std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_CASE("modal run: modes.csv holds each mode's frequency and effective masses as found", "[modal][output]") {
  const gfem::Scenario s = gfem::test::scenario_from(test_scenarios::kPlateAndColumn);
  gfem_test::TempDir dir("modal_csv");
  std::ostringstream report;
  const gfem::ModalRunSummary run = gfem::run_modal_analysis(s.model, {8, 0.0}, dir.path(), report);
  const auto rows = csv_rows(dir / "modes.csv");
  REQUIRE(rows.size() == 9);
  CHECK(rows[0].size() == 10);
  CHECK(rows[0][1] == "frequency_hz");
  const gfem::ModalAnalysis& a = run.analysis;
  for (int k = 0; k < 8; ++k) {
    const auto& row = rows[static_cast<std::size_t>(k + 1)];
    CAPTURE(k, row[1]);
    REQUIRE(row.size() == 10);
    CHECK(std::stoi(row[0]) == k + 1);
    CHECK(std::stod(row[1]) == gfem::signed_frequency_hz(a.modes.omega_squared[k]));
    for (int d = 0; d < 3; ++d) {
      const double mass = a.participation(k, d) * a.participation(k, d);
      CHECK(std::stod(row[static_cast<std::size_t>(3 + d)]) == Approx(mass).epsilon(1e-15));
      CHECK(std::stod(row[static_cast<std::size_t>(6 + d)]) == Approx(mass / a.mobile_mass[d]).epsilon(1e-15));
    }
  }
  // The column keeps three rigid modes (x, y, the turn about z): lowest, at 0.
  CHECK(std::abs(std::stod(rows[3][1])) < 1e-4 * std::stod(rows[4][1]));
  CHECK(report.str().find("modal analysis: 8 modes of") != std::string::npos);
  CHECK(report.str().find("sum of the effective masses") != std::string::npos);
}

TEST_CASE("modal run: a second run into the folder replaces its own files and keeps the user's", "[modal][output]") {
  const gfem::Scenario s = gfem::test::scenario_from(test_scenarios::kPlateAndColumn);
  gfem_test::TempDir dir("modal_folder");
  gfem_test::write_file(dir / "notes.txt", "mine\n");
  std::ostringstream report;
  gfem::run_modal_analysis(s.model, {4, 0.0}, dir.path(), report);
  const auto manifest = gfem::read_output_manifest(dir.path());
  REQUIRE(manifest);
  CHECK(manifest->lists("modes.csv"));
  CHECK_FALSE(manifest->lists("notes.txt"));
  CHECK(gfem::is_gfem_output_name("modes.csv"));
  CHECK(gfem::is_gfem_output_name("vtk/mode_shells_00003.vtu"));
  CHECK(gfem::is_gfem_output_name("mode_solids.pvd"));
  gfem::run_modal_analysis(s.model, {6, 0.0}, dir.path(), report);
  CHECK(csv_rows(dir / "modes.csv").size() == 7);
  std::ifstream notes(dir / "notes.txt");
  std::string text;
  std::getline(notes, text);
  CHECK(text == "mine");
}

TEST_CASE("modal run: a failed solve leaves the folder as it was", "[modal][output]") {
  const gfem::Scenario s = gfem::test::scenario_from(test_scenarios::kPlateAndColumn);
  gfem_test::TempDir dir("modal_failed");
  std::ostringstream report;
  CHECK_THROWS_AS(gfem::run_modal_analysis(s.model, {0, 0.0}, dir.path(), report), gfem::ModalSolveError);
  CHECK_FALSE(std::filesystem::exists(dir / "modes.csv"));
  CHECK_FALSE(gfem::read_output_manifest(dir.path()));
}

TEST_CASE("modal run: the same model gives the same bits, run after run", "[modal][output][determinism]") {
  const gfem::Scenario s = gfem::test::scenario_from(test_scenarios::kPlateAndColumn);
  const gfem::ModalAnalysis first = gfem::modal_analysis(s.model, {6, 0.0});
  const gfem::ModalAnalysis second = gfem::modal_analysis(s.model, {6, 0.0});
  CHECK(gfem::modes_csv_text(first) == gfem::modes_csv_text(second));
  CHECK((first.modes.shapes.array() == second.modes.shapes.array()).all());
}
