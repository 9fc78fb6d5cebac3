// The [output] table: what frames and VTK files a scenario asks for, and how
// frames look (docs/scenarios.md, "[output]"). Each refusal names the key and
// points at the offending value; positions are found by searching the text.
#include <fmt/format.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "support/input.hpp"
#include "scenarios/scenario.hpp"

namespace {

using Catch::Matchers::Contains;
using namespace gfem::test::input;

// 100 steps of 1 us; gravity along -z. Accepted without warnings.
const std::string kRun = R"([run]
dt = 1e-6
end_time = 1e-4
gravity = [0.0, 0.0, -9.81]

[[material]]
name = "glass"
young = 4.8e10
poisson = 0.2
density = 2800.0

[[interaction]]
materials = ["glass", "glass"]
normal = "hertz"
restitution = 0.9

[[sphere]]
material = "glass"
radius = 0.01
position = [0.0, 0.0, 0.05]
)";

// kRun with an [output] table holding `lines` (each ending in a newline).
std::string with_output(std::string_view lines) { return kRun + "\n[output]\n" + std::string(lines); }

const std::string kEveryKey = with_output(R"(frames_every = 2e-5
frame_times = [0.0, 1.5e-5, 1e-4]
frame_size = [640, 480]
colour_by = "layer"
wall_colour_by = "von_mises"
wall_opacity = 0.5
camera_direction = [0.0, 1.0, -1.0]
camera_up = [0.0, 0.0, 2.0]
camera_zoom = 1.5
vtk_every = 5e-5
vtk_contacts = true
)");

}  // namespace

TEST_CASE("without [output] a scenario asks for no frames and no VTK files", "[scenario]") {
  const gfem::Scenario s = accepted(kRun);
  const gfem::OutputSettings& o = s.output;
  CHECK_FALSE(o.wants_frames());
  CHECK_FALSE(o.wants_vtk());
  CHECK(o.frames_every == 0.0);
  CHECK(o.frame_times.empty());
  CHECK(o.vtk_every == 0.0);
  CHECK_FALSE(o.vtk_contacts);
  CHECK(s.warnings.empty());
}

TEST_CASE("without [output] the look of frames has its documented defaults", "[scenario]") {
  const gfem::OutputSettings& o = accepted(kRun).output;
  CHECK(o.frame_width == 1920);
  CHECK(o.frame_height == 1080);
  CHECK(o.particle_colour == gfem::ParticleColouring::speed);
  CHECK(o.wall_colour == gfem::WallColouring::plain);
  CHECK(o.wall_opacity == 0.3);
  CHECK(o.camera.direction == std::array<double, 3>{-1.0, -0.6, -0.45});
  CHECK_FALSE(o.camera.up.has_value());
  CHECK(o.camera.zoom == 1.0);
}

TEST_CASE("an empty [output] table gives the defaults and points at its header", "[scenario]") {
  const std::string toml = with_output("");
  const gfem::Scenario s = accepted(toml);
  CHECK_FALSE(s.output.wants_vtk());
  CHECK(s.output.frame_width == 1920);
  CHECK(s.output.where.file == "good.toml");
  CHECK(s.output.where.line == spot_of(toml, "[output]").line);
  CHECK(s.warnings.empty());
}

TEST_CASE("an [output] table with every key gives those values", "[scenario]") {
  const gfem::Scenario s = accepted(kEveryKey);
  const gfem::OutputSettings& o = s.output;
  CHECK(o.frames_every == 2e-5);
  CHECK(o.frame_times == std::vector<double>{0.0, 1.5e-5, 1e-4});
  CHECK(o.frame_width == 640);
  CHECK(o.frame_height == 480);
  CHECK(o.particle_colour == gfem::ParticleColouring::layer);
  CHECK(o.wall_colour == gfem::WallColouring::von_mises);
  CHECK(o.wall_opacity == 0.5);
  CHECK(o.camera.direction == std::array<double, 3>{0.0, 1.0, -1.0});
  REQUIRE(o.camera.up.has_value());
  CHECK(*o.camera.up == std::array<double, 3>{0.0, 0.0, 2.0});  // as given: the renderer normalises
  CHECK(o.camera.zoom == 1.5);
  CHECK(o.vtk_every == 5e-5);
  CHECK(o.vtk_contacts);
  CHECK(o.wants_frames());
  CHECK(o.wants_vtk());
  CHECK(s.warnings.empty());
}

TEST_CASE("every colour_by and wall_colour_by name gives its colouring", "[scenario]") {
  SECTION("colour_by") {
    struct Case {
      std::string_view name;
      gfem::ParticleColouring colouring;
    };
    const Case c = GENERATE(values<Case>({{"speed", gfem::ParticleColouring::speed},
                                          {"layer", gfem::ParticleColouring::layer},
                                          {"uniform", gfem::ParticleColouring::uniform}}));
    CAPTURE(c.name);
    CHECK(accepted(with_output(fmt::format("colour_by = \"{}\"\n", c.name))).output.particle_colour == c.colouring);
  }
  SECTION("wall_colour_by") {
    struct Case {
      std::string_view name;
      gfem::WallColouring colouring;
    };
    const Case c = GENERATE(values<Case>({{"plain", gfem::WallColouring::plain},
                                          {"von_mises", gfem::WallColouring::von_mises}}));
    CAPTURE(c.name);
    CHECK(accepted(with_output(fmt::format("wall_colour_by = \"{}\"\n", c.name))).output.wall_colour == c.colouring);
  }
}

TEST_CASE("output.where points at the first key in the file that asks for frames or VTK files", "[scenario]") {
  const std::string toml = with_output("colour_by = \"layer\"\nvtk_every = 1e-5\nframes_every = 2e-5\n");
  const gfem::Scenario s = accepted(toml);
  const Spot vtk = spot_of(toml, "vtk_every = 1e-5", "1e-5");
  CHECK(s.output.where.file == "good.toml");
  CHECK(s.output.where.line == vtk.line);
  CHECK(s.output.where.column == vtk.column);
}

TEST_CASE("frame_times from 0 up to end_time inclusive are accepted", "[scenario]") {
  const std::string times = GENERATE(as<std::string>{}, "[0.0]", "[1e-4]", "[0, 1e-4]", "[]", "[1e-7, 2e-7, 5e-5]");
  CAPTURE(times);
  const gfem::Scenario s = accepted(with_output(fmt::format("frame_times = {}\n", times)));
  CHECK(s.output.wants_vtk() == (times != "[]"));
}

TEST_CASE("an out-of-range [output] value is refused at the value, naming the key", "[scenario]") {
  struct Case {
    std::string_view line;   // the whole [output] line
    std::string_view value;  // the offending text within it
    std::string_view words;  // in the message besides the key
  };
  const Case c = GENERATE(values<Case>({
      {"frames_every = 0.0", "0.0", "positive"},
      {"frames_every = -1e-5", "-1e-5", "positive"},
      {"frames_every = 9.99e-7", "9.99e-7", "at least dt"},
      {"frame_size = [15, 480]", "15", "[16, 8192]"},
      {"frame_size = [640, 8193]", "8193", "[16, 8192]"},
      {"frame_size = [0, 480]", "0, ", "width"},
      {"frame_size = [640, -480]", "-480", "height"},
      {"wall_opacity = 0.0", "0.0", "0 < opacity <= 1"},
      {"wall_opacity = -0.2", "-0.2", "0 < opacity <= 1"},
      {"wall_opacity = 1.01", "1.01", "0 < opacity <= 1"},
      {"camera_direction = [0.0, 0.0, 0.0]", "[0.0, 0.0, 0.0]", "non-zero"},
      {"camera_up = [0, 0, 0]", "[0, 0, 0]", "non-zero"},
      {"camera_zoom = 0.0", "0.0", "positive"},
      {"camera_zoom = -2.0", "-2.0", "positive"},
      {"vtk_every = 0.0", "0.0", "leave vtk_every out"},
      {"vtk_every = -1e-5", "-1e-5", "positive"},
      {"vtk_every = 5e-7", "5e-7", "at least dt"},
      {"colour_by = \"velocity\"", "\"velocity\"", "\"speed\", \"layer\" or \"uniform\""},
      {"wall_colour_by = \"stress\"", "\"stress\"", "\"plain\" or \"von_mises\""},
  }));
  const std::string toml = with_output(std::string(c.line) + "\n");
  const std::string key(c.line.substr(0, c.line.find(' ')));
  CAPTURE(c.line);
  require_refused(toml, spot_of(toml, c.line, c.value), {"[output]." + key, std::string(c.words)});
}

TEST_CASE("a value of the wrong type in [output] is refused at the value", "[scenario]") {
  struct Case {
    std::string_view line, value, words;
  };
  const Case c = GENERATE(values<Case>({
      {"frames_every = \"1e-5\"", "\"1e-5\"", "[output].frames_every: expected a number, found a string"},
      {"frame_times = 1e-5", "1e-5", "[output].frame_times: expected an array of numbers, found a float"},
      {"frame_times = [1e-5, \"2e-5\"]", "\"2e-5\"", "[output].frame_times[1]: expected a number, found a string"},
      {"frame_times = [nan]", "nan", "[output].frame_times[0]: expected a finite number"},
      {"frame_size = [640.0, 480]", "640.0", "[output].frame_size[0]: expected an integer, found a float"},
      {"frame_size = [640]", "[640]", "[output].frame_size: expected an array of 2 integers"},
      {"frame_size = \"640x480\"", "\"640x480\"", "[output].frame_size: expected an array of 2 integers"},
      {"colour_by = 1", "1", "[output].colour_by: expected a string, found an integer"},
      {"wall_opacity = true", "true", "[output].wall_opacity: expected a number, found a boolean"},
      {"camera_direction = [1.0, 0.0]", "[1.0, 0.0]", "[output].camera_direction: expected an array of three numbers"},
      {"camera_up = [0, \"z\", 1]", "\"z\"", "[output].camera_up[1]: expected a number, found a string"},
      {"camera_zoom = \"2\"", "\"2\"", "[output].camera_zoom: expected a number, found a string"},
      {"vtk_every = [1e-5]", "[1e-5]", "[output].vtk_every: expected a number, found an array"},
      {"vtk_contacts = 1", "1", "[output].vtk_contacts: expected true or false, found an integer"},
  }));
  const std::string toml = with_output(std::string(c.line) + "\n");
  CAPTURE(c.line);
  require_refused(toml, spot_of(toml, c.line, c.value), {std::string(c.words)});
}

TEST_CASE("a frame time before 0 or after end_time is refused at the time, naming its index", "[scenario]") {
  struct Case {
    std::string_view times, bad;
    int index;
  };
  const Case c = GENERATE(values<Case>({{"[-1e-6]", "-1e-6", 0},
                                        {"[0.0, 1.0001e-4]", "1.0001e-4", 1},
                                        {"[1e-5, 2e-5, 1.0]", "1.0", 2},
                                        {"[-0.5, 1e-5]", "-0.5", 0}}));
  const std::string line = fmt::format("frame_times = {}", c.times);
  const std::string toml = with_output(line + "\n");
  CAPTURE(line);
  require_refused(toml, spot_of(toml, line, c.bad),
                  {fmt::format("[output].frame_times[{}]", c.index), "end_time = 0.0001", "found"});
}

TEST_CASE("frame times that do not strictly increase are refused at the later one", "[scenario]") {
  struct Case {
    std::string_view times, at;  // `at`: from the offending element to the end of the array
    int index;
  };
  const Case c = GENERATE(values<Case>({{"[2e-5, 1e-5]", "1e-5]", 1},
                                        {"[1e-5, 1e-5]", "1e-5]", 1},
                                        {"[0.0, 3e-5, 2e-5, 5e-5]", "2e-5, 5e-5]", 2}}));
  const std::string line = fmt::format("frame_times = {}", c.times);
  const std::string toml = with_output(line + "\n");
  CAPTURE(line);
  require_refused(toml, spot_of(toml, line, c.at),
                  {fmt::format("[output].frame_times[{}]", c.index), fmt::format("frame_times[{}]", c.index - 1),
                   "strictly increasing"});
}

namespace {
// camera_up at `degrees` from camera_direction = [1, 0, 0], in the x-y plane.
std::string camera_at(double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  return fmt::format("camera_direction = [1.0, 0.0, 0.0]\ncamera_up = [{:.17g}, {:.17g}, 0.0]\n", std::cos(a),
                     std::sin(a));
}
}  // namespace

TEST_CASE("camera_up within 1 degree of camera_direction's line is refused at camera_up", "[scenario]") {
  const double degrees = GENERATE(0.0, 0.3, 0.99, 179.2, 180.0);
  CAPTURE(degrees);
  const std::string toml = with_output(camera_at(degrees));
  require_refused(toml, spot_of(toml, "camera_up = [", "["), {"[output].camera_up", "camera_direction", "degree"});
}

TEST_CASE("camera_up more than 1 degree off camera_direction's line is accepted", "[scenario]") {
  const double degrees = GENERATE(1.01, 5.0, 90.0, 178.9);
  CAPTURE(degrees);
  const gfem::Scenario s = accepted(with_output(camera_at(degrees)));
  CHECK(s.output.camera.up.has_value());
}

TEST_CASE("a camera looking along the default up needs camera_up", "[scenario]") {
  SECTION("with gravity the default up is against it") {
    const std::string direction = GENERATE(as<std::string>{}, "[0.0, 0.0, -1.0]", "[0.0, 0.0, 3.0]", "[1e-3, 0.0, -1.0]");
    CAPTURE(direction);
    const std::string line = "camera_direction = " + direction;
    const std::string toml = with_output(line + "\n");
    require_refused(toml, spot_of(toml, line, direction), {"[output].camera_direction", "camera_up", "gravity"});
    CHECK(accepted(toml + "camera_up = [0.0, 1.0, 0.0]\n").output.camera.up.has_value());
  }
  SECTION("without gravity the default up is +z") {
    const std::string toml =
        with(kRun, "gravity = [0.0, 0.0, -9.81]\n", "") + "\n[output]\ncamera_direction = [0.0, 0.0, -2.0]\n";
    require_refused(toml, spot_of(toml, "[0.0, 0.0, -2.0]"), {"[output].camera_direction", "+z"});
  }
}

TEST_CASE("frames_every or vtk_every between whole steps is accepted with a warning at the value", "[scenario]") {
  const std::string key = GENERATE(as<std::string>{}, "frames_every", "vtk_every");
  const std::string line = key + " = 2.5e-6";
  const std::string toml = with_output(line + "\n");
  CAPTURE(line);
  const gfem::Scenario s = accepted(toml);
  REQUIRE(s.warnings.size() == 1);
  const Spot at = spot_of(toml, line, "2.5e-6");
  CHECK_THAT(s.warnings[0], Contains(fmt::format("good.toml:{}:{}: warning: [output].{}", at.line, at.column, key)));
  CHECK_THAT(s.warnings[0], Contains("not a whole number of steps"));
}

TEST_CASE("frames_every and vtk_every of whole steps give no warning", "[scenario]") {
  const std::string every = GENERATE(as<std::string>{}, "1e-6", "3e-6", "2e-5", "1e-4", "1.0");
  CAPTURE(every);
  const gfem::Scenario s = accepted(with_output(fmt::format("frames_every = {0}\nvtk_every = {0}\n", every)));
  CHECK(s.warnings.empty());
  CHECK(s.output.frames_every == std::stod(every));
  CHECK(s.output.vtk_every == std::stod(every));
}

TEST_CASE("vtk_contacts with no frames and no vtk_every is accepted with a warning", "[scenario]") {
  const std::string toml = with_output("vtk_contacts = true\n");
  const gfem::Scenario s = accepted(toml);
  REQUIRE(s.warnings.size() == 1);
  const Spot at = spot_of(toml, "vtk_contacts = true", "true");
  CHECK_THAT(s.warnings[0], Contains(fmt::format("good.toml:{}:{}: warning: [output].vtk_contacts", at.line, at.column)));
  CHECK(accepted(with_output("vtk_contacts = true\nvtk_every = 1e-5\n")).warnings.empty());
}

TEST_CASE("an unknown key in [output] is refused at the key, listing the known ones", "[scenario]") {
  const std::string key = GENERATE(as<std::string>{}, "frame_every", "colour", "camera_position", "png_every");
  const std::string toml = with_output("frame_size = [640, 480]\n" + key + " = 1\n");
  CAPTURE(key);
  require_refused(toml, spot_of(toml, key + " = 1"),
                  {fmt::format("unknown key '{}' in [output]", key),
                   "expected one of: frames_every, frame_times, frame_size, colour_by, wall_colour_by, wall_opacity, "
                   "camera_direction, camera_up, camera_zoom, vtk_every, vtk_contacts"});
}

TEST_CASE("[[output]] or a value for output is refused: it must be a single table", "[scenario]") {
  const std::string text = GENERATE(as<std::string>{}, "[[output]]\nframes_every = 1e-5\n", "output = 1\n");
  const std::string toml = text.front() == '[' ? kRun + "\n" + text : text + kRun;
  CAPTURE(text);
  require_refused(toml, spot_of(toml, text.front() == '[' ? "[[output]]" : "output = 1"),
                  {"'output' must be a table, written [output]"}, Column::ignore);
}
