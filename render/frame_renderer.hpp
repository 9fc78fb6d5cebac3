#pragma once
// Draws frames of a run off-screen (OSMesa, llvmpipe) with VTK and writes
// them as PNG files.
//
// Spheres are impostors (vtkOpenGLSphereMapper: one quad per sphere, the
// sphere's silhouette and shading computed per pixel), so a frame of 10^4
// spheres costs a few hundred thousand pixels, not 10^6 triangles. The VTK
// pipeline is built once and its arrays are refilled in place per frame.
// Walls are drawn semi-transparent so that the particles inside stay
// visible; solids (their boundary triangles, render/solid_surface.hpp) are
// opaque bodies. Planes are drawn as semi-transparent square patches around
// the scene (plane_patches), in a colour of their own. With WallColouring::von_mises walls and solids share one
// scale, each solid face showing its tetrahedron's von Mises stress. A FrameRenderer owns an OpenGL context: create and use it on one
// thread only.
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "render/frame_data.hpp"
#include "scenarios/output_settings.hpp"

namespace gfem::render {

struct FrameStyle {
  int width = 1920, height = 1080;  // pixels
  ParticleColouring particle_colour = ParticleColouring::speed;
  WallColouring wall_colour = WallColouring::plain;
  double wall_opacity = 0.3;
  Point3 uniform_colour{0.72, 0.45, 0.22};  // RGB 0..1, for ParticleColouring::uniform
  double speed_range = 5.0;                 // m/s: the top of the speed colour scale
  std::uint32_t layer_count = 1;            // initial layers, for ParticleColouring::layer
  bool annotate = true;                     // the time and the colour legends
};

// A camera given in full, e.g. by a test that knows what it should see.
struct ExplicitCamera {
  Point3 position;     // m
  Point3 focal_point;  // m
  Point3 up;
  double view_angle_deg = 30.0;  // vertical
};

// The camera of CameraSettings, fitted to a scene's bounds: the whole box is
// in view, looking along `direction`, then zoomed.
ExplicitCamera fit_camera(const CameraSettings& settings, const Point3& default_up, const Point3& bounds_min,
                          const Point3& bounds_max, double aspect_ratio);

// Bounds of a frame's particles and walls (m).
std::pair<Point3, Point3> scene_bounds(const FrameData& frame);

// The square each plane of the frame is drawn as: centred on the foot of
// the scene's centre (scene_bounds) on the plane, 1.2 times the scene's
// diagonal wide, so that it lies under everything the camera was fitted
// to; corners counter-clockwise about the plane's normal (m).
std::vector<std::array<Point3, 4>> plane_patches(const FrameData& frame);

// RGB pixels, row 0 at the top.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  std::array<std::uint8_t, 3> pixel(int x, int y) const {
    const std::size_t k = 3 * (static_cast<std::size_t>(y) * width + x);
    return {rgb[k], rgb[k + 1], rgb[k + 2]};
  }
};

class FrameRenderer {
 public:
  // Throws std::runtime_error if no OpenGL context can be made.
  FrameRenderer(const FrameStyle& style, const ExplicitCamera& camera);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  Image draw(const FrameData& frame);
  // Draws and writes a PNG, atomically (tasks/atomic_file.hpp); throws
  // std::runtime_error naming the file on failure.
  void draw_png(const FrameData& frame, const std::filesystem::path& png);

  static constexpr std::array<double, 3> kBackground{1.0, 1.0, 1.0};
  static constexpr std::array<double, 3> kSolidColour{0.80, 0.70, 0.52};  // RGB 0..1, solids not coloured by stress
  static constexpr std::array<double, 3> kPlaneColour{0.62, 0.58, 0.50};  // RGB 0..1, the planes' patches

 private:
  struct Scene;
  void update(const FrameData& frame);
  double update_solids(const SolidFrame& solids);  // returns the largest von Mises stress, MPa
  void update_planes(const FrameData& frame);
  void clip_to(const FrameData& frame);
  std::unique_ptr<Scene> scene_;
};

// The top of the speed scale for a scene: the speed of a free fall through
// its height along gravity (m/s), or 1 m/s without gravity.
double free_fall_speed(const Point3& gravity, const Point3& bounds_min, const Point3& bounds_max);

}  // namespace gfem::render
