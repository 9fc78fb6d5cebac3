#pragma once
// `gfem mesh FILE --out DIR`: writes each wall of a scenario ([[shell_mesh]])
// as DIR/NAME.stl, the triangles gfem uses, so that another code (the
// LIGGGHTS peers in bench/peers/) runs on the same walls.
#include <CLI/CLI.hpp>

#include <string>

namespace gfem {

struct MeshOptions {
  std::string scenario;
  std::string out_dir;
  bool force = false;  // replace STL files that exist already
};

// Adds the subcommand and its options to `app`, filling `options`.
CLI::App* add_mesh_command(CLI::App& app, MeshOptions& options);

// Returns the exit code: 0 written; 1 a file that exists (without --force)
// or cannot be written, with a message naming it. Throws ScenarioError (the
// caller's exit 2) for a bad scenario, one without walls, or a wall whose
// name cannot be a file name.
int write_wall_meshes(const MeshOptions& options);

}  // namespace gfem
