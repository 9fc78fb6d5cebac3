#include "scenarios/solid_input.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>
#include <string_view>

#include "scenarios/parse_helpers.hpp"
#include "scenarios/solid_mesh.hpp"
#include "scenarios/toml_reader.hpp"
#include "scenarios/wall_input.hpp"

namespace gfem {

namespace {

// The default is the updated Lagrangian rate form: it takes large rotations
// of the block as it stands, and is the form the tetrahedron was validated in
// first (docs/solids.md).
TetFormulation parse_formulation(const TableReader& t) {
  if (!t.has("formulation")) return TetFormulation::updated_lagrangian;
  const std::string text = t.string("formulation");
  if (text == "updated_lagrangian") return TetFormulation::updated_lagrangian;
  if (text == "almansi") return TetFormulation::almansi;
  if (text == "linear") return TetFormulation::linear;
  t.fail("formulation", fmt::format("unknown formulation '{}': expected \"updated_lagrangian\", \"almansi\" or "
                                    "\"linear\"", text));
}

SolidMesh generate_box(const TableReader& t) {
  const Vec3 corner = t.vector("corner");
  const Vec3 size = t.vector("size");
  for (int d = 0; d < 3; ++d)
    if (!(size[d] > 0.0) || !std::isfinite(size[d]))
      t.fail_at("size", static_cast<std::size_t>(d), fmt::format("must be a finite length > 0 m, not {}", size[d]));
  const double element_size = t.positive("element_size");
  try {
    return tetrahedral_box(corner, size, element_size, kMaxSolidMeshTets);
  } catch (const std::invalid_argument& e) {
    t.fail("element_size", e.what());
  }
}

// The mesh's nodes, elements and boundary facets (half thickness 0: the
// mesh's faces are the body's surface), appended to the model.
void add_solid(const SolidMesh& mesh, std::uint16_t material, TetFormulation how, const Vec3& velocity,
               std::uint32_t body, Model& model, WallSource& wall) {
  TetElements& tets = solid_elements(model);
  wall.first_node = static_cast<std::uint32_t>(model.nodes.size());
  wall.node_count = static_cast<std::uint32_t>(mesh.points.size());
  wall.element_kind = kind_index<TetKind>;
  wall.first_element = static_cast<std::uint32_t>(tets.size());
  wall.element_count = static_cast<std::uint32_t>(mesh.tets.size());
  wall.first_facet = static_cast<std::uint32_t>(model.facets.size());
  wall.facet_count = static_cast<std::uint32_t>(mesh.boundary.size());
  // A tetrahedron's nodes have no rotations (no inertia, no moments): marked
  // fixed, as a rigid wall's, so that no check asks them for an inertia.
  constexpr DofMask kRotations = 0x38;
  for (const Vec3& x : mesh.points) {
    const std::size_t v = model.nodes.add(x, 0.0, 0.0);
    model.nodes.velocity[v] = velocity;
    model.nodes.fixed[v] = kRotations;
  }
  for (const auto& t : mesh.tets)
    tets.add({wall.first_node + t[0], wall.first_node + t[1], wall.first_node + t[2], wall.first_node + t[3]},
             material, how, model.nodes);
  for (const auto& f : mesh.boundary)
    model.facets.add({wall.first_node + f[0], wall.first_node + f[1], wall.first_node + f[2], kNoNode}, 0.0, material,
                     body);
}

// Node-to-surface contact (docs/solids.md, "Contact between bodies") uses the
// interaction of the solid's material with every other surface it may touch:
// planes, shells, rigid walls and the solids read before it (the later ones
// check against this one). Without one the run could not choose a friction.
void require_surface_interactions(const TableReader& t, const Model& model, std::uint16_t material) {
  const auto require = [&](std::uint16_t other, std::string_view what) {
    if (!model.interactions.has(material, other))
      t.fail("material", fmt::format("no [[interaction]] for materials ('{}', '{}'), which the solid's nodes touch on {}",
                                     model.materials[material].name, model.materials[other].name, what));
  };
  for (const Plane& plane : model.planes) require(plane.material, "a plane");
  for (std::size_t f = 0; f < model.facets.size(); ++f)
    require(model.facets.material[f], model.facets.body[f] == kNoBody ? "a wall or shell" : "another solid");
}

}  // namespace

void read_solid_meshes(const toml::table& root, const std::string& file,
                       const std::map<std::string, std::uint16_t>& material_index, Scenario& out) {
  const toml::array* array = array_of_tables(root, "solid_mesh", file);
  if (!array) return;
  Model& model = out.model;
  int number = 0;
  for (const auto& node : *array) {
    const toml::table& table = *node.as_table();
    const std::string entry = fmt::format("[[solid_mesh]] #{}", ++number);
    const TableReader t(table, entry, file,
                        {"name", "shape", "material", "formulation", "corner", "size", "element_size", "velocity",
                         "support", "contact_penalty"});
    const std::string shape = t.string("shape");
    if (shape != "box") t.fail("shape", fmt::format("unknown shape '{}': expected \"box\"", shape));
    WallSource wall;
    wall.name = t.string("name");
    wall.entry = entry;
    wall.where = t.where();
    for (const WallSource& other : out.walls)
      if (other.name == wall.name) t.fail("name", fmt::format("'{}' names {} already", wall.name, other.entry));
    const std::uint16_t material = material_named(t, "material", material_index);
    for (const std::uint16_t s : model.spheres.material)
      if (!model.interactions.has(s, material))
        t.fail("material", fmt::format("no [[interaction]] for materials ('{}', '{}')", model.materials[s].name,
                                       model.materials[material].name));
    require_surface_interactions(t, model, material);
    const double penalty = t.optional_positive("contact_penalty").value_or(kDefaultContactPenaltyFactor);
    if (penalty > kLargestContactPenaltyFactor)
      t.fail("contact_penalty", fmt::format("must be at most {}, not {}: stiffer node contacts chatter and gain energy "
                                            "(docs/solids.md)", kLargestContactPenaltyFactor, penalty));
    const TetFormulation how = parse_formulation(t);
    wall.size_key = "element_size";
    wall.size_where = t.where("element_size");
    const SolidMesh mesh = generate_box(t);
    const auto body = static_cast<std::uint32_t>(number - 1);
    add_solid(mesh, material, how, t.optional_vector("velocity").value_or(Vec3::Zero()), body, model, wall);
    add_contact_nodes(model.contact_nodes, model.facets, wall.first_facet, wall.facet_count, solid_elements(model),
                      wall.first_element, wall.element_count, body, material, model.materials, penalty,
                      model.nodes);
    read_supports(table, t, file, ShellMesh{mesh.points, {}, mesh.node_sets}, wall.first_node, model, true);
    out.walls.push_back(std::move(wall));
  }
}

}  // namespace gfem
