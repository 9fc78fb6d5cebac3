#pragma once
// Output that a kill, a crash or a full disk never leaves half-written under
// its final name (issue: reliability): every file that is written whole (a
// checkpoint, particles.csv, and the VTK files and frames to come) goes to
// NAME.tmp first, is flushed and fsync'ed, then renamed over NAME (atomic
// within a directory), and the directory is fsync'ed so the rename lasts.
#include <cstdio>
#include <filesystem>
#include <functional>

namespace gfem {

// Calls fill with NAME.tmp open for writing, then publishes it as `path`.
// On any failure NAME.tmp is removed, `path` keeps what it had, and a
// std::runtime_error says which file and why (e.g. "No space left on device").
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::FILE*)>& fill);

// For writers that insist on opening files by name themselves (VTK's): they
// write `temporary`; this fsyncs it, renames it over `path` and fsyncs the
// directory. Throws std::runtime_error naming the file.
void publish_file(const std::filesystem::path& temporary, const std::filesystem::path& path);

}  // namespace gfem
