// libFuzzer target: any bytes given to the mesh readers (VTK XML .vtu,
// legacy .vtk, ASCII or binary .stl) either read into a mesh or are refused
// with a MeshImportError naming the file; nothing else may happen (no crash,
// no other exception, no sanitizer report, no hang, no unbounded allocation).
//
// The readers take a path (VTK's readers read files), so each input is
// written to a file in a private temporary folder first. Its first byte picks
// the reader, the rest is the file's contents.
#include <unistd.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "scenarios/mesh_import.hpp"

namespace {

// The temporary folder of this process, made on the first input.
const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "gfem-fuzz-mesh-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    return std::filesystem::path(pattern);
  }();
  return dir;
}

bool write_file(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  constexpr std::array<const char*, 3> kExtensions = {".vtu", ".vtk", ".stl"};
  const char* extension = kExtensions[data[0] % kExtensions.size()];
  const std::filesystem::path file = scratch_dir() / (std::string("mesh") + extension);
  if (!write_file(file, data + 1, size - 1)) std::abort();
  try {
    if (gfem::mesh_file_format(file) == gfem::MeshFileFormat::stl_triangles)
      (void)gfem::read_triangle_mesh(file);
    else
      (void)gfem::read_quad_mesh(file);
  } catch (const gfem::MeshImportError&) {
    // Refused with a message naming the file: the expected outcome for bad input.
  }
  return 0;
}
