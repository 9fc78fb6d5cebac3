#pragma once
// CSR map from each node to the force records that act on it, in a fixed
// order (docs/architecture.md rule 1): the gather stage sums along it, so
// the total on a node never depends on how threads split the pairs.
#include <cstdint>
#include <vector>

#include "solver/contact/facet_contacts.hpp"
#include "solver/model.hpp"
#include "solver/contact/pair_list.hpp"

namespace gfem {

struct NodeIncidence {
  std::vector<std::uint32_t> start;  // per node, + 1 sentinel
  // pair index * 2 + role; role 0: the node is the pair's first element, 1: second.
  std::vector<std::uint32_t> entry;
};

// Records of sphere-sphere pairs act on both spheres' nodes; records of
// sphere-plane pairs (second_is_sphere = false) only on the sphere's.
void build_incidence(NodeIncidence& incidence, const PairList& pairs, const SphereElements& spheres,
                     std::size_t node_count, bool second_is_sphere);

// Sums the contact records onto nodes [begin, end): contact_force, and
// force and torque, which it overwrites (internal forces are added after).
void gather_contact_forces(NodeStore& nodes, const NodeIncidence& sphere_incidence,
                           const PairList& sphere_pairs, const NodeIncidence& plane_incidence,
                           const PairList& plane_pairs, const FacetIncidence& facet_incidence,
                           const FacetContactList& facet_contacts, std::size_t begin, std::size_t end);

}  // namespace gfem
