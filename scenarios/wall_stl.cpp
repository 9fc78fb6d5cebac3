#include "scenarios/wall_stl.hpp"

#include <fmt/format.h>

namespace gfem {

TriangleMesh wall_triangles(const Model& model, const WallSource& wall) {
  TriangleMesh mesh;
  const auto& x = model.nodes.position;
  mesh.points.assign(x.begin() + wall.first_node, x.begin() + wall.first_node + wall.node_count);
  for (std::uint32_t f = wall.first_facet; f < wall.first_facet + wall.facet_count; ++f) {
    const auto& c = model.facets.nodes[f];
    auto local = [&](std::size_t k) { return c[k] - wall.first_node; };
    mesh.triangles.push_back({local(0), local(1), local(2)});
    if (!model.facets.is_triangle(f)) mesh.triangles.push_back({local(0), local(2), local(3)});
  }
  return mesh;
}

std::string stl_text(const std::string& solid_name, const TriangleMesh& mesh) {
  std::string text = fmt::format("solid {}\n", solid_name);
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.points[t[0]];
    const Vec3& b = mesh.points[t[1]];
    const Vec3& c = mesh.points[t[2]];
    const Vec3 n = (b - a).cross(c - a).normalized();
    fmt::format_to(std::back_inserter(text), "  facet normal {} {} {}\n    outer loop\n", n.x(), n.y(), n.z());
    for (const Vec3* p : {&a, &b, &c})
      fmt::format_to(std::back_inserter(text), "      vertex {} {} {}\n", p->x(), p->y(), p->z());
    text += "    endloop\n  endfacet\n";
  }
  text += fmt::format("endsolid {}\n", solid_name);
  return text;
}

}  // namespace gfem
