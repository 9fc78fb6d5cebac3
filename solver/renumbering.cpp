#include "solver/renumbering.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace gfem {

namespace {

bool is_permutation_of_positions(std::span<const std::uint32_t> order, std::size_t n) {
  if (order.size() != n) return false;
  std::vector<std::uint8_t> seen(n, 0);
  for (const std::uint32_t old : order) {
    if (old >= n || seen[old]) return false;
    seen[old] = 1;
  }
  return true;
}

// field[node[k]] takes what field[node[order[k]]] held.
template <class T>
void move_between_sphere_nodes(std::vector<T>& field, const std::vector<std::uint32_t>& node,
                               std::span<const std::uint32_t> order) {
  const std::vector<T> before = field;
  for (std::size_t k = 0; k < order.size(); ++k) field[node[k]] = before[node[order[k]]];
}

template <class T>
void permute(std::vector<T>& field, std::span<const std::uint32_t> order) {
  const std::vector<T> before = field;
  for (std::size_t k = 0; k < order.size(); ++k) field[k] = before[order[k]];
}

void move_node_data(NodeStore& n, const std::vector<std::uint32_t>& node, std::span<const std::uint32_t> order) {
  move_between_sphere_nodes(n.position, node, order);
  move_between_sphere_nodes(n.velocity, node, order);
  move_between_sphere_nodes(n.angular_velocity, node, order);
  move_between_sphere_nodes(n.force, node, order);
  move_between_sphere_nodes(n.torque, node, order);
  move_between_sphere_nodes(n.contact_force, node, order);
  move_between_sphere_nodes(n.mass, node, order);
  move_between_sphere_nodes(n.rotary_inertia, node, order);
  move_between_sphere_nodes(n.fixed, node, order);
  move_between_sphere_nodes(n.id, node, order);
}

void remap(std::vector<std::uint32_t>& sphere_index, const std::vector<std::uint32_t>& position_of) {
  for (std::uint32_t& i : sphere_index) i = position_of[i];
}

}  // namespace

void permute_spheres(Model& model, std::span<const std::uint32_t> order) {
  SphereElements& s = model.spheres;
  if (!is_permutation_of_positions(order, s.size()))
    throw std::invalid_argument("permute_spheres: the order is not a permutation of the spheres");
  permute(s.radius, order);
  permute(s.material, order);
  permute(s.id, order);
  move_node_data(model.nodes, s.node, order);
  // A point load stays on its node's data, which has moved to another slot.
  std::vector<std::uint32_t> new_slot(model.nodes.size());
  std::iota(new_slot.begin(), new_slot.end(), 0u);
  for (std::size_t k = 0; k < order.size(); ++k) new_slot[s.node[order[k]]] = s.node[k];
  for (Model::PointLoad& load : model.point_loads) load.node = new_slot[load.node];
  std::sort(model.point_loads.begin(), model.point_loads.end(),
            [](const Model::PointLoad& a, const Model::PointLoad& b) { return a.node < b.node; });
}

void permute_spheres(ContactState& c, const Model& model, std::span<const std::uint32_t> order) {
  if (!is_permutation_of_positions(order, model.spheres.size()))
    throw std::invalid_argument("permute_spheres: the order is not a permutation of the spheres");
  std::vector<std::uint32_t> position_of(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) position_of[order[k]] = static_cast<std::uint32_t>(k);
  remap(c.sphere_pairs.first, position_of);
  remap(c.sphere_pairs.second, position_of);
  remap(c.plane_pairs.first, position_of);
  remap(c.facet_contacts.pairs.first, position_of);
  // Scratch of the merge; its sphere indices would be stale.
  c.previous_pairs = PairList{};
  c.previous_facet_contacts = FacetContactList{};
  if (c.position_at_build.size() == model.nodes.size())
    move_between_sphere_nodes(c.position_at_build, model.spheres.node, order);
  c.sizes = classify_sizes(model.spheres);
  c.sphere_by_id = spheres_by_id(model.spheres);
  // The gather maps go by node: remade, so that the state holds together
  // even before the next step rebuilds everything (the grid is per sphere).
  build_incidence(c.sphere_incidence, c.sphere_pairs, model.spheres, model.nodes.size(), true);
  build_incidence(c.plane_incidence, c.plane_pairs, model.spheres, model.nodes.size(), false);
  build_facet_incidence(c.facet_incidence, c.facet_contacts, model);
  c.rebuild_due = true;
}

std::vector<std::uint32_t> order_of_ids(const SphereElements& spheres, std::span<const GlobalId> ids) {
  if (ids.size() != spheres.size()) return {};
  const std::vector<std::uint32_t> by_id = spheres_by_id(spheres);
  std::vector<std::uint32_t> order(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const auto at = std::lower_bound(by_id.begin(), by_id.end(), ids[k],
                                     [&](std::uint32_t i, GlobalId id) { return spheres.id[i] < id; });
    if (at == by_id.end() || spheres.id[*at] != ids[k]) return {};
    order[k] = *at;
  }
  return is_permutation_of_positions(order, spheres.size()) ? order : std::vector<std::uint32_t>{};
}

}  // namespace gfem
