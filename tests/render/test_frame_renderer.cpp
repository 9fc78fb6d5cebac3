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

TEST_CASE("a plane is drawn as a square patch under the scene, in its plane and around its centre", "[render]") {
  FrameData frame = one_sphere(0.1);
  const Point3 normal = GENERATE(Point3{0.0, 0.0, 1.0}, Point3{0.6, 0.0, 0.8}, Point3{0.0, -1.0, 0.0});
  CAPTURE(normal[0], normal[1], normal[2]);
  frame.planes.point = {{0.0, 0.0, -0.1}};
  frame.planes.normal = {normal};
  const auto patches = plane_patches(frame);
  REQUIRE(patches.size() == 1);
  // The scene is the sphere's box [-0.1, 0.1]^3: its diagonal 0.2 sqrt(3).
  const double half = 0.6 * 0.2 * std::sqrt(3.0);
  Point3 mean{0.0, 0.0, 0.0};
  for (int c = 0; c < 4; ++c) {
    const Point3& x = patches[0][c];
    const double height = (x[0] - 0.0) * normal[0] + (x[1] - 0.0) * normal[1] + (x[2] + 0.1) * normal[2];
    CHECK(std::abs(height) < 1e-12);
    for (int d = 0; d < 3; ++d) mean[d] += 0.25 * x[d];
    const Point3& next = patches[0][(c + 1) % 4];
    const double side = std::hypot(next[0] - x[0], next[1] - x[1], next[2] - x[2]);
    CHECK(side == Approx(2.0 * half));
    // Counter-clockwise about the normal: (x1 - x0) x (x2 - x1) along n.
    const Point3& after = patches[0][(c + 2) % 4];
    const Point3 a{next[0] - x[0], next[1] - x[1], next[2] - x[2]}, b{after[0] - next[0], after[1] - next[1], after[2] - next[2]};
    const Point3 turn{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    CHECK(turn[0] * normal[0] + turn[1] * normal[1] + turn[2] * normal[2] > 0.0);
  }
  // Centred on the foot of the scene's centre (the origin) on the plane.
  const double origin_height = 0.1 * normal[2];
  for (int d = 0; d < 3; ++d) CHECK(mean[d] == Approx(-origin_height * normal[d]).margin(1e-12));
}

TEST_CASE("a sphere above a plane is drawn on its patch, and the patch ends around the scene", "[render]") {
  FrameStyle style;
  style.width = 640;
  style.height = 480;
  style.particle_colour = gfem::ParticleColouring::uniform;
  style.uniform_colour = {1.0, 0.0, 0.0};
  style.annotate = false;
  // Looking down the z axis from 2 m at a sphere of 0.1 m resting on z = -0.1.
  const ExplicitCamera camera{{0.0, 0.0, 2.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 30.0};
  const double pixels_per_m_at_plane = 0.5 * style.height / (2.1 * std::tan(15.0 * M_PI / 180.0));
  // 0.15 m from the axis: beside the sphere (its silhouette about 0.1 m), on
  // the patch (0.6 of the scene's diagonal 0.35 m, about 0.21 m).
  const int beside = 320 + static_cast<int>(std::lround(0.15 * pixels_per_m_at_plane));
  CAPTURE(beside);
  FrameData bare = one_sphere(0.1);
  FrameData on_plane = bare;
  on_plane.planes.point = {{0.0, 0.0, -0.1}};
  on_plane.planes.normal = {{0.0, 0.0, 1.0}};
  FrameRenderer without(style, camera);
  const Image a = without.draw(bare);
  FrameRenderer with(style, camera);
  const Image b = with.draw(on_plane);
  CHECK(is_background(a.pixel(beside, 240)));
  CHECK_FALSE(is_background(b.pixel(beside, 240)));
  CHECK(is_red(b.pixel(320, 240)));  // the sphere in front of its plane
  CHECK(is_background(b.pixel(0, 0)));  // a patch, not an infinite plane
}
