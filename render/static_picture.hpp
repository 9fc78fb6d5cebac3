#pragma once
// The picture of a static analysis's solution (docs/scenarios.md, "A
// picture of the solution"): the walls and solids drawn at X + s u, s the
// displacements' scale, coloured by their von Mises stress, with the look
// of a dynamic run's frames ([output]).
#include <vector>

#include "render/frame_data.hpp"
#include "render/frame_renderer.hpp"
#include "scenarios/output_settings.hpp"
#include "solver/model.hpp"

namespace gfem::render {

// Automatic scale: the largest displacement drawn as this fraction of the
// undeformed structure's diagonal (never less than the true size).
inline constexpr double kDrawnDisplacementFraction = 0.05;

struct StaticPicture {
  FrameData frame;
  FrameStyle style;
  ExplicitCamera camera;
  double scale = 1.0;  // the displacements drawn times this
};

// The displacement's scale: `requested` when > 0, otherwise the automatic one
// for the largest |u| against the undeformed structure's diagonal (m).
double static_picture_scale(double requested, double largest_displacement_m, double diagonal_m);

// undeformed: the scenario's model; solved: the same with the solution's
// element states (stresses); displacement: per node, m.
StaticPicture static_picture(const Model& undeformed, const Model& solved, const std::vector<Vec3>& displacement,
                             const OutputSettings& look);

}  // namespace gfem::render
