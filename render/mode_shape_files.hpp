#pragma once
// The mode shapes of a modal analysis as VTK files for ParaView
// (tasks/modal_analysis.hpp's ModeShapeWriter), written with the dynamic
// run's data sets and writers (render/vtk_datasets.hpp, vtk_files.hpp):
//   DIR/mode_shells.pvd            the shells' modes, "timestep" = mode number (1, 2, ...)
//   DIR/vtk/mode_shells_NNNNN.vtu  one per mode: the shell quads on the nodes'
//                                  present positions, point data "mode_shape"
//                                  (3: the translations of the mass-normalised
//                                  phi, m per sqrt(kg); 0 on supports)
//   DIR/mode_solids.pvd, DIR/vtk/mode_solids_NNNNN.vtu   the same for the tetrahedra
// each only when the model has elements of that kind. NNNNN is the mode
// number. ParaView's "Warp By Vector" on mode_shape, scaled, draws a mode.
#include "tasks/modal_analysis.hpp"

namespace gfem::render {

class VtkModeShapes final : public ModeShapeWriter {
 public:
  std::vector<std::string> file_names(const Model& model, std::size_t modes) const override;
  void write(const std::filesystem::path& dir, const Model& model, const ModalAnalysis& analysis) const override;
};

}  // namespace gfem::render
