#include "scenarios/gmsh_session.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>

namespace gfem {

namespace {

// Gmsh has one state per process: one session at a time.
std::mutex& gmsh_mutex() {
  static std::mutex m;
  return m;
}

constexpr int kTetrahedronType = 4;  // Gmsh's 4-node tetrahedron
constexpr int kRandomSeed = 1;       // any fixed value: reproducible Delaunay insertion order

}  // namespace

GmshSession::GmshSession() : lock_(gmsh_mutex()) {
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 0);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::option::setNumber("Mesh.RandomSeed", kRandomSeed);
}

GmshSession::~GmshSession() { gmsh::finalize(); }

GmshSession::Tetrahedra GmshSession::tetrahedra() const {
  std::vector<std::size_t> tags;
  std::vector<double> xyz, parametric;
  gmsh::model::mesh::getNodes(tags, xyz, parametric, -1, -1, true, false);
  std::map<std::size_t, std::size_t> coordinate_of_tag;
  for (std::size_t k = 0; k < tags.size(); ++k) coordinate_of_tag.emplace(tags[k], k);
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 3);
  for (const int type : types) {
    if (type == kTetrahedronType) continue;
    std::vector<std::size_t> tags_of_type, nodes_of_type;
    gmsh::model::mesh::getElementsByType(type, tags_of_type, nodes_of_type);
    std::string name;
    int dim = 0, order = 0, count = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(type, name, dim, order, count, local, primary);
    throw GmshError(fmt::format("element {} is a {} (Gmsh element type {}, {} nodes); a solid mesh takes 4-node "
                                "tetrahedra (type 4) only",
                                tags_of_type.empty() ? 0 : tags_of_type.front(), name, type, count));
  }
  std::vector<std::size_t> element_tags, node_tags;
  gmsh::model::mesh::getElementsByType(kTetrahedronType, element_tags, node_tags);
  Tetrahedra out;
  out.element_tag = element_tags;
  // Points in the order of their tags, only those a tetrahedron uses.
  std::vector<std::size_t> used(node_tags);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  for (const std::size_t tag : used) {
    const auto it = coordinate_of_tag.find(tag);
    if (it == coordinate_of_tag.end())
      throw GmshError(fmt::format("a tetrahedron names node {}, which the file does not define", tag));
    out.point_of_tag.emplace(tag, static_cast<std::uint32_t>(out.points.size()));
    out.points.emplace_back(xyz[3 * it->second], xyz[3 * it->second + 1], xyz[3 * it->second + 2]);
  }
  for (const std::size_t tag : tags)
    if (!out.point_of_tag.contains(tag)) out.unused_tags.push_back(tag);
  out.tets.resize(element_tags.size());
  for (std::size_t e = 0; e < element_tags.size(); ++e)
    for (std::size_t a = 0; a < 4; ++a) out.tets[e][a] = out.point_of_tag.at(node_tags[4 * e + a]);
  return out;
}

std::map<std::string, std::vector<std::uint32_t>> GmshSession::physical_groups(const Tetrahedra& t) const {
  std::map<std::string, std::vector<std::uint32_t>> sets;
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups);
  for (const auto& [dim, tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, tag, name);
    if (name.empty()) continue;
    std::vector<std::size_t> tags;
    std::vector<double> xyz;
    gmsh::model::mesh::getNodesForPhysicalGroup(dim, tag, tags, xyz);
    std::vector<std::uint32_t>& set = sets[name];
    for (const std::size_t n : tags)
      if (const auto it = t.point_of_tag.find(n); it != t.point_of_tag.end()) set.push_back(it->second);
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    if (set.empty()) sets.erase(name);
  }
  return sets;
}

}  // namespace gfem
