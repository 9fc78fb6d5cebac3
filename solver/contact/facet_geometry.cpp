// Closest points on facets.
//
// Two properties matter beyond "the closest point":
//  - facets that share an edge or a vertex must agree, bit for bit, on the
//    closest point of that edge or vertex, so that the contact selection can
//    recognise one feature found by several facets (facet_contact_selection);
//    edges are therefore always evaluated with their end points in a fixed
//    (lexicographic) order, whichever facet asks;
//  - a point is a face point only when it lies inside the facet by a margin
//    (kMargin, in barycentric or natural-coordinate units), and an edge
//    point only when inside its edge by the same fraction. Without it a
//    sphere exactly over an edge of a flat mesh would be "inside" both facets
//    by rounding and get two face contacts, and one exactly over a vertex
//    would get edge points a rounding error away from it; with it every
//    facet that has the edge or vertex reports that edge or vertex.
// Degenerate input (zero-length edges, zero-area triangles, quads whose
// Jacobian vanishes) falls back to the edges, so no result is ever NaN.
#include "solver/contact/facet_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace gfem {
namespace {

// How far inside a face point must be (in weights, dimensionless), and an
// edge point from its edge's ends (as a fraction of the edge). Far above the
// rounding of the weights (1e-16 times the facet's conditioning and its
// distance from the origin over its size), far below anything that changes a
// contact: a point snapped onto the boundary moves by about this fraction of
// the facet's size, which turns the normal by that over the distance.
constexpr double kMargin = 1e-9;

// The closest point of p on segment [a, b] in a frame that does not depend on
// which way round the caller passes the ends.
struct SegmentPoint {
  Vec3 point;
  double t = 0.0;        // weight of the second end b (1 - t on a)
  double distance2 = 0;  // squared distance from p, m^2
  int end = -1;          // 0: the point is a, 1: the point is b, -1: inside the segment
};

bool lexicographically_less(const Vec3& u, const Vec3& v) {
  if (u.x() != v.x()) return u.x() < v.x();
  if (u.y() != v.y()) return u.y() < v.y();
  return u.z() < v.z();
}

SegmentPoint closest_on_canonical_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  const double da2 = (p - a).squaredNorm();
  const double db2 = (p - b).squaredNorm();
  // An interior point is only taken when it is inside by the margin (so a
  // point over a vertex is the vertex, not an edge point a rounding error
  // away from it) and strictly closer than both ends as computed: then an
  // edge contact is never reported farther than the vertex contact another
  // facet finds at its end.
  if (dd > 0.0) {
    const double t = (p - a).dot(d) / dd;
    if (t > kMargin && t < 1.0 - kMargin) {
      const Vec3 q = a + t * d;
      const double dq2 = (p - q).squaredNorm();
      if (dq2 < da2 && dq2 < db2) return {q, t, dq2, -1};
    }
  }
  // At or beyond an end; a zero-length segment is its first end.
  if (db2 < da2) return {b, 1.0, db2, 1};
  return {a, 0.0, da2, 0};
}

// Closest point of p on the edge from corner i to corner j of a facet.
struct EdgePoint {
  Vec3 point;
  double weight_i = 1.0, weight_j = 0.0;
  double distance2 = 0;
  int vertex = -1;  // corner index when the point is a corner, else -1
};

EdgePoint closest_on_edge(const Vec3& p, const Vec3& xi, const Vec3& xj, int i, int j) {
  const bool swapped = lexicographically_less(xj, xi);
  const SegmentPoint s = swapped ? closest_on_canonical_segment(p, xj, xi) : closest_on_canonical_segment(p, xi, xj);
  EdgePoint e;
  e.point = s.point;
  e.distance2 = s.distance2;
  // s.t is the weight of the canonical second end: corner j, or corner i
  // when the ends were swapped.
  e.weight_i = swapped ? s.t : 1.0 - s.t;
  e.weight_j = swapped ? 1.0 - s.t : s.t;
  if (s.end >= 0) {
    const bool at_j = (s.end == 1) != swapped;
    e.vertex = at_j ? j : i;
    e.weight_i = at_j ? 0.0 : 1.0;
    e.weight_j = at_j ? 1.0 : 0.0;
  }
  return e;
}

// The closest point over the n edges of a facet, as a FacetPoint; ties go to
// the first edge in corner order.
FacetPoint closest_on_boundary(const Vec3& p, const Vec3* x, int n, double* distance2_out) {
  FacetPoint best;
  double best2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    const EdgePoint e = closest_on_edge(p, x[i], x[j], i, j);
    if (i > 0 && !(e.distance2 < best2)) continue;
    best2 = e.distance2;
    best.point = e.point;
    best.weight = {0.0, 0.0, 0.0, 0.0};
    if (e.vertex >= 0) {
      best.feature = FacetFeature::vertex;
      best.index = static_cast<std::uint8_t>(e.vertex);
      best.weight[static_cast<std::size_t>(e.vertex)] = 1.0;
    } else {
      best.feature = FacetFeature::edge;
      best.index = static_cast<std::uint8_t>(i);
      best.weight[static_cast<std::size_t>(i)] = e.weight_i;
      best.weight[static_cast<std::size_t>(j)] = e.weight_j;
    }
  }
  if (distance2_out) *distance2_out = best2;
  return best;
}

// Bilinear shape functions of the quad at natural coordinates (xi, eta) in
// [-1, 1]^2, corners at (-1,-1), (1,-1), (1,1), (-1,1).
std::array<double, 4> bilinear(double xi, double eta) {
  return {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 + xi) * (1 + eta),
          0.25 * (1 - xi) * (1 + eta)};
}

}  // namespace

FacetPoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a);
  const double nn = n.squaredNorm();
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  // A triangle whose area is below 1e-12 of its longest edge squared (angles
  // of about 1e-12 rad) has no usable plane: only its edges count.
  if (nn > 1e-24 * longest2 * longest2) {
    // Barycentric coordinates of p's projection onto the plane: each is the
    // signed area of the sub-triangle opposite its corner over the whole.
    const double wa = (c - b).cross(p - b).dot(n) / nn;
    const double wb = (a - c).cross(p - c).dot(n) / nn;
    const double wc = 1.0 - wa - wb;  // sums to 1 by construction
    if (wa > kMargin && wb > kMargin && wc > kMargin) {
      FacetPoint f;
      f.weight = {wa, wb, wc, 0.0};
      f.point = wa * a + wb * b + wc * c;
      f.feature = FacetFeature::face;
      f.index = 0;
      return f;
    }
  }
  const Vec3 x[3] = {a, b, c};
  return closest_on_boundary(p, x, 3, nullptr);
}

// A shell quad is planar or slightly warped; its surface is the bilinear
// patch x(xi, eta) = sum N_I(xi, eta) x_I. The face point is the foot of the
// perpendicular from p onto that patch, found by Gauss-Newton on
// |x(xi, eta) - p|^2 from the centre (xi = eta = 0): each step solves
// (J^T J) d = J^T (p - x) with J = [dx/dxi, dx/deta]. For a planar quad this
// is Newton's method for inverting the bilinear map of p's projection and
// converges quadratically; for a warped one its fixed point is still the
// exact foot of the perpendicular, reached linearly at a rate of about
// (distance from the patch) x (curvature of the patch), fast for the slight
// warps of shell meshes and sphere sizes near the mesh size.
// Approximations, accepted for shells that are close to flat:
//  - when the iteration does not settle (strong warp and a distant p) the last
//    iterate is used, which is a point on the patch but not the closest;
//  - a strongly warped patch can have several feet; the one reached from the
//    centre is taken. It is compared with the closest point on the four
//    (straight) edges, which win when closer by more than rounding (1e-10 of
//    the squared distance), so the result is never meaningfully farther than
//    the boundary.
FacetPoint closest_point_on_quad(const Vec3& p, const std::array<Vec3, 4>& corners) {
  const auto& x = corners;
  double boundary2 = 0.0;
  const FacetPoint boundary = closest_on_boundary(p, x.data(), 4, &boundary2);

  // x(xi, eta) = c0 + xi c1 + eta c2 + xi eta c3.
  const Vec3 c0 = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  const Vec3 c1 = 0.25 * (-x[0] + x[1] + x[2] - x[3]);
  const Vec3 c2 = 0.25 * (-x[0] - x[1] + x[2] + x[3]);
  const Vec3 c3 = 0.25 * (x[0] - x[1] + x[2] - x[3]);
  const double scale2 = std::max((x[2] - x[0]).squaredNorm(), (x[3] - x[1]).squaredNorm());
  double xi = 0.0, eta = 0.0;
  bool usable = scale2 > 0.0;
  for (int iteration = 0; usable && iteration < 30; ++iteration) {
    const Vec3 at = c0 + xi * c1 + eta * c2 + xi * eta * c3;
    const Vec3 g_xi = c1 + eta * c3;
    const Vec3 g_eta = c2 + xi * c3;
    const double a11 = g_xi.squaredNorm(), a12 = g_xi.dot(g_eta), a22 = g_eta.squaredNorm();
    const double det = a11 * a22 - a12 * a12;
    // A collapsed Jacobian (coincident corners, a quad folded onto a line):
    // no face, only the edges.
    if (!(det > 1e-24 * scale2 * scale2)) {
      usable = false;
      break;
    }
    const Vec3 r = p - at;
    const double r1 = g_xi.dot(r), r2 = g_eta.dot(r);
    double d_xi = (a22 * r1 - a12 * r2) / det;
    double d_eta = (a11 * r2 - a12 * r1) / det;
    // Keep the iterate near the element: far outside it the bilinear map
    // folds over and the foot, if any, is of no interest (the edges win).
    const double next_xi = std::clamp(xi + d_xi, -2.0, 2.0);
    const double next_eta = std::clamp(eta + d_eta, -2.0, 2.0);
    d_xi = next_xi - xi;
    d_eta = next_eta - eta;
    xi = next_xi;
    eta = next_eta;
    // Converged to 1e-12 of the element in natural coordinates (1e-14 m on a
    // 2 cm shell). Not less: p - at rounds by about 1e-16 of the coordinates,
    // which is 1e-15 of an element near the origin's size, so a tolerance at
    // that level is never met and the loop ran all 30 iterations on most
    // calls (20 on average in the hopper: two thirds of the contact stage).
    if (std::abs(d_xi) + std::abs(d_eta) < 1e-12) break;
  }
  const double inside = 1.0 - kMargin;
  if (usable && std::abs(xi) < inside && std::abs(eta) < inside) {
    FacetPoint f;
    f.weight = bilinear(xi, eta);
    f.point = f.weight[0] * x[0] + f.weight[1] * x[1] + f.weight[2] * x[2] + f.weight[3] * x[3];
    f.feature = FacetFeature::face;
    f.index = 0;
    // On a flat quad the face point is never farther than the boundary in
    // exact arithmetic, but sum N_I x_I rounds (by about 1e-16 of the
    // coordinates), which can exceed the true advantage of a face point near
    // an edge; the boundary only wins when closer by more than rounding, as
    // on a strongly warped patch.
    if (!(boundary2 < (1.0 - 1e-10) * (p - f.point).squaredNorm())) return f;
  }
  return boundary;
}

}  // namespace gfem
