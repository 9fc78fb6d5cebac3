#pragma once
// One contact per touching feature: a sphere resting on or rolling over a
// mesh feels one force where it would feel one on a plane, however many
// facets share the edge or vertex it touches. And friction history that hands
// over from facet to facet as the sphere moves on.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/facet_geometry.hpp"

namespace gfem {

inline constexpr std::uint32_t kNoNode = 0xffffffffu;

// The feature a contact lies on, named by global node ids so that it is the
// same feature whichever facet found it: a face by its facet's corners, an
// edge by its two end nodes, a vertex by its node. Unused slots are kNoNode;
// nodes are sorted ascending.
struct FeatureId {
  FacetFeature kind = FacetFeature::face;
  std::array<std::uint32_t, 4> nodes{kNoNode, kNoNode, kNoNode, kNoNode};
  friend bool operator==(const FeatureId&, const FeatureId&) = default;
};

// One facet near one sphere and where the sphere's centre is closest to it.
struct FacetCandidate {
  std::array<std::uint32_t, 4> nodes{kNoNode, kNoNode, kNoNode, kNoNode};  // corners' node ids; triangle: nodes[3] = kNoNode
  FacetPoint closest;
  double distance = 0.0;  // m, from the sphere's centre to closest.point
};

FeatureId feature_of(const FacetCandidate& candidate);

// Which of one sphere's candidates make contacts (those closer than radius_m),
// one per feature: a face contact always counts; an edge or vertex contact
// does not when a facet sharing that edge or vertex has a face contact (or,
// for a vertex, an edge contact on an edge through it) with this sphere, and
// a feature found by several facets counts once, for the first of them.
// Writes indices into `candidates`, ascending.
void select_facet_contacts(std::span<const FacetCandidate> candidates, double radius_m,
                           std::vector<std::uint32_t>& selected);

// For each of a sphere's current contacts, the previous contact whose history
// it continues, or -1: the same feature if it is still touched, otherwise an
// unclaimed previous feature that shares a node with it (closest contact
// point first), otherwise none. Each previous contact continues at most once.
void match_facet_history(std::span<const FeatureId> previous, std::span<const Vec3> previous_points,
                         std::span<const FeatureId> current, std::span<const Vec3> current_points,
                         std::vector<int>& continues);

}  // namespace gfem
