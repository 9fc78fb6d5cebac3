#include "solver/gather/node_incidence.hpp"

namespace gfem {

void build_incidence(NodeIncidence& incidence, const PairList& pairs, const SphereElements& spheres,
                     std::size_t node_count, bool second_is_sphere) {
  incidence.start.assign(node_count + 1, 0);
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    ++incidence.start[spheres.node[pairs.first[p]] + 1];
    if (second_is_sphere) ++incidence.start[spheres.node[pairs.second[p]] + 1];
  }
  for (std::size_t v = 0; v < node_count; ++v) incidence.start[v + 1] += incidence.start[v];
  incidence.entry.resize(incidence.start[node_count]);
  std::vector<std::uint32_t> cursor(incidence.start.begin(), incidence.start.end() - 1);
  // Pairs in key order, so each node's entries are in pair order.
  for (std::uint32_t p = 0; p < pairs.size(); ++p) {
    incidence.entry[cursor[spheres.node[pairs.first[p]]]++] = 2 * p;
    if (second_is_sphere) incidence.entry[cursor[spheres.node[pairs.second[p]]]++] = 2 * p + 1;
  }
}

namespace {
void add_records(const NodeIncidence& incidence, const PairList& pairs, std::size_t node, Vec3& force,
                 Vec3& torque) {
  // Plain pointers and local sums: through the references the compiler must
  // assume that every += may move the vectors' data, and reloads them.
  const std::uint32_t* entry = incidence.entry.data();
  const std::uint8_t* engaged = pairs.engaged.data();
  const ForceRecord* record = pairs.record.data();
  Vec3 f = force, t = torque;
  for (std::uint32_t e = incidence.start[node], last = incidence.start[node + 1]; e < last; ++e) {
    const std::uint32_t pair = entry[e] >> 1;
    if (!engaged[pair]) continue;  // == !record.touching, from a denser array
    const ForceRecord& r = record[pair];
    if ((entry[e] & 1u) == 0) {
      f += r.force;
      t += r.torque_first;
    } else {
      f -= r.force;
      t += r.torque_second;
    }
  }
  force = f;
  torque = t;
}
}  // namespace

void gather_contact_forces(NodeStore& nodes, const NodeIncidence& sphere_incidence,
                           const PairList& sphere_pairs, const NodeIncidence& plane_incidence,
                           const PairList& plane_pairs, const FacetIncidence& facet_incidence,
                           const FacetContactList& facet_contacts, std::size_t begin, std::size_t end) {
  for (std::size_t v = begin; v < end; ++v) {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    add_records(sphere_incidence, sphere_pairs, v, force, torque);
    add_records(plane_incidence, plane_pairs, v, force, torque);
    if (!facet_incidence.start.empty()) add_facet_records(facet_incidence, facet_contacts, v, force, torque);
    nodes.contact_force[v] = force;
    nodes.force[v] = force;
    nodes.torque[v] = torque;
  }
}

}  // namespace gfem
