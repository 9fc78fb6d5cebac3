#include "solver/wall_loads.hpp"

#include "solver/contact/node_contacts.hpp"

namespace gfem {

Vec3 support_reaction(const Model& model, std::uint32_t node) {
  Vec3 reaction = Vec3::Zero();
  for (int k = 0; k < 3; ++k)
    if (model.nodes.fixed[node] & (1u << k))
      reaction[k] = -(model.nodes.force[node][k] + model.nodes.mass[node] * model.gravity[k]);
  return reaction;
}

namespace {

// Adds to `wall` the opposite of a contact's force F and torque on the body
// whose node is at x.
void add_reaction_of(WallLoad& wall, const ForceRecord& r, const Vec3& x, const Vec3& point) {
  wall.force -= r.force;
  wall.moment -= (x - point).cross(r.force) + r.torque_first;
}

}  // namespace

WallLoads measure_wall_loads(const Model& model, const std::vector<Vec3>& position, const PairList& plane_pairs,
                             const PairList& node_pairs, const WallLoadPlan& plan) {
  WallLoads loads;
  loads.planes.resize(model.planes.size());
  for (std::size_t p = 0; p < plane_pairs.size(); ++p) {
    const ForceRecord& r = plane_pairs.record[p];
    if (r.touching)
      add_reaction_of(loads.planes[plane_pairs.second[p]], r, position[model.spheres.node[plane_pairs.first[p]]],
                      plan.plane_points[plane_pairs.second[p]]);
  }
  for (std::size_t p = 0; p < node_pairs.size(); ++p) {
    const ForceRecord& r = node_pairs.record[p];
    if (r.touching && is_plane_target(node_pairs.second[p]))
      add_reaction_of(loads.planes[node_pairs.second[p] & ~kPlaneTarget], r,
                      position[model.contact_nodes.node[node_pairs.first[p]]],
                      plan.plane_points[node_pairs.second[p] & ~kPlaneTarget]);
  }
  for (const WallLoadPlan::Mesh& mesh : plan.meshes) {
    WallLoad wall;
    Vec3 reaction = Vec3::Zero();
    for (std::uint32_t v = mesh.first_node; v < mesh.first_node + mesh.node_count; ++v) {
      const Vec3& f = model.nodes.contact_force[v];
      wall.force += f;
      wall.moment += (position[v] - mesh.point).cross(f);
      reaction += support_reaction(model, v);
    }
    loads.meshes.push_back(wall);
    loads.reactions.push_back(reaction);
  }
  return loads;
}

}  // namespace gfem
