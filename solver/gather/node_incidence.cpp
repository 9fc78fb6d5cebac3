#include "solver/gather/node_incidence.hpp"

#include "solver/core/csr.hpp"

namespace gfem {

void build_incidence(NodeIncidence& incidence, const PairList& pairs, const SphereElements& spheres,
                     std::size_t node_count, bool second_is_sphere) {
  // Pairs in key order, so each node's entries are in pair order.
  build_csr(incidence.start, incidence.entry, node_count, [&](auto&& emit) {
    for (std::uint32_t p = 0; p < pairs.size(); ++p) {
      emit(spheres.node[pairs.first[p]], 2 * p);
      if (second_is_sphere) emit(spheres.node[pairs.second[p]], 2 * p + 1);
    }
  });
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
