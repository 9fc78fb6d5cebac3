#include "scenarios/mesh_import.hpp"
#include "scenarios/mesh_file_checks.hpp"
#include "scenarios/vtk_serial.hpp"

// VTK headers only here: they are many and slow to compile, and nothing
// else of gfem needs them.
#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkExecutive.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <string>
#include <system_error>

#include "solver/elements/shell_quad.hpp"

namespace gfem {

namespace {

// An element whose area is below this fraction of its longest edge squared
// is taken as flat: 1e-12 is far below any usable aspect ratio and far above
// the round-off of the cross products that measure it.
constexpr double kFlatAreaRatio = 1e-12;

constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();

std::string shown(const std::filesystem::path& file) { return file.string(); }

// VTK reports a reader's trouble as error events on the reader, printed to
// stderr unless someone listens. Listening on the one reader (and its
// executive) keeps the first message for the exception and touches no
// global VTK setting.
class ReaderErrors {
 public:
  explicit ReaderErrors(vtkAlgorithm& reader) {
    callback_->SetClientData(&first_);
    callback_->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
      auto* first = static_cast<std::string*>(client);
      if (first && first->empty() && call) *first = static_cast<const char*>(call);
    });
    reader.AddObserver(vtkCommand::ErrorEvent, callback_);
    // The pipeline's executive reports the reader's failure once more, on
    // itself ("returned failure for request"), with a dump of the request.
    reader.GetExecutive()->AddObserver(vtkCommand::ErrorEvent, callback_);
  }
  // The reader holds the callback by reference count and may outlive this.
  ~ReaderErrors() { callback_->SetClientData(nullptr); }
  ReaderErrors(const ReaderErrors&) = delete;
  ReaderErrors& operator=(const ReaderErrors&) = delete;

  // For objects the reader makes inside itself (the XML parser).
  vtkCommand* command() const { return callback_.Get(); }
  // Throws if the reader reported an error or set an error code. VTK's own
  // message is not passed on: some quote the file's first line, whatever
  // file was named, so the error says in gfem's words what was expected.
  void check(vtkAlgorithm& reader, const std::filesystem::path& file, const char* expected) const {
    if (!first_.empty() || reader.GetErrorCode() != 0)
      throw MeshImportError(fmt::format("{}: cannot be read: it is not a valid {} (VTK's reader refused it)",
                                        shown(file), expected));
  }

 private:
  std::string first_;
  vtkNew<vtkCallbackCommand> callback_;
};

void require_readable(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw MeshImportError(fmt::format("{}: no such file", shown(file)));
  if (ec) throw MeshImportError(fmt::format("{}: cannot be opened: {}", shown(file), ec.message()));
  if (!std::filesystem::is_regular_file(status)) throw MeshImportError(fmt::format("{}: is not a file", shown(file)));
  if (std::filesystem::file_size(file, ec) == 0 || ec)
    throw MeshImportError(fmt::format("{}: the file is empty", shown(file)));
}

// Points of a data set as Vec3, each checked finite.
std::vector<Vec3> finite_points(vtkDataSet& data, const std::filesystem::path& file) {
  const vtkIdType count = data.GetNumberOfPoints();
  if (count > static_cast<vtkIdType>(std::numeric_limits<std::uint32_t>::max() - 1))
    throw MeshImportError(fmt::format("{}: {} points, more than a mesh may hold", shown(file), count));
  std::vector<Vec3> points(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i) {
    double x[3];
    data.GetPoint(i, x);
    if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      throw MeshImportError(fmt::format("{}: point {} is not finite ({}, {}, {})", shown(file), i, x[0], x[1], x[2]));
    points[static_cast<std::size_t>(i)] = Vec3(x[0], x[1], x[2]);
  }
  return points;
}

// Area of a planar-ish quad from its diagonals (exact for planar quads; the
// projected area for warped ones), as the rigid-wall mass uses it.
double quad_area(const std::vector<Vec3>& x, const std::array<std::uint32_t, 4>& q) {
  return 0.5 * (x[q[2]] - x[q[0]]).cross(x[q[3]] - x[q[1]]).norm();
}

double triangle_area(const std::vector<Vec3>& x, const std::array<std::uint32_t, 3>& t) {
  return 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
}

template <std::size_t N>
bool is_flat(const std::vector<Vec3>& x, const std::array<std::uint32_t, N>& corners, double area) {
  double longest = 0.0;
  for (std::size_t k = 0; k < N; ++k) longest = std::max(longest, (x[corners[(k + 1) % N]] - x[corners[k]]).norm());
  return !(area > kFlatAreaRatio * longest * longest);  // also true for area 0 with longest 0
}

// Whether the quad's corners turn two one way and two the other: its edges
// cross (a bow-tie, whose diagonal area can be zero). A concave arrowhead
// turns one corner against three; a convex quad none.
bool is_bow_tie(const std::vector<Vec3>& x, const std::array<std::uint32_t, 4>& q) {
  std::array<Vec3, 4> turn;
  std::size_t largest = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const Vec3& here = x[q[k]];
    turn[k] = (x[q[(k + 1) % 4]] - here).cross(x[q[(k + 3) % 4]] - here);
    if (turn[k].squaredNorm() > turn[largest].squaredNorm()) largest = k;
  }
  int against = 0;
  for (std::size_t k = 0; k < 4; ++k) against += turn[k].dot(turn[largest]) < 0.0 ? 1 : 0;
  return against == 2;
}

std::string cell_type_name(int type) {
  const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
  return name ? fmt::format("{} (VTK type {})", name, type) : fmt::format("VTK type {}", type);
}

bool carries_no_surface(int type) {
  return type == VTK_VERTEX || type == VTK_POLY_VERTEX || type == VTK_LINE || type == VTK_POLY_LINE;
}

// The data set a .vtu or .vtk file holds, kept alive by the returned pointer.
vtkSmartPointer<vtkDataSet> read_vtk_data_set(const std::filesystem::path& file, bool xml) {
  vtkSmartPointer<vtkDataObject> output;
  if (xml) {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    const ReaderErrors errors(*reader);
    reader->SetParserErrorObserver(errors.command());
    reader->SetFileName(file.c_str());
    reader->Update();
    errors.check(*reader, file, "VTK XML unstructured grid (.vtu) file");
    output = reader->GetOutputDataObject(0);
  } else {
    vtkNew<vtkGenericDataObjectReader> reader;
    const ReaderErrors errors(*reader);
    reader->SetFileName(file.c_str());
    reader->Update();
    errors.check(*reader, file, "legacy VTK (.vtk) file");
    output = reader->GetOutput();
  }
  vtkSmartPointer<vtkDataSet> data = vtkDataSet::SafeDownCast(output);
  if (!data)
    throw MeshImportError(fmt::format("{}: holds no VTK data set (expected an unstructured grid or polydata{})",
                                      shown(file), output ? fmt::format(", found {}", output->GetClassName()) : ""));
  return data;
}

}  // namespace

MeshFileFormat mesh_file_format(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".vtu" || ext == ".vtk") return MeshFileFormat::vtk_quads;
  if (ext == ".stl") return MeshFileFormat::stl_triangles;
  return MeshFileFormat::unknown;
}

ShellMesh read_quad_mesh(const std::filesystem::path& file) {
  keep_vtk_on_calling_thread();
  require_readable(file);
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".vtu" && ext != ".vtk")
    throw MeshImportError(fmt::format("{}: expected a .vtu or .vtk file for a quad mesh", shown(file)));
  if (ext == ".vtk") check_legacy_vtk_file(file);
  const vtkSmartPointer<vtkDataSet> data = read_vtk_data_set(file, ext == ".vtu");

  ShellMesh mesh;
  mesh.points = finite_points(*data, file);
  const vtkIdType cells = data->GetNumberOfCells();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells; ++c) {
    const int type = data->GetCellType(c);
    if (carries_no_surface(type)) continue;
    if (type != VTK_QUAD)
      throw MeshImportError(fmt::format("{}: cell {} is a {}; a shell mesh takes quads (VTK_QUAD, type {}) only",
                                        shown(file), c, cell_type_name(type), static_cast<int>(VTK_QUAD)));
    data->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != 4)
      throw MeshImportError(fmt::format("{}: cell {} is a quad with {} points", shown(file), c, ids->GetNumberOfIds()));
    std::array<std::uint32_t, 4> q{};
    for (int k = 0; k < 4; ++k) {
      const vtkIdType p = ids->GetId(k);
      // The legacy reader does not check that cells name existing points.
      if (p < 0 || p >= static_cast<vtkIdType>(mesh.points.size()))
        throw MeshImportError(fmt::format("{}: cell {} names point {}, but the file has {} points", shown(file), c, p,
                                          mesh.points.size()));
      q[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(p);
    }
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b)
        if (q[static_cast<std::size_t>(a)] == q[static_cast<std::size_t>(b)])
          throw MeshImportError(fmt::format("{}: cell {} (a quad) uses point {} twice", shown(file), c,
                                            q[static_cast<std::size_t>(a)]));
    if (is_bow_tie(mesh.points, q))
      throw MeshImportError(fmt::format("{}: cell {} (a quad) is self-intersecting (a bow-tie): two of its edges cross; "
                                        "its corners are out of order around its edge",
                                        shown(file), c));
    if (is_flat(mesh.points, q, quad_area(mesh.points, q)))
      throw MeshImportError(fmt::format("{}: cell {} (a quad) is degenerate: it has no area", shown(file), c));
    // The shell element and the quad facet both take convex quads with
    // corners in order around the edge; a bow-tie or an arrowhead is a
    // mesh error, caught here where the file's cell can still be named.
    if (shell_geometry({mesh.points[q[0]], mesh.points[q[1]], mesh.points[q[2]], mesh.points[q[3]]}).inverted)
      throw MeshImportError(fmt::format("{}: cell {} (a quad) is not convex: a corner of 180 degrees or more, or "
                                        "corners out of order around its edge",
                                        shown(file), c));
    mesh.quads.push_back(q);
  }
  if (mesh.quads.empty())
    throw MeshImportError(fmt::format("{}: the mesh has no quads ({} points, {} cells)", shown(file),
                                      mesh.points.size(), cells));
  std::vector<bool> used(mesh.points.size(), false);
  for (const auto& q : mesh.quads)
    for (const std::uint32_t p : q) used[p] = true;
  const auto unused = std::find(used.begin(), used.end(), false);
  if (unused != used.end())
    throw MeshImportError(fmt::format("{}: point {} belongs to no quad (it would be a node without mass); "
                                      "remove unused points",
                                      shown(file), unused - used.begin()));
  return mesh;
}

TetrahedronCells read_tetrahedron_cells(const std::filesystem::path& file) {
  keep_vtk_on_calling_thread();
  require_readable(file);
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".vtu" && ext != ".vtk")
    throw MeshImportError(fmt::format("{}: expected a .vtu or .vtk file for a tetrahedral mesh", shown(file)));
  if (ext == ".vtk") check_legacy_vtk_file(file);
  const vtkSmartPointer<vtkDataSet> data = read_vtk_data_set(file, ext == ".vtu");
  TetrahedronCells out;
  out.points = finite_points(*data, file);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
    const int type = data->GetCellType(c);
    if (carries_no_surface(type) || type == VTK_TRIANGLE) continue;
    if (type != VTK_TETRA)
      throw MeshImportError(fmt::format("{}: cell {} is a {}; a solid mesh takes 4-node tetrahedra (VTK_TETRA, type {}) "
                                        "only",
                                        shown(file), c, cell_type_name(type), static_cast<int>(VTK_TETRA)));
    data->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != 4)
      throw MeshImportError(
          fmt::format("{}: cell {} is a tetrahedron with {} points", shown(file), c, ids->GetNumberOfIds()));
    std::array<std::uint32_t, 4> t{};
    for (int k = 0; k < 4; ++k) {
      const vtkIdType p = ids->GetId(k);
      if (p < 0 || p >= static_cast<vtkIdType>(out.points.size()))
        throw MeshImportError(fmt::format("{}: cell {} names point {}, but the file has {} points", shown(file), c, p,
                                          out.points.size()));
      t[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(p);
    }
    out.tets.push_back(t);
    out.cell.push_back(static_cast<std::size_t>(c));
  }
  return out;
}

TriangleMesh read_triangle_mesh(const std::filesystem::path& file) {
  keep_vtk_on_calling_thread();
  require_readable(file);
  check_stl_file(file);
  vtkNew<vtkSTLReader> reader;
  const ReaderErrors errors(*reader);
  reader->SetFileName(file.c_str());
  // STL repeats each corner for every triangle; one point per corner
  // position makes neighbours share nodes, so that contact finds edges and
  // vertices once (on by default; said here because facet contact needs it).
  reader->MergingOn();
  reader->ScalarTagsOff();
  reader->Update();
  errors.check(*reader, file, "STL file");
  vtkPolyData* data = reader->GetOutput();
  if (!data || data->GetNumberOfCells() == 0)
    throw MeshImportError(fmt::format("{}: the file holds no triangles", shown(file)));

  TriangleMesh mesh;
  mesh.points = finite_points(*data, file);
  const vtkIdType cells = data->GetNumberOfCells();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells; ++c) {
    data->GetCellPoints(c, ids);
    if (ids->GetNumberOfIds() != 3)
      throw MeshImportError(fmt::format("{}: facet {} has {} corners", shown(file), c, ids->GetNumberOfIds()));
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(ids->GetId(k));
    if (is_flat(mesh.points, t, triangle_area(mesh.points, t)))
      throw MeshImportError(fmt::format("{}: triangle {} is degenerate: it has no area", shown(file), c));
    mesh.triangles.push_back(t);
  }
  // Triangles the reader dropped may leave points that no triangle uses;
  // they would be nodes without mass, so they go (STL has no point ids to keep).
  std::vector<std::uint32_t> renumbered(mesh.points.size(), kUnused);
  std::vector<Vec3> kept;
  for (auto& t : mesh.triangles)
    for (std::uint32_t& p : t) {
      if (renumbered[p] == kUnused) {
        renumbered[p] = static_cast<std::uint32_t>(kept.size());
        kept.push_back(mesh.points[p]);
      }
      p = renumbered[p];
    }
  mesh.points = std::move(kept);
  return mesh;
}

}  // namespace gfem
