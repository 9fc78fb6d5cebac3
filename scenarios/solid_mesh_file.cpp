#include "scenarios/solid_mesh_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <system_error>

#include "scenarios/gmsh_backend.hpp"
#include "scenarios/mesh_import.hpp"

namespace gfem {

namespace {

// A tetrahedron whose 6 V is below this fraction of its longest edge cubed
// is taken as flat: a regular one has 6 V = 0.71 L^3, a sliver of aspect
// ratio 1e6 still 1e-6 L^3; 1e-12 is far below any usable shape and far
// above the round-off of the triple product that measures it.
constexpr double kFlatVolumeRatio = 1e-12;

struct CellNames {
  const char* word;                 // "cell" (VTK) or "element" (Gmsh)
  std::vector<std::size_t> number;  // per tetrahedron, as the file numbers it
};

void require_file(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw MeshImportError(fmt::format("{}: no such file", file.string()));
  if (!std::filesystem::is_regular_file(file, ec)) throw MeshImportError(fmt::format("{}: is not a file", file.string()));
  if (std::filesystem::file_size(file, ec) == 0 || ec)
    throw MeshImportError(fmt::format("{}: the file is empty", file.string()));
}

// The .msh file's tetrahedra and named physical groups. Gmsh's messages
// name no file; the file is added.
SolidMesh read_msh(const std::filesystem::path& file, CellNames& names) {
  require_file(file);
  GmshTetrahedra t;
  try {
    t = gmsh_call([&](const GmshModule& g) { return g.read_msh(file.string()); });
  } catch (const GmshError& e) {
    throw MeshImportError(fmt::format("{}: {}", file.string(), e.what()));
  }
  if (!t.unused_tags.empty() && !t.tets.empty())
    throw MeshImportError(fmt::format("{}: node {} belongs to no tetrahedron (it would be a node without mass); "
                                      "remove unused nodes",
                                      file.string(), t.unused_tags.front()));
  SolidMesh mesh;
  mesh.node_sets = std::move(t.node_sets);
  mesh.points = std::move(t.points);
  mesh.tets = std::move(t.tets);
  names.number = std::move(t.element_tag);
  return mesh;
}

// What is wrong with tetrahedron t, or empty.
std::string tet_defect(const std::vector<Vec3>& x, const std::array<std::uint32_t, 4>& t) {
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b)
      if (t[a] == t[b]) return fmt::format("uses point {} twice", t[a]);
  double longest = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) longest = std::max(longest, (x[t[a]] - x[t[b]]).norm());
  const double six_volume = (x[t[1]] - x[t[0]]).dot((x[t[2]] - x[t[0]]).cross(x[t[3]] - x[t[0]]));
  if (!(std::abs(six_volume) > kFlatVolumeRatio * longest * longest * longest))
    return fmt::format("is degenerate: it has (next to) no volume ({:.3g} m3)", six_volume / 6.0);
  if (six_volume < 0.0)
    return fmt::format("is inverted: its volume is negative ({:.3g} m3; corners 1, 2, 3 must turn counter-clockwise "
                       "seen from corner 0)",
                       six_volume / 6.0);
  return {};
}

void check_mesh(const SolidMesh& mesh, const CellNames& names, const std::filesystem::path& file) {
  if (mesh.tets.empty())
    throw MeshImportError(fmt::format("{}: the mesh has no tetrahedra ({} points)", file.string(), mesh.points.size()));
  for (std::size_t p = 0; p < mesh.points.size(); ++p)
    if (!mesh.points[p].allFinite())
      throw MeshImportError(fmt::format("{}: point {} is not finite ({}, {}, {})", file.string(), p, mesh.points[p].x(),
                                        mesh.points[p].y(), mesh.points[p].z()));
  for (std::size_t e = 0; e < mesh.tets.size(); ++e)
    if (const std::string defect = tet_defect(mesh.points, mesh.tets[e]); !defect.empty())
      throw MeshImportError(
          fmt::format("{}: {} {} (a tetrahedron) {}", file.string(), names.word, names.number[e], defect));
  std::vector<bool> used(mesh.points.size(), false);
  for (const auto& t : mesh.tets)
    for (const std::uint32_t p : t) used[p] = true;
  const auto unused = std::find(used.begin(), used.end(), false);
  if (unused != used.end())
    throw MeshImportError(fmt::format("{}: point {} belongs to no tetrahedron (it would be a node without mass); "
                                      "remove unused points",
                                      file.string(), unused - used.begin()));
}

}  // namespace

SolidMesh read_solid_mesh_file(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  SolidMesh mesh;
  CellNames names{"cell", {}};
  if (ext == ".msh") {
    names.word = "element";
    mesh = read_msh(file, names);
  } else if (ext == ".vtu" || ext == ".vtk") {
    TetrahedronCells cells = read_tetrahedron_cells(file);
    mesh.points = std::move(cells.points);
    mesh.tets = std::move(cells.tets);
    names.number = std::move(cells.cell);
  } else {
    throw MeshImportError(fmt::format("{}: expected a .vtu, .vtk or .msh file for a solid mesh", file.string()));
  }
  check_mesh(mesh, names, file);
  set_boundary(mesh);
  return mesh;
}

}  // namespace gfem
