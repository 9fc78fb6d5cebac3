// The picture of a static solution (render/static_picture.hpp, static.png):
// its automatic scale, that the drawn shape is the deformed one and its
// colours the stress, and the program's file and refusals. A clamped strip
// under uniform pressure: a cantilever, bent most at its root (M = q L^2 / 2)
// and not at all at its tip.
#include <catch2/catch.hpp>

#include <cmath>

#include "render/static_picture.hpp"
#include "solver/structure/static_solve.hpp"
#include "../support/input.hpp"
#include "../support/program.hpp"
#include "../support/scenarios.hpp"

namespace {

using namespace gfem_test;
using Catch::Matchers::Contains;

constexpr double kLength = 1.0, kWidth = 0.1;  // m

std::string strip_toml(const std::string& output) {
  return fmt::format(R"([analysis]
type = "static"

{}

[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = 7800.0

[[shell_mesh]]
name = "strip"
shape = "plate"
material = "steel"
thickness = 0.01
element_size = 0.05
corner = [0.0, 0.0, 0.0]
edge_a = [{}, 0.0, 0.0]
edge_b = [0.0, {}, 0.0]

[[shell_mesh.support]]
node_set = "edge_b0"
fix = "clamped"

[[shell_mesh.load]]
pressure = 1000.0
)",
                     output, kLength, kWidth);
}

struct Solved {
  gfem::Scenario scenario;
  gfem::Model solved;
  std::vector<gfem::Vec3> displacement;
};

Solved solve(const std::string& output) {
  Solved s;
  s.scenario = gfem::test::scenario_from(strip_toml(output));
  const gfem::StaticSolution solution = gfem::solve_static(s.scenario.model);
  s.solved = s.scenario.model;
  gfem::set_linear_states(s.solved, solution.displacement);
  for (std::size_t v = 0; v < s.solved.nodes.size(); ++v)
    s.displacement.push_back(solution.displacement.segment<3>(gfem::kNodeDofs * static_cast<Eigen::Index>(v)));
  return s;
}

bool background(const gfem::render::Image& image, int x, int y) {
  const auto p = image.pixel(x, y);
  return p[0] == 255 && p[1] == 255 && p[2] == 255;
}

// The rows of the image that hold any of the drawing.
int drawn_rows(const gfem::render::Image& image) {
  int rows = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (!background(image, x, y)) {
        ++rows;
        break;
      }
  return rows;
}

}  // namespace

TEST_CASE("static picture: the automatic scale draws the largest displacement as 5 % of the structure's diagonal",
          "[static][render]") {
  using gfem::render::static_picture_scale;
  CHECK(static_picture_scale(0.0, 0.002, 1.0) == Approx(25.0));
  CHECK(static_picture_scale(7.0, 0.002, 1.0) == 7.0);  // a scale given is used as it is
  CHECK(static_picture_scale(0.0, 0.0, 1.0) == 1.0);    // nothing moved: the true shape
  CHECK(static_picture_scale(0.0, 0.5, 1.0) == 1.0);    // large displacements are not drawn smaller than they are
}

TEST_CASE("static picture: the strip is drawn bent by the scaled displacements", "[static][render]") {
  // Seen edge on (looking along y).
  const Solved s = solve("[output]\nframes_every = 1.0\nframe_size = [480, 240]\ncamera_direction = [0.0, 1.0, 0.0]");
  gfem::render::StaticPicture bent = gfem::render::static_picture(s.scenario.model, s.solved, s.displacement,
                                                                  s.scenario.output);
  double largest = 0.0;
  for (const gfem::Vec3& u : s.displacement) largest = std::max(largest, u.norm());
  CHECK(bent.scale == Approx(0.05 * std::hypot(kLength, kWidth) / largest));
  bent.style.annotate = false;  // no caption or scale bar among the pixels
  const gfem::render::FrameData flat = gfem::render::static_picture(
      s.scenario.model, s.solved, std::vector<gfem::Vec3>(s.displacement.size(), gfem::Vec3::Zero()), s.scenario.output)
      .frame;
  gfem::render::FrameRenderer renderer(bent.style, bent.camera);  // one camera for both
  // Flat, the strip is a line a pixel thick; bent, its tip is drawn 5 % of
  // its length (about 20 pixels at this size) off it.
  const int bent_rows = drawn_rows(renderer.draw(bent.frame)), flat_rows = drawn_rows(renderer.draw(flat));
  CAPTURE(bent_rows, flat_rows);
  CHECK(flat_rows <= 3);
  CHECK(bent_rows >= 10);
}

TEST_CASE("static picture: the strip is reddest (most stressed) at its clamped root and bluest at its free tip",
          "[static][render]") {
  // Seen from above, x across the picture.
  const Solved s = solve("[output]\nframes_every = 1.0\nframe_size = [480, 240]\ncamera_direction = [0.0, 0.2, -1.0]\n"
                         "camera_up = [0.0, 1.0, 0.0]");
  gfem::render::StaticPicture p = gfem::render::static_picture(s.scenario.model, s.solved, s.displacement,
                                                               s.scenario.output);
  p.style.annotate = false;
  const gfem::render::Image image = gfem::render::FrameRenderer(p.style, p.camera).draw(p.frame);
  // The mean colour of the drawn pixels in the first and last tenth of the drawn columns.
  int first = image.width, last = -1;
  for (int x = 0; x < image.width; ++x)
    for (int y = 0; y < image.height; ++y)
      if (!background(image, x, y)) {
        first = std::min(first, x);
        last = x;
        break;
      }
  REQUIRE(last > first + 20);
  auto mean_colour = [&](int from, int to) {
    std::array<double, 3> sum{0.0, 0.0, 0.0};
    int n = 0;
    for (int x = from; x < to; ++x)
      for (int y = 0; y < image.height; ++y)
        if (!background(image, x, y)) {
          const auto c = image.pixel(x, y);
          for (int k = 0; k < 3; ++k) sum[k] += c[k];
          ++n;
        }
    REQUIRE(n > 0);
    for (double& c : sum) c /= n;
    return sum;
  };
  const int tenth = (last - first) / 10;
  const auto left = mean_colour(first, first + tenth), right = mean_colour(last - tenth, last + 1);
  // The camera's right is direction x up = +x: the root (x = 0) on the left.
  const auto root = left, tip = right;
  CAPTURE(root[0], root[1], root[2], tip[0], tip[1], tip[2]);
  CHECK(root[0] > 2.0 * root[2]);
  CHECK(tip[2] > 2.0 * tip[0]);
}

TEST_CASE("static run: frames_every asks for static.png, of the frame size, and prints its scale", "[static][render][cli]") {
  const TempDir dir("static_picture");
  write_file(dir / "strip.toml",
             strip_toml("[output]\nframes_every = 1.0\nframe_size = [320, 200]\ndeformation_scale = 40.0"));
  const Result r = gfem_test::gfem(dir, "run strip.toml --out out");
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK(png_size(dir / "out" / "static.png") == std::pair<int, int>(320, 200));
  CHECK_THAT(r.out, Contains("(displacements drawn x 40)"));
  CHECK_THAT(r.err, Contains("strip.toml:5:16: warning: [output].frames_every: a static analysis draws one picture"));
  CHECK_THAT(read_file(dir / "out" / "gfem-outputs.txt"), Contains("static.png"));
}

TEST_CASE("static run without frames draws no picture, and removes an earlier run's", "[static][render][cli]") {
  const TempDir dir("static_no_picture");
  write_file(dir / "drawn.toml", strip_toml("[output]\nframes_every = 1.0\nframe_size = [64, 48]"));
  write_file(dir / "strip.toml", strip_toml(""));
  REQUIRE(gfem_test::gfem(dir, "run drawn.toml --out out").status == 0);
  REQUIRE(fs::exists(dir / "out" / "static.png"));
  const Result r = gfem_test::gfem(dir, "run strip.toml --out out");
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK_FALSE(fs::exists(dir / "out" / "static.png"));
  CHECK_THAT(r.err, Contains("static.png"));  // named among the earlier run's files it removed
  CHECK(fs::exists(dir / "out" / "nodes.csv"));
}

TEST_CASE("deformation_scale: refused unless positive, and in a dynamic run, at its file:line:col", "[static][input][cli]") {
  const TempDir dir("deformation_scale");
  write_file(dir / "bad.toml", strip_toml("[output]\nframes_every = 1.0\ndeformation_scale = -2.0"));
  const Result bad = gfem_test::gfem(dir, "run bad.toml --out out");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Contains("bad.toml:6:21: error: [output].deformation_scale: expected a positive factor"));
  std::string dynamic = gfem::test::input::with(strip_toml("[output]\ndeformation_scale = 2.0"), "type = \"static\"",
                                                "type = \"dynamic\"");
  dynamic += "\n[run]\ndt = 1e-6\nend_time = 1e-5\n";
  write_file(dir / "dynamic.toml", dynamic);
  const Result refused = gfem_test::gfem(dir, "check dynamic.toml");
  CHECK(refused.status == 2);
  CHECK_THAT(refused.err, Contains("dynamic.toml:5:21: error: [output].deformation_scale: is read by a static analysis only"));
}
