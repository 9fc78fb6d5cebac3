#pragma once
// Sphere-facet contacts: the candidates of the Verlet list (sorted by
// sphere, then facet), the history each keeps, and the kernel that turns one
// sphere's candidates into at most one contact per touched feature
// (facet_contact_selection.hpp) and its forces.
#include <array>
#include <cstdint>
#include <vector>

#include "solver/contact/contact_forces.hpp"
#include "solver/contact/facet_contact_selection.hpp"
#include "solver/model.hpp"
#include "solver/contact/pair_list.hpp"

namespace gfem {

struct FacetContactList {
  // first: sphere index, second: facet index, key: (sphere id, facet index).
  // record.force acts on the sphere; the facet's corners take
  // -weight[k] * record.force each.
  PairList pairs;
  // Where a slot's contact was at the last step (valid where its history
  // normal is non-zero): the feature and point its successor is matched by.
  std::vector<FeatureId> feature;
  std::vector<Vec3> point;                    // m
  std::vector<std::array<double, 4>> weight;  // of this step's contact point on the facet's corners
  // Per sphere in id order (spheres_by_id), + 1: the k-th sphere by id has
  // the slots [start[k], start[k + 1]), all with the same `first`.
  std::vector<std::size_t> sphere_start;

  std::size_t size() const { return pairs.size(); }
  void resize(std::size_t n) {
    pairs.resize(n);
    feature.resize(n);
    point.resize(n);
    weight.resize(n);
  }
};

// The history, feature and point each slot's key had in `previous`, or none.
void carry_facet_history(const FacetContactList& previous, FacetContactList& fresh);

// Contacts of the spheres of ranks [sphere_begin, sphere_end) in id order
// (sphere_start): each sphere reads and writes only its own slots.
ContactTally compute_facet_contacts(const Model& model, FacetContactList& list, double dt_s,
                                    std::size_t sphere_begin, std::size_t sphere_end);

// CSR map from each node to the slots acting on it: entry = slot * 8 + role,
// role 0 for the sphere's node, 1 + k for the facet's corner k.
struct FacetIncidence {
  std::vector<std::uint32_t> start;  // per node, + 1 sentinel
  std::vector<std::uint32_t> entry;
};
void build_facet_incidence(FacetIncidence& incidence, const FacetContactList& list, const Model& model);

// Adds the slots' forces on `node` in slot order.
void add_facet_records(const FacetIncidence& incidence, const FacetContactList& list, std::size_t node,
                       Vec3& force, Vec3& torque);

}  // namespace gfem
