#include "scenarios/imported_wall.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "solver/contact/facet_contact_selection.hpp"

namespace gfem {

namespace {

template <typename Points>
void place(Points& points, double scale, const Vec3& shift, const TableReader& t, const std::string& shown) {
  for (Vec3& x : points) {
    x = scale * x + shift;
    if (!x.allFinite()) t.fail("scale", fmt::format("{}: scale and translate take a point out of range", shown));
  }
}

}  // namespace

ImportedMesh import_wall_mesh(const TableReader& t, const std::string& scenario_file, bool rigid) {
  const std::string name = t.string("file");
  if (name.empty()) t.fail("file", "names no file");
  // Relative to the scenario, not to wherever gfem is started from, so that a
  // scenario and its meshes move together.
  const std::filesystem::path path = std::filesystem::path(scenario_file).parent_path() / name;
  const double scale = t.optional_positive("scale").value_or(1.0);
  const Vec3 shift = t.optional_vector("translate").value_or(Vec3::Zero());
  const MeshFileFormat format = mesh_file_format(path);
  if (format == MeshFileFormat::unknown)
    t.fail("file", fmt::format("'{}': expected a .vtu or .vtk file (quads) or an .stl file (triangles)", name));
  if (format == MeshFileFormat::stl_triangles && !rigid)
    t.fail("file", fmt::format("'{}' is an STL surface: its triangles can only make a rigid wall (gfem's shells are "
                               "quads); set rigid = true",
                               name));
  ImportedMesh out;
  try {
    if (format == MeshFileFormat::stl_triangles) {
      out.triangles = read_triangle_mesh(path);
    } else {
      out.quads = read_quad_mesh(path);
    }
  } catch (const MeshImportError& e) {
    t.fail("file", e.what());
  }
  if (out.triangles) place(out.triangles->points, scale, shift, t, path.string());
  place(out.quads.points, scale, shift, t, path.string());
  return out;
}

ShellMesh add_rigid_triangle_wall(const TriangleMesh& mesh, double thickness_m, std::uint16_t material,
                                  Model& model, WallSource& wall) {
  wall.first_node = static_cast<std::uint32_t>(model.nodes.size());
  wall.node_count = static_cast<std::uint32_t>(mesh.points.size());
  wall.first_element = static_cast<std::uint32_t>(shell_elements(model).size());
  wall.element_count = 0;
  wall.first_facet = static_cast<std::uint32_t>(model.facets.size());
  for (const Vec3& x : mesh.points) model.nodes.add(x, 0.0, 0.0);
  const double density = model.materials[material].density;
  for (const auto& tri : mesh.triangles) {
    const std::uint32_t a = wall.first_node + tri[0], b = wall.first_node + tri[1], c = wall.first_node + tri[2];
    model.facets.add({a, b, c, kNoNode}, 0.5 * thickness_m, material);
    const auto& x = model.nodes.position;
    const double area = 0.5 * (x[b] - x[a]).cross(x[c] - x[a]).norm();
    for (const std::uint32_t corner : {a, b, c}) model.nodes.mass[corner] += density * thickness_m * area / 3.0;
  }
  for (std::uint32_t v = wall.first_node; v < wall.first_node + wall.node_count; ++v)
    model.nodes.fixed[v] = kAllDofsFixed;
  wall.facet_count = static_cast<std::uint32_t>(model.facets.size()) - wall.first_facet;
  ShellMesh points;
  points.points = mesh.points;
  return points;
}

}  // namespace gfem
