#pragma once
// A modal analysis run (docs/scenarios.md, "Modal analysis"): the natural
// modes of a scenario's shells and tetrahedra (solver/structure/modal_solve.hpp)
// written to its output folder under a dynamic run's folder rules (the lock,
// the manifest: an earlier gfem run's listed files are replaced, nothing
// else is touched), and the table printed.
//
//   DIR/modes.csv   one row per mode: mode, frequency_hz, omega_rad_s,
//                   effective_mass_{x,y,z}_kg, effective_mass_{x,y,z}_fraction
//                   (of the mass that moves along that axis), rotational_share
//   and the mode shapes, through a ModeShapeWriter (render/mode_shape_files.hpp:
//   DIR/mode_shells.pvd, DIR/mode_solids.pvd, DIR/vtk/mode_*_NNNNN.vtu).
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "solver/model.hpp"
#include "solver/structure/modal_solve.hpp"

namespace gfem {

// Writes the mode shapes of an analysis; the VTK writer lives in render/
// (which tasks/ does not link), and a build without it passes none.
class ModeShapeWriter {
 public:
  virtual ~ModeShapeWriter() = default;
  // Every file (relative to the folder) that write may make, for the manifest.
  virtual std::vector<std::string> file_names(const Model& model, std::size_t modes) const = 0;
  // Throws std::runtime_error naming a file it cannot write.
  virtual void write(const std::filesystem::path& dir, const Model& model, const ModalAnalysis& analysis) const = 0;
};

inline constexpr const char* kModesCsvName = "modes.csv";

struct ModalRunSummary {
  ModalAnalysis analysis;
  double solve_seconds = 0.0;  // assembly and eigensolution, wall clock
};

// Solves, then writes modes.csv and (with `shapes`) the mode shapes into
// out_dir, holding its lock (OutputLockError when another run holds it), and
// prints the table and any warning to `report`. Throws ModalSolveError when
// the eigensolver fails (the folder is left as it was),
// std::invalid_argument for a degenerate element, std::runtime_error naming
// a file that cannot be written.
ModalRunSummary run_modal_analysis(const Model& model, const ModalRequest& request,
                                   const std::filesystem::path& out_dir, std::ostream& report,
                                   const ModeShapeWriter* shapes = nullptr);

// The table modes.csv holds (header and rows), as written.
std::string modes_csv_text(const ModalAnalysis& analysis);

}  // namespace gfem
