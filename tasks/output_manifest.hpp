#pragma once
// DIR/gfem-outputs.txt: which run owns an output folder and which files in it
// gfem wrote (issue 17). A fresh run removes only files that this list names
// and that are named as gfem names its output; a restart resumes only the
// run the list names. Written whole (tasks/atomic_file.hpp) before the files
// it lists, so that every output file a killed run leaves is listed.
//
// Format: a comment line, "run <16 hex digits>", then one path per line,
// relative to DIR ('/' between folder and name).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gfem {

inline constexpr const char* kOutputManifestName = "gfem-outputs.txt";

struct OutputManifest {
  std::uint64_t run_id = 0;
  std::vector<std::string> files;  // sorted, unique

  bool lists(std::string_view file) const;
  void add(const std::vector<std::string>& more);
};

// The manifest in dir; nullopt if there is none. Throws std::runtime_error
// naming the file if it exists but cannot be read or is not a manifest.
std::optional<OutputManifest> read_output_manifest(const std::filesystem::path& dir);
// Writes it atomically; throws std::runtime_error naming the file.
void write_output_manifest(const std::filesystem::path& dir, const OutputManifest& manifest);

// Whether `relative` (to DIR) is named as gfem names its own output:
// series.csv, particles.csv, shells.csv, probe_N.csv, the three .pvd
// collections, frames/frame_NNNNN.png, vtk/particles_NNNNN.vtp,
// vtk/walls_NNNNN.vtu, vtk/contacts_NNNNN.vtp, a modal run's modes.csv,
// mode_shells.pvd, mode_solids.pvd, vtk/mode_shells_NNNNN.vtu and
// vtk/mode_solids_NNNNN.vtu, or one of these + ".tmp".
bool is_gfem_output_name(std::string_view relative);

// A random, non-zero 64-bit id for a fresh run.
std::uint64_t new_run_id();

struct OutputRemoval {
  std::vector<std::string> removed;   // listed and named as gfem output: gone
  std::vector<std::string> unlisted;  // named as gfem output, but not listed: kept
};

// Removes the regular files (never a folder, never a link) that `manifest`
// lists and that are named as gfem output, and their .tmp leftovers; files
// in DIR, DIR/frames and DIR/vtk named as gfem output that it does not list
// (or all of them, without a manifest) are kept and reported. Throws
// std::runtime_error naming a file it cannot remove.
OutputRemoval remove_listed_outputs(const std::filesystem::path& dir, const std::optional<OutputManifest>& manifest);

}  // namespace gfem
