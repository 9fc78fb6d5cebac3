#pragma once
// Copies of the model for frames and VTK files (render/frame_data.hpp),
// taken between steps on the run's thread. What never changes (which nodes
// are wall points, which facet is which shell element, the initial layers
// and wall positions) is worked out once, from the model as the scenario
// built it: so a run resumed from a checkpoint colours its layers and
// measures its wall displacements from the same start.
#include <array>
#include <cstdint>
#include <vector>

#include "render/frame_data.hpp"
#include "solver/model.hpp"
#include "tasks/simulation.hpp"

namespace gfem::render {

// Layers of the initial packing: spheres sorted by their height against
// gravity (+z without gravity); a new layer starts where the height jumps by
// more than half the smaller radius. A close-packed block gives its layers; a
// loose pour, bands of about a diameter.
std::vector<std::uint32_t> initial_layers(const Model& model, const Vec3& gravity);

class FrameCapture {
 public:
  FrameCapture(const Model& initial_model, const Vec3& gravity, bool with_contacts);

  FrameData capture(const Simulation& sim, const SynchronisedState& state, std::uint64_t step) const;
  // The walls and solids alone (frame.walls, frame.solids), from a model and
  // positions that no run stepped: a static analysis's deformed shape.
  void capture_structure(const Model& model, const SynchronisedState& state, FrameData& frame) const;
  std::uint32_t layer_count() const { return layer_count_; }

 private:
  void capture_solids(const Model& model, const SynchronisedState& state, SolidFrame& out) const;

  bool with_contacts_;
  std::vector<std::uint32_t> layer_;
  std::uint32_t layer_count_ = 0;
  std::vector<std::uint32_t> wall_node_;  // wall point -> node
  std::vector<Point3> wall_start_;        // wall point -> initial position, m
  std::vector<std::array<std::uint32_t, 4>> wall_cell_;
  std::vector<std::uint32_t> cell_element_;  // wall cell -> shell element, or kNoCorner for a rigid facet
  std::vector<std::uint32_t> solid_node_;    // solid point -> node
  std::vector<Point3> solid_start_;          // solid point -> initial position X, m
  std::vector<std::array<std::uint32_t, 4>> solid_cell_;  // tetrahedron -> its corners' solid points
};

// Whether each facet of the model is a face of one of its tetrahedra (a
// solid's boundary triangle): those are drawn and written with the solid,
// not as walls.
std::vector<bool> solid_facets(const Model& model);

}  // namespace gfem::render
