#pragma once
// Checks of a mesh file's own declarations before VTK reads it, for what
// VTK's readers accept silently or fail on with a misleading (or
// content-echoing) message: a binary STL whose triangle count is beyond the
// file's size (VTK allocates for the count: gigabytes, or std::bad_alloc)
// or that ends mid-triangle; an ASCII STL that ends mid-facet; a legacy
// ASCII .vtk file that ends before the points or cells it declares, or
// whose point coordinates are NaN or infinite (VTK stops reading at them and
// gfem would say "no quads"). Each throws MeshImportError naming the file,
// with the numbers at stake; nothing of the file's text is echoed.
#include <filesystem>

namespace gfem {

void check_stl_file(const std::filesystem::path& file);
void check_legacy_vtk_file(const std::filesystem::path& file);

}  // namespace gfem
