// The off-screen renderer draws what a camera sees: a known scene gives a
// known picture.
#include <catch2/catch.hpp>

#include <cmath>

#include "render/frame_renderer.hpp"

using namespace gfem::render;

namespace {

FrameData one_sphere(double radius_m) {
  FrameData frame;
  frame.time = 0.5;
  ParticleFrame& p = frame.particles;
  p.id = {0};
  p.position = {{0.0, 0.0, 0.0}};
  p.velocity = {{0.0, 0.0, 0.0}};
  p.angular_velocity = {{0.0, 0.0, 0.0}};
  p.radius = {radius_m};
  p.stress = {{}};
  p.contacts = {0};
  p.initial_layer = {0};
  return frame;
}

bool is_background(const std::array<std::uint8_t, 3>& rgb) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(rgb[c] - std::lround(255 * FrameRenderer::kBackground[c])) > 2) return false;
  return true;
}

bool is_red(const std::array<std::uint8_t, 3>& rgb) { return rgb[0] > 100 && rgb[1] < 40 && rgb[2] < 40; }

}  // namespace

TEST_CASE("a red sphere on the camera's axis renders as a disc of its projected radius", "[render]") {
  const double view_angle_deg = GENERATE(30.0, 45.0);
  const double distance_m = GENERATE(1.0, 2.5);
  const double radius_m = 0.1;
  FrameStyle style;
  style.width = 640;
  style.height = 480;
  style.particle_colour = gfem::ParticleColouring::uniform;
  style.uniform_colour = {1.0, 0.0, 0.0};
  style.annotate = false;
  const ExplicitCamera camera{{0.0, 0.0, distance_m}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, view_angle_deg};
  FrameRenderer renderer(style, camera);
  const Image image = renderer.draw(one_sphere(radius_m));
  REQUIRE(image.width == style.width);
  REQUIRE(image.height == style.height);

  // The silhouette of a sphere seen from distance d subtends asin(r / d);
  // the vertical view angle spans the image's height.
  const double half_view = 0.5 * view_angle_deg * M_PI / 180.0;
  const double expected_px = 0.5 * style.height * std::tan(std::asin(radius_m / distance_m)) / std::tan(half_view);
  CAPTURE(view_angle_deg, distance_m, expected_px);

  CHECK(is_background(image.pixel(0, 0)));
  CHECK(is_background(image.pixel(image.width - 1, 0)));
  CHECK(is_background(image.pixel(0, image.height - 1)));
  CHECK(is_background(image.pixel(image.width - 1, image.height - 1)));
  const int cx = image.width / 2, cy = image.height / 2;
  CHECK(is_red(image.pixel(cx, cy)));

  // The silhouette's radius along the row and the column through the centre.
  int left = cx, right = cx, top = cy, bottom = cy;
  while (left > 0 && !is_background(image.pixel(left - 1, cy))) --left;
  while (right < image.width - 1 && !is_background(image.pixel(right + 1, cy))) ++right;
  while (top > 0 && !is_background(image.pixel(cx, top - 1))) --top;
  while (bottom < image.height - 1 && !is_background(image.pixel(cx, bottom + 1))) ++bottom;
  const double horizontal_px = 0.5 * (right - left + 1);
  const double vertical_px = 0.5 * (bottom - top + 1);
  CAPTURE(horizontal_px, vertical_px);
  CHECK(std::abs(horizontal_px - expected_px) <= 2.0);
  CHECK(std::abs(vertical_px - expected_px) <= 2.0);
}

TEST_CASE("a fitted camera keeps the whole scene in the frame", "[render]") {
  const gfem::CameraSettings settings;  // the default oblique view
  const Point3 lo{-0.5, -0.5, 0.0}, hi{0.5, 0.5, 1.2};
  const ExplicitCamera camera = fit_camera(settings, {0.0, 0.0, 1.0}, lo, hi, 16.0 / 9.0);
  // Every corner of the box lies inside the view cone: its angle from the
  // line of sight is under half the vertical view angle.
  const Point3 axis{camera.focal_point[0] - camera.position[0], camera.focal_point[1] - camera.position[1],
                    camera.focal_point[2] - camera.position[2]};
  const double axis_length = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (int corner = 0; corner < 8; ++corner) {
    const Point3 x{corner & 1 ? hi[0] : lo[0], corner & 2 ? hi[1] : lo[1], corner & 4 ? hi[2] : lo[2]};
    const Point3 to{x[0] - camera.position[0], x[1] - camera.position[1], x[2] - camera.position[2]};
    const double to_length = std::sqrt(to[0] * to[0] + to[1] * to[1] + to[2] * to[2]);
    const double angle_deg =
        std::acos((to[0] * axis[0] + to[1] * axis[1] + to[2] * axis[2]) / (to_length * axis_length)) * 180.0 / M_PI;
    CAPTURE(corner, angle_deg);
    CHECK(angle_deg <= 0.5 * camera.view_angle_deg + 1e-9);
  }
}
