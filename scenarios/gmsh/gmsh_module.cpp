#include "scenarios/gmsh/gmsh_module.hpp"

#include <fmt/format.h>
#include <gmsh.h>

#include <algorithm>
#include <mutex>
#include <stdexcept>

namespace gfem {

namespace {

constexpr int kTetrahedronType = 4;  // Gmsh's 4-node tetrahedron
constexpr int kRandomSeed = 1;       // any fixed value: a reproducible insertion order

// Gmsh's process-wide state, initialised and finalised around one use.
class GmshSession {
 public:
  GmshSession() : lock_(mutex()) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 0);
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::option::setNumber("Mesh.RandomSeed", kRandomSeed);
  }
  ~GmshSession() { gmsh::finalize(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::unique_lock<std::mutex> lock_;
};

// Refuses a 3-D element that is not a 4-node tetrahedron, naming the first.
void require_only_tetrahedra() {
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 3);
  for (const int type : types) {
    if (type == kTetrahedronType) continue;
    std::vector<std::size_t> tags, nodes;
    gmsh::model::mesh::getElementsByType(type, tags, nodes);
    std::string name;
    int dim = 0, order = 0, count = 0, primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(type, name, dim, order, count, local, primary);
    throw std::runtime_error(fmt::format("element {} is a {} (Gmsh element type {}, {} nodes); a solid mesh takes "
                                         "4-node tetrahedra (type 4) only",
                                         tags.empty() ? 0 : tags.front(), name, type, count));
  }
}

std::map<std::string, std::vector<std::uint32_t>> physical_groups(const std::map<std::size_t, std::uint32_t>& point_of_tag) {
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
      if (const auto it = point_of_tag.find(n); it != point_of_tag.end()) set.push_back(it->second);
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    if (set.empty()) sets.erase(name);
  }
  return sets;
}

// The current model's tetrahedra and the nodes they use.
GmshTetrahedra current_tetrahedra() {
  require_only_tetrahedra();
  std::vector<std::size_t> tags;
  std::vector<double> xyz, parametric;
  gmsh::model::mesh::getNodes(tags, xyz, parametric, -1, -1, true, false);
  std::map<std::size_t, std::size_t> coordinate_of_tag;
  for (std::size_t k = 0; k < tags.size(); ++k) coordinate_of_tag.emplace(tags[k], k);
  std::vector<std::size_t> element_tags, node_tags;
  gmsh::model::mesh::getElementsByType(kTetrahedronType, element_tags, node_tags);
  GmshTetrahedra out;
  out.element_tag = element_tags;
  // Points in the order of their tags, only those a tetrahedron uses.
  std::vector<std::size_t> used(node_tags);
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  std::map<std::size_t, std::uint32_t> point_of_tag;
  for (const std::size_t tag : used) {
    const auto it = coordinate_of_tag.find(tag);
    if (it == coordinate_of_tag.end())
      throw std::runtime_error(fmt::format("a tetrahedron names node {}, which the file does not define", tag));
    point_of_tag.emplace(tag, static_cast<std::uint32_t>(out.points.size()));
    out.points.emplace_back(xyz[3 * it->second], xyz[3 * it->second + 1], xyz[3 * it->second + 2]);
  }
  for (const std::size_t tag : tags)
    if (!point_of_tag.contains(tag)) out.unused_tags.push_back(tag);
  out.tets.resize(element_tags.size());
  for (std::size_t e = 0; e < element_tags.size(); ++e)
    for (std::size_t a = 0; a < 4; ++a) out.tets[e][a] = point_of_tag.at(node_tags[4 * e + a]);
  out.node_sets = physical_groups(point_of_tag);
  return out;
}

// Gmsh throws its messages as std::string.
template <class Body>
GmshTetrahedra guarded(Body&& body) {
  try {
    return body();
  } catch (const std::string& gmsh_message) {
    throw std::runtime_error(gmsh_message);
  }
}

// Meshes the current model's volumes with edges of about size_m.
GmshTetrahedra mesh_volumes(double size_m) {
  gmsh::model::occ::synchronize();
  gmsh::option::setNumber("Mesh.MeshSizeMin", size_m);
  gmsh::option::setNumber("Mesh.MeshSizeMax", size_m);
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);  // Delaunay
  gmsh::model::mesh::generate(3);
  return current_tetrahedra();
}

GmshTetrahedra cylinder(const Vec3& base_m, const Vec3& axis_m, double radius_m, double size_m) {
  return guarded([&] {
    const GmshSession session;
    gmsh::model::add("cylinder");
    gmsh::model::occ::addCylinder(base_m.x(), base_m.y(), base_m.z(), axis_m.x(), axis_m.y(), axis_m.z(), radius_m);
    return mesh_volumes(size_m);
  });
}

GmshTetrahedra sphere(const Vec3& centre_m, double radius_m, double size_m) {
  return guarded([&] {
    const GmshSession session;
    gmsh::model::add("sphere");
    gmsh::model::occ::addSphere(centre_m.x(), centre_m.y(), centre_m.z(), radius_m);
    return mesh_volumes(size_m);
  });
}

// Gmsh reports some failures (a file it cannot open) to its logger only.
GmshTetrahedra read_msh(const std::string& file) {
  return guarded([&] {
    const GmshSession session;
    std::string error;
    try {
      gmsh::open(file);
      gmsh::logger::getLastError(error);
    } catch (const std::string& gmsh_message) {
      error = gmsh_message;
    }
    if (!error.empty())
      throw std::runtime_error(fmt::format("cannot be read: it is not a valid Gmsh mesh file (Gmsh: {})", error));
    return current_tetrahedra();
  });
}

constexpr GmshModule kModule{cylinder, sphere, read_msh};

}  // namespace

}  // namespace gfem

extern "C" const gfem::GmshModule* gfem_gmsh_module() { return &gfem::kModule; }
