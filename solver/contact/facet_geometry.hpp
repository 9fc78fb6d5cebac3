#pragma once
// Where a sphere touches a surface facet (a shell quad or a rigid triangle):
// the closest point, which feature of the facet it lies on, and the shape-
// function weights that carry a force at that point to the facet's corners.
#include <array>
#include <cstdint>

#include "solver/vec3.hpp"

namespace gfem {

enum class FacetFeature : std::uint8_t { face, edge, vertex };

struct FacetPoint {
  Vec3 point = Vec3::Zero();        // closest point on the facet, m
  std::array<double, 4> weight{};   // shape-function weights of `point` at the corners (triangle: weight[3] = 0)
  FacetFeature feature = FacetFeature::face;
  std::uint8_t index = 0;           // edge i joins corners i and (i + 1) % n; vertex i is corner i; 0 for a face
};

// Both functions below share these conventions, which the contact selection
// relies on (facet_contact_selection.hpp):
//  - a face point is reported only strictly inside the facet by a margin of
//    1e-9 in weights (quads: in natural coordinates), an edge point only
//    inside its edge by 1e-9 of the edge; otherwise the edge or vertex. A
//    point over a boundary shared by several facets is thus the same
//    feature for all of them, at the cost of moving the contact point by up
//    to about 1e-9 of the facet's size onto the boundary;
//  - an edge is always evaluated with its ends in one fixed order (by
//    coordinates), so facets sharing it get the same point to the bit, and
//    never farther than its end vertices as evaluated by any facet;
//  - degenerate facets (zero-length edges, zero area, collapsed quads) use
//    their edges: the result is always finite, weights sum to 1.

// Closest point of `p` on triangle (a, b, c); weights are barycentric.
FacetPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// Closest point of `p` on a quadrilateral facet with corners in order
// (counter-clockwise about its normal). Weights are the bilinear shape
// functions at the point; see facet_geometry.cpp for how a warped quad is
// treated.
FacetPoint closest_point_on_quad(const Vec3& p, const std::array<Vec3, 4>& corners);

}  // namespace gfem
