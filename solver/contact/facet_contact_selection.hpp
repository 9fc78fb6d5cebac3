#pragma once
// One contact per touching feature: a sphere resting on or rolling over a
// mesh feels one force where it would feel one on a plane, however many
// facets share the edge or vertex it touches. And friction history that hands
// over from facet to facet as the sphere moves on.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "solver/contact/facet_geometry.hpp"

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
  double distance = 0.0;  // m, from the sphere's centre to closest.point; infinity: out of reach, closest not computed
};

FeatureId feature_of(const FacetCandidate& candidate);

// Which of one sphere's candidates make contacts, one per feature. Only
// candidates closer than radius_m take part (touching). In order:
//  1. Shadowing. A touching candidate k on feature F is left out when some
//     other touching candidate m whose facet has F (F is m's face, one of its
//     edges, i.e. two consecutive corners, or one of its corners) is closest
//     on a different feature G with
//       dim G > dim F (face 2 > edge 1 > vertex 0), or
//       distance_m < distance_k, or
//       dim G == dim F and distance_m <= distance_k.
//     Why: facet m holds F, so if m is closest elsewhere the sphere's centre
//     is not in F's region as seen from m: F is not a local closest point of
//     the surface. Equal distances of one dimension arise only by rounding
//     (a facet's closest point is unique); m's own choice then stands.
//  2. A feature found by several facets counts once, for the first of them
//     in `candidates` (they agree to the bit on its point and distance).
//  3. Coinciding contacts merge: of unshadowed contacts whose features share
//     a node and whose points are within 1e-6 radius_m of each other, only
//     the closest counts (then the higher dimension, then the first). Near
//     a vertex the distances to its edges and facets differ by less than
//     their rounding once the centre's foot is within about 3e-8 of the
//     distance from the vertex, and rounding can leave two of them
//     unshadowed; they are one contact.
//  4. If every touching candidate was left out (possible only on non-
//     conforming or duplicated facets), the closest touching one counts.
// Step 1 holds the rule first stated here ("an edge or vertex does not count
// when a facet sharing it has a face contact, a vertex not when an edge
// through it has an edge contact") and closes its hole: a sphere wider than
// a facet reaches edges and vertices of facets two rings away on a flat mesh,
// which share nothing with the facet under the centre; each of those is held
// by a nearer touching facet that is closest elsewhere. Faces are never
// shadowed by another facet: on a flat mesh only one facet has the centre
// over its interior (closest_point_* reports a face only inside by a margin,
// so over a shared edge or vertex every facet that has it reports it), and in
// a concave fold both faces are real contacts. On a convex fold or a free rim
// the edge (or a vertex of it) is found by the facets that hold it and counts
// once. This relies on each distance being (centre - closest.point).norm(),
// computed the same way for every candidate.
// Writes indices into `candidates`, ascending.
void select_facet_contacts(std::span<const FacetCandidate> candidates, double radius_m,
                           std::vector<std::uint32_t>& selected);

// For each of a sphere's current contacts, the previous contact whose history
// it continues, or -1: the same feature if it is still touched, otherwise an
// unclaimed previous feature that shares a node with it (closest contact
// point first), otherwise none. Each previous contact continues at most once.
// "Closest first" is over all (current, previous) pairs sharing a node at
// once, by the distance between their contact points (ties: lower current,
// then lower previous index), so two contacts moving side by side in a
// corner each keep their own history. `continues` gets current.size()
// entries, indices into `previous`.
void match_facet_history(std::span<const FeatureId> previous, std::span<const Vec3> previous_points,
                         std::span<const FeatureId> current, std::span<const Vec3> current_points,
                         std::vector<int>& continues);

}  // namespace gfem
