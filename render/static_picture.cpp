#include "render/static_picture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "render/frame_capture.hpp"

namespace gfem::render {

double static_picture_scale(double requested, double largest_displacement_m, double diagonal_m) {
  if (requested > 0.0) return requested;
  if (!(largest_displacement_m > 0.0)) return 1.0;
  return std::max(1.0, kDrawnDisplacementFraction * diagonal_m / largest_displacement_m);
}

namespace {

FrameData structure_at(const FrameCapture& capture, const Model& model, const std::vector<Vec3>& displacement,
                       double scale) {
  SynchronisedState state;
  state.position = model.nodes.position;
  for (std::size_t v = 0; v < state.position.size(); ++v) state.position[v] += scale * displacement[v];
  state.velocity.assign(state.position.size(), Vec3::Zero());
  state.angular_velocity = state.velocity;
  FrameData frame;
  capture.capture_structure(model, state, frame);
  return frame;
}

double diagonal(const std::pair<Point3, Point3>& bounds) {
  const auto& [lo, hi] = bounds;
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

}  // namespace

StaticPicture static_picture(const Model& undeformed, const Model& solved, const std::vector<Vec3>& displacement,
                             const OutputSettings& look) {
  const FrameCapture capture(undeformed, undeformed.gravity, false);
  double largest = 0.0;  // m, over the element nodes the picture shows
  const FrameData at_rest = structure_at(capture, solved, displacement, 0.0);
  for (const Vec3& u : displacement) largest = std::max(largest, u.norm());
  StaticPicture p;
  p.scale = static_picture_scale(look.deformation_scale, largest, diagonal(scene_bounds(at_rest)));
  p.frame = structure_at(capture, solved, displacement, p.scale);
  p.frame.caption = fmt::format("static solution, displacements x {:.3g}", p.scale);
  p.style.width = look.frame_width;
  p.style.height = look.frame_height;
  p.style.wall_colour = look.wall_colour;
  p.style.wall_opacity = look.wall_opacity;
  const Vec3& g = undeformed.gravity;
  const Point3 up = g.norm() > 0.0 ? Point3{-g.x() / g.norm(), -g.y() / g.norm(), -g.z() / g.norm()}
                                   : Point3{0.0, 0.0, 1.0};
  const auto [lo, hi] = scene_bounds(p.frame);
  p.camera = fit_camera(look.camera, up, lo, hi, static_cast<double>(look.frame_width) / look.frame_height);
  return p;
}

}  // namespace gfem::render
