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

// Closest point of `p` on triangle (a, b, c); weights are barycentric.
FacetPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// Closest point of `p` on a quadrilateral facet with corners in order
// (counter-clockwise about its normal). Weights are the bilinear shape
// functions at the point; see facet_geometry.cpp for how a warped quad is
// treated.
FacetPoint closest_point_on_quad(const Vec3& p, const std::array<Vec3, 4>& corners);

}  // namespace gfem
