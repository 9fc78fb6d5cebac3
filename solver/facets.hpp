#pragma once
// The contact surfaces of walls: facets, each a shell quad's mid-surface or a
// rigid triangle, by the node-store ids of its corners. Shell facets move
// with their element's nodes; rigid triangles hang on fully fixed nodes.
#include <array>
#include <cstdint>
#include <vector>

#include "solver/contact/facet_contact_selection.hpp"

namespace gfem {

inline constexpr std::uint32_t kNoBody = 0xffffffffu;

struct Facets {
  std::vector<std::array<std::uint32_t, 4>> nodes;  // corners; a triangle's nodes[3] is kNoNode
  // m: the contact surface lies this far off the facet on either side (half
  // the wall's thickness, for shells and rigid walls alike: a mesh is the
  // wall's mid-surface), so spheres touch the wall's faces.
  std::vector<double> half_thickness;
  std::vector<std::uint16_t> material;
  // The deformable body whose boundary the facet is (a [[solid_mesh]]'s
  // index, solver/contact/contact_nodes.hpp), or kNoBody: a shell's or a
  // rigid wall's. A body's facets are one-sided (outward) and its own
  // contact nodes do not touch them (no self-contact).
  std::vector<std::uint32_t> body;

  std::size_t size() const { return nodes.size(); }
  bool is_triangle(std::size_t f) const { return nodes[f][3] == kNoNode; }
  std::size_t corner_count(std::size_t f) const { return is_triangle(f) ? 3 : 4; }
  std::size_t add(const std::array<std::uint32_t, 4>& corners, double half_thickness_m, std::uint16_t material_index,
                  std::uint32_t body_index = kNoBody) {
    nodes.push_back(corners);
    half_thickness.push_back(half_thickness_m);
    material.push_back(material_index);
    body.push_back(body_index);
    return nodes.size() - 1;
  }
};

}  // namespace gfem
