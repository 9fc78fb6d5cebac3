#include "app/mesh_command.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "scenarios/scenario.hpp"
#include "scenarios/wall_stl.hpp"
#include "tasks/atomic_file.hpp"

namespace gfem {

namespace {

constexpr int kExitOk = 0, kExitError = 1;

// A wall's name becomes a file name: it must not reach into other folders.
bool plain_file_name(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

}  // namespace

CLI::App* add_mesh_command(CLI::App& app, MeshOptions& options) {
  CLI::App* cmd = app.add_subcommand("mesh", "write each wall of a scenario as DIR/NAME.stl (the facets gfem uses)");
  cmd->add_option("file", options.scenario, "scenario file (TOML)")->required();
  cmd->add_option("--out", options.out_dir, "folder for the STL files (made if missing)")->required();
  cmd->add_flag("--force", options.force, "replace STL files of the same names in that folder");
  return cmd;
}

int write_wall_meshes(const MeshOptions& options) {
  const Scenario s = load_scenario(options.scenario);
  if (s.walls.empty()) throw ScenarioError({options.scenario, 0, 0}, "the scenario has no [[shell_mesh]]: no wall to write");
  const std::filesystem::path dir(options.out_dir);
  std::vector<std::filesystem::path> files;
  for (const WallSource& w : s.walls) {
    if (!plain_file_name(w.name))
      throw ScenarioError(w.where, fmt::format("{}: the name '{}' cannot name an STL file (no '/', not '.' or '..')",
                                               w.entry, w.name));
    files.push_back(dir / (w.name + ".stl"));
    // Nothing a user owns is replaced unasked; checked for every wall
    // before the first file is written.
    if (!options.force && std::filesystem::exists(files.back())) {
      fmt::print(stderr, "{}: error: the file exists; not replaced (--force replaces it)\n", files.back().string());
      return kExitError;
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    fmt::print(stderr, "{}: error: cannot make the folder: {}\n", dir.string(), ec.message());
    return kExitError;
  }
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    const TriangleMesh mesh = wall_triangles(s.model, s.walls[k]);
    const std::string text = stl_text(s.walls[k].name, mesh);
    try {
      write_file_atomically(files[k], [&](std::FILE* f) {
        if (std::fwrite(text.data(), 1, text.size(), f) != text.size()) throw std::runtime_error("short write");
      });
    } catch (const std::runtime_error& e) {
      fmt::print(stderr, "{}: error: {}\n", files[k].string(), e.what());
      return kExitError;
    }
    fmt::print("{}: wall '{}', {} triangles, {} points\n", files[k].string(), s.walls[k].name, mesh.triangles.size(),
               mesh.points.size());
  }
  return kExitOk;
}

}  // namespace gfem
