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

// Which of one sphere's candidates make contacts, one per feature. Only
// candidates closer than radius_m take part. A touching candidate k, on
// feature F, is left out when
//  - another touching candidate found the same F first (a feature found by
//    several facets counts once, for the first of them in `candidates`); or
//  - F is shadowed: some other touching candidate m whose facet has F (its
//    face, one of its edges, i.e. two consecutive corners, or one of its
//    corners) is closest on a different feature G, and G is of higher
//    dimension than F (face > edge > vertex) or strictly closer
//    (distance_m < distance_k).
// Why: facet m holds F, so if m's closest point is elsewhere the sphere's
// centre is not in F's region as seen from m and F is not a local closest
// point of the surface. This contains the rule "an edge or vertex does not
// count when a facet sharing it has a face contact, a vertex not when an edge
// through it has an edge contact" and closes its hole on flat meshes: a
// sphere wider than a facet also reaches edges and vertices of facets two
// rings away, which share nothing with the facet it is over; each of those is
// held by a nearer touching facet that is closest elsewhere. Faces are never
// shadowed: on a flat mesh only one facet has the centre over its interior
// (closest_point_* only reports a face strictly inside by a margin, so a
// sphere exactly over an edge or vertex gets that edge or vertex, agreed on
// by every facet that has it), and in a concave fold both faces are real
// contacts. A facet closest on an edge or vertex is never farther than any
// other edge or vertex it has (facets agree to the bit on a shared edge's or
// vertex's point), so shadowing only ever passes to a higher dimension or a
// smaller distance, never round in a circle: a sphere touching a mesh always
// keeps at least one contact. This needs each distance to be
// (centre - closest.point).norm(), computed the same way for every candidate.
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
