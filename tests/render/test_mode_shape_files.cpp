// The modal run's mode-shape files: one .vtu per mode and kind, listed in
// its .pvd by mode number, whose "mode_shape" point data is the
// mass-normalised shape the analysis found, read back with VTK's reader.
#include <catch2/catch.hpp>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <sstream>

#include "../support/modal_scenario.hpp"
#include "../support/program.hpp"
#include "../support/scenarios.hpp"
#include "render/mode_shape_files.hpp"
#include "render/pvd_collection.hpp"
#include "solver/elements/shell_kind.hpp"
#include "solver/elements/tet/tet_kind.hpp"

TEST_CASE("modal run: each mode's shape as a .vtu per kind, in a .pvd by mode number", "[modal][output][vtk]") {
  const gfem::Scenario s = gfem::test::scenario_from(test_scenarios::kPlateAndColumn);
  gfem_test::TempDir dir("modal_vtk");
  std::ostringstream report;
  const gfem::render::VtkModeShapes shapes;
  const gfem::ModalRunSummary run = gfem::run_modal_analysis(s.model, {5, 0.0}, dir.path(), report, &shapes);
  const gfem::ModalAnalysis& a = run.analysis;
  const char* kind = GENERATE("shells", "solids");
  CAPTURE(kind);
  const std::vector<gfem::render::PvdEntry> listed = gfem::render::read_pvd(dir / fmt::format("mode_{}.pvd", kind));
  REQUIRE(listed.size() == 5);
  const bool shells = std::string(kind) == "shells";
  const std::size_t cells = shells ? gfem::shell_elements(s.model).size() : gfem::solid_elements(s.model).size();
  for (std::size_t m = 0; m < listed.size(); ++m) {
    CAPTURE(m);
    CHECK(listed[m].time_s == double(m + 1));
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(listed[m].file.c_str());
    reader->Update();
    REQUIRE(reader->GetErrorCode() == 0);
    vtkUnstructuredGrid* data = reader->GetOutput();
    CHECK(data->GetNumberOfCells() == static_cast<vtkIdType>(cells));
    vtkDataArray* shape = data->GetPointData()->GetArray("mode_shape");
    REQUIRE(shape);
    REQUIRE(shape->GetNumberOfComponents() == 3);
    // Points are the kind's nodes in node order: the shape there, 0 on supports.
    std::vector<std::uint32_t> nodes;
    auto take = [&](const auto& elements) {
      for (const auto& corners : elements.nodes) nodes.insert(nodes.end(), corners.begin(), corners.end());
    };
    if (shells) take(gfem::shell_elements(s.model));
    else take(gfem::solid_elements(s.model));
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    REQUIRE(shape->GetNumberOfTuples() == static_cast<vtkIdType>(nodes.size()));
    double largest_difference = 0.0;
    for (std::size_t p = 0; p < nodes.size(); ++p)
      for (int d = 0; d < 3; ++d) {
        const int u = a.dofs.unknown_of[6 * nodes[p] + static_cast<std::size_t>(d)];
        const double expected = u >= 0 ? a.modes.shapes(u, static_cast<Eigen::Index>(m)) : 0.0;
        largest_difference = std::max(largest_difference, std::abs(shape->GetComponent(static_cast<vtkIdType>(p), d) - expected));
      }
    CHECK(largest_difference == 0.0);
  }
}
