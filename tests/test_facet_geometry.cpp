// Sphere-facet contact geometry: closest points on triangles and shell quads
// (checked against a brute-force minimum over a fine sampling of the facet and
// against points built in a known region), one contact per touched feature on
// flat meshes, folds and corners, and friction history that hands over from
// feature to feature as a sphere rolls on.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "solver/contact/facet_contact_selection.hpp"
#include "solver/contact/facet_geometry.hpp"

namespace {

using gfem::FacetCandidate;
using gfem::FacetFeature;
using gfem::FacetPoint;
using gfem::FeatureId;
using gfem::kNoNode;
using gfem::Vec3;

const char* name(FacetFeature f) {
  switch (f) {
    case FacetFeature::face:
      return "face";
    case FacetFeature::edge:
      return "edge";
    case FacetFeature::vertex:
      return "vertex";
  }
  return "?";
}

Vec3 random_in_box(std::mt19937& rng, const Vec3& lower, const Vec3& upper) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return {lower.x() + (upper.x() - lower.x()) * u(rng), lower.y() + (upper.y() - lower.y()) * u(rng),
          lower.z() + (upper.z() - lower.z()) * u(rng)};
}

gfem::Mat3 random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

std::array<double, 4> bilinear(double xi, double eta) {
  return {0.25 * (1 - xi) * (1 - eta), 0.25 * (1 + xi) * (1 - eta), 0.25 * (1 + xi) * (1 + eta),
          0.25 * (1 - xi) * (1 + eta)};
}

Vec3 on_quad(const std::array<Vec3, 4>& x, double xi, double eta) {
  const auto n = bilinear(xi, eta);
  return n[0] * x[0] + n[1] * x[1] + n[2] * x[2] + n[3] * x[3];
}

double longest_edge(const Vec3* x, int n) {
  double l = 0.0;
  for (int i = 0; i < n; ++i) l = std::max(l, (x[(i + 1) % n] - x[i]).norm());
  return l;
}

// Smallest distance from p to the samples a + (i/N)(b - a) + (j/N)(c - a),
// i + j <= N: every point of the triangle is within longest_edge / N of one.
double brute_force_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= samples; ++i)
    for (int j = 0; i + j <= samples; ++j) {
      const Vec3 q = a + (double(i) / samples) * (b - a) + (double(j) / samples) * (c - a);
      best = std::min(best, (p - q).norm());
    }
  return best;
}

// Smallest distance from p to an N x N grid of the bilinear patch.
double brute_force_quad(const Vec3& p, const std::array<Vec3, 4>& x, int samples) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= samples; ++i)
    for (int j = 0; j <= samples; ++j)
      best = std::min(best, (p - on_quad(x, -1.0 + 2.0 * i / samples, -1.0 + 2.0 * j / samples)).norm());
  return best;
}

// What every result must satisfy: weights sum to 1, are those of the point,
// and are non-zero exactly on the corners of the reported feature.
void require_consistent(const FacetPoint& f, const Vec3* x, int n) {
  CAPTURE(name(f.feature), int(f.index), f.weight[0], f.weight[1], f.weight[2], f.weight[3]);
  REQUIRE(f.point.allFinite());
  double sum = 0.0;
  Vec3 reproduced = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    REQUIRE(std::isfinite(f.weight[i]));
    sum += f.weight[i];
    reproduced += f.weight[i] * x[i];
  }
  if (n == 3) REQUIRE(f.weight[3] == 0.0);
  REQUIRE(sum == Approx(1.0).epsilon(1e-12));
  const double scale = std::max(1.0, longest_edge(x, n));
  // For a quad's face too: its point is on the bilinear patch, sum N_I x_I.
  REQUIRE((reproduced - f.point).norm() <= 1e-12 * scale);
  switch (f.feature) {
    case FacetFeature::face:
      REQUIRE(f.index == 0);
      for (int i = 0; i < n; ++i) REQUIRE(f.weight[i] > 0.0);
      break;
    case FacetFeature::edge: {
      REQUIRE(f.index < n);
      const int i = f.index, j = (f.index + 1) % n;
      for (int k = 0; k < n; ++k) {
        if (k == i || k == j) {
          REQUIRE(f.weight[k] > 0.0);
          REQUIRE(f.weight[k] < 1.0);
        } else {
          REQUIRE(f.weight[k] == 0.0);
        }
      }
      break;
    }
    case FacetFeature::vertex:
      REQUIRE(f.index < n);
      for (int k = 0; k < n; ++k) REQUIRE(f.weight[k] == (k == f.index ? 1.0 : 0.0));
      REQUIRE(f.point == x[f.index]);
      break;
  }
}

// A convex quad: the unit square with corners moved by up to 0.2 in its plane,
// warped by +-warp out of it, scaled, turned and moved at random.
std::array<Vec3, 4> random_quad(std::mt19937& rng, double warp) {
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  const double size = 0.5 + std::uniform_real_distribution<double>(0.0, 1.5)(rng);
  const gfem::Mat3 turn = random_rotation(rng);
  const Vec3 shift = random_in_box(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const std::array<Vec3, 4> square{Vec3(0, 0, warp), Vec3(1, 0, -warp), Vec3(1, 1, warp), Vec3(0, 1, -warp)};
  std::array<Vec3, 4> x;
  for (int i = 0; i < 4; ++i) x[i] = shift + size * (turn * (square[i] + Vec3(u(rng), u(rng), 0.0)));
  return x;
}

}  // namespace

TEST_CASE("the closest point on a triangle is the brute-force minimum over the triangle", "[facet]") {
  const int sample = GENERATE(range(0, 200));
  std::mt19937 rng(1000u + static_cast<unsigned>(sample));
  const Vec3 a = random_in_box(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Vec3 b = random_in_box(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Vec3 c = random_in_box(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Vec3 p = random_in_box(rng, Vec3(-2, -2, -2), Vec3(2, 2, 2));
  CAPTURE(sample);
  const FacetPoint f = gfem::closest_point_on_triangle(p, a, b, c);
  const Vec3 x[3] = {a, b, c};
  require_consistent(f, x, 3);
  constexpr int samples = 300;
  const double found = (p - f.point).norm();
  const double sampled = brute_force_triangle(p, a, b, c, samples);
  CAPTURE(found, sampled, name(f.feature));
  // No sample is closer, and the sampling cannot have missed a closer point:
  // found is the minimum. The closest point of a triangle is unique and lies
  // inside exactly one feature (face, edge or vertex); require_consistent saw
  // it inside the reported one, so the classification is the right one.
  REQUIRE(found <= sampled + 1e-12);
  REQUIRE(sampled - found <= longest_edge(x, 3) / samples);
  // The residual is normal to the feature: to the plane for a face, to the
  // edge for an edge (the point is a stationary point on it).
  const Vec3 r = p - f.point;
  if (f.feature == FacetFeature::face) {
    REQUIRE(std::abs(r.dot(b - a)) <= 1e-10 * r.norm() * (b - a).norm());
    REQUIRE(std::abs(r.dot(c - a)) <= 1e-10 * r.norm() * (c - a).norm());
  } else if (f.feature == FacetFeature::edge) {
    const Vec3 e = x[(f.index + 1) % 3] - x[f.index];
    REQUIRE(std::abs(r.dot(e)) <= 1e-10 * r.norm() * e.norm());
  }
}

TEST_CASE("the closest point on a quad is the brute-force minimum over its bilinear surface", "[facet]") {
  // Planar quads, and shell quads warped by 3 % of their size out of plane.
  const double warp = GENERATE(0.0, 0.03);
  const int sample = GENERATE(range(0, 120));
  std::mt19937 rng(2000u + static_cast<unsigned>(sample));
  const std::array<Vec3, 4> x = random_quad(rng, warp);
  const Vec3 centre = 0.25 * (x[0] + x[1] + x[2] + x[3]);
  const double size = longest_edge(x.data(), 4);
  const Vec3 p = centre + random_in_box(rng, -1.5 * size * Vec3::Ones(), 1.5 * size * Vec3::Ones());
  CAPTURE(warp, sample);
  const FacetPoint f = gfem::closest_point_on_quad(p, x);
  require_consistent(f, x.data(), 4);
  constexpr int samples = 300;
  const double found = (p - f.point).norm();
  const double sampled = brute_force_quad(p, x, samples);
  CAPTURE(found, sampled, name(f.feature));
  REQUIRE(found <= sampled + 1e-12);
  // Grid points are 2/N apart in (xi, eta), at most |dx/dxi| (2/N) in space.
  REQUIRE(sampled - found <= 2.0 * size / samples);
  const Vec3 r = p - f.point;
  if (f.feature == FacetFeature::face) {
    // The foot of the perpendicular on the patch: r is normal to both tangents.
    // (xi, eta) from the weights: N1 + N2 = (1 + xi) / 2, N2 + N3 = (1 + eta) / 2
    // (corners numbered from 0); tangents by central differences.
    const double xi = 2.0 * (f.weight[1] + f.weight[2]) - 1.0;
    const double eta = 2.0 * (f.weight[2] + f.weight[3]) - 1.0;
    const double h = 1e-6;
    const Vec3 t_xi = (on_quad(x, xi + h, eta) - on_quad(x, xi - h, eta)) / (2 * h);
    const Vec3 t_eta = (on_quad(x, xi, eta + h) - on_quad(x, xi, eta - h)) / (2 * h);
    REQUIRE(std::abs(r.dot(t_xi)) <= 1e-8 * r.norm() * t_xi.norm());
    REQUIRE(std::abs(r.dot(t_eta)) <= 1e-8 * r.norm() * t_eta.norm());
  } else if (f.feature == FacetFeature::edge) {
    const Vec3 e = x[(f.index + 1) % 4] - x[f.index];
    REQUIRE(std::abs(r.dot(e)) <= 1e-10 * r.norm() * e.norm());
  }
}

namespace {

// A point built in a known region of a convex planar polygon x[0..n): over
// the face, beyond an edge (in the slab its outward normal sweeps) or beyond
// a vertex (in the cone between its two edges' outward normals), at a random
// height on either side. Returns p and writes the expected answer.
struct Constructed {
  Vec3 p;
  FacetPoint expected;
};

Constructed construct(std::mt19937& rng, const Vec3* x, int n, FacetFeature kind, int index) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 normal = (n == 3 ? (x[1] - x[0]).cross(x[2] - x[0]) : (x[2] - x[0]).cross(x[3] - x[1])).normalized();
  Vec3 centroid = Vec3::Zero();
  for (int i = 0; i < n; ++i) centroid += x[i] / n;
  auto outward = [&](int i) {  // in-plane unit normal of edge i, pointing away from the polygon
    const Vec3 e = x[(i + 1) % n] - x[i];
    Vec3 o = e.cross(normal).normalized();
    if (o.dot(x[i] - centroid) < 0.0) o = -o;
    return o;
  };
  const double height = (u(rng) < 0.5 ? -1.0 : 1.0) * (0.01 + u(rng));
  Constructed c;
  c.expected.feature = kind;
  c.expected.index = static_cast<std::uint8_t>(kind == FacetFeature::face ? 0 : index);
  switch (kind) {
    case FacetFeature::face:
      if (n == 3) {
        double w0 = 0.05 + u(rng), w1 = 0.05 + u(rng), w2 = 0.05 + u(rng);
        const double s = w0 + w1 + w2;
        c.expected.weight = {w0 / s, w1 / s, w2 / s, 0.0};
      } else {
        c.expected.weight = bilinear(-0.9 + 1.8 * u(rng), -0.9 + 1.8 * u(rng));
      }
      for (int i = 0; i < n; ++i) c.expected.point += c.expected.weight[i] * x[i];
      c.p = c.expected.point + height * normal;
      break;
    case FacetFeature::edge: {
      const int j = (index + 1) % n;
      const double t = 0.05 + 0.9 * u(rng);
      c.expected.weight[index] = 1.0 - t;
      c.expected.weight[j] = t;
      c.expected.point = (1.0 - t) * x[index] + t * x[j];
      c.p = c.expected.point + (0.01 + u(rng)) * outward(index) + height * normal;
      break;
    }
    case FacetFeature::vertex: {
      c.expected.weight[index] = 1.0;
      c.expected.point = x[index];
      c.p = x[index] + (0.01 + u(rng)) * outward((index + n - 1) % n) + (0.01 + u(rng)) * outward(index) +
            height * normal;
      break;
    }
  }
  return c;
}

void require_matches(const FacetPoint& found, const FacetPoint& expected) {
  CAPTURE(name(found.feature), int(found.index), name(expected.feature), int(expected.index));
  REQUIRE(found.feature == expected.feature);
  REQUIRE(found.index == expected.index);
  REQUIRE((found.point - expected.point).norm() <= 1e-12);
  for (int i = 0; i < 4; ++i) REQUIRE(found.weight[i] == Approx(expected.weight[i]).margin(1e-12));
}

}  // namespace

TEST_CASE("a point over a triangle's face, beyond an edge or beyond a vertex is classified so", "[facet]") {
  const auto kind = GENERATE(FacetFeature::face, FacetFeature::edge, FacetFeature::vertex);
  const int index = GENERATE(0, 1, 2);
  const int sample = GENERATE(range(0, 20));
  std::mt19937 rng(3000u + static_cast<unsigned>(100 * index + sample));
  const Vec3 a = random_in_box(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Vec3 b = random_in_box(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Vec3 c = random_in_box(rng, Vec3(-1, -1, -1), Vec3(1, 1, 1));
  const Vec3 x[3] = {a, b, c};
  CAPTURE(name(kind), index, sample);
  const Constructed built = construct(rng, x, 3, kind, index);
  require_matches(gfem::closest_point_on_triangle(built.p, a, b, c), built.expected);
}

TEST_CASE("a point over a planar quad's face, beyond an edge or beyond a vertex is classified so", "[facet]") {
  const auto kind = GENERATE(FacetFeature::face, FacetFeature::edge, FacetFeature::vertex);
  const int index = GENERATE(0, 1, 2, 3);
  const int sample = GENERATE(range(0, 20));
  std::mt19937 rng(4000u + static_cast<unsigned>(100 * index + sample));
  const std::array<Vec3, 4> x = random_quad(rng, 0.0);
  CAPTURE(name(kind), index, sample);
  const Constructed built = construct(rng, x.data(), 4, kind, index);
  require_matches(gfem::closest_point_on_quad(built.p, x), built.expected);
}

TEST_CASE("sliver and degenerate facets give finite, consistent closest points", "[facet]") {
  const Vec3 a(0, 0, 0), b(1, 0, 0), mid(0.5, 0, 0);
  const double lift = GENERATE(1e-6, 1e-10, 1e-13, 1e-300, 0.0);
  const Vec3 c = mid + lift * Vec3(0.3, 1.0, 0.2).normalized();
  const int sample = GENERATE(range(0, 20));
  std::mt19937 rng(5000u + static_cast<unsigned>(sample));
  const Vec3 p = random_in_box(rng, Vec3(-1, -1, -1), Vec3(2, 1, 1));
  CAPTURE(lift, sample);
  SECTION("a sliver triangle") {
    const FacetPoint f = gfem::closest_point_on_triangle(p, a, b, c);
    const Vec3 x[3] = {a, b, c};
    require_consistent(f, x, 3);
    // Never farther than any sample of the sliver (which is almost the
    // segment [a, b]).
    REQUIRE((p - f.point).norm() <= brute_force_triangle(p, a, b, c, 400) + 1e-12);
  }
  SECTION("a triangle with two corners in one place") {
    const FacetPoint f = gfem::closest_point_on_triangle(p, a, b, b);
    const Vec3 x[3] = {a, b, b};
    REQUIRE(f.point.allFinite());
    REQUIRE(f.weight[0] + f.weight[1] + f.weight[2] == Approx(1.0));
    REQUIRE((f.weight[0] * x[0] + f.weight[1] * x[1] + f.weight[2] * x[2] - f.point).norm() <= 1e-12);
    REQUIRE((p - f.point).norm() <= brute_force_triangle(p, a, b, b, 400) + 1e-12);
  }
  SECTION("a triangle collapsed to a point") {
    const FacetPoint f = gfem::closest_point_on_triangle(p, c, c, c);
    REQUIRE(f.feature == FacetFeature::vertex);
    REQUIRE(f.point == c);
  }
  SECTION("a quad with two corners in one place, and one folded onto a line") {
    for (const std::array<Vec3, 4>& x :
         {std::array<Vec3, 4>{a, b, c, c}, std::array<Vec3, 4>{a, mid, b, c}, std::array<Vec3, 4>{a, a, a, a}}) {
      const FacetPoint f = gfem::closest_point_on_quad(p, x);
      REQUIRE(f.point.allFinite());
      double sum = 0.0;
      Vec3 reproduced = Vec3::Zero();
      for (int i = 0; i < 4; ++i) {
        REQUIRE(std::isfinite(f.weight[i]));
        sum += f.weight[i];
        reproduced += f.weight[i] * x[i];
      }
      REQUIRE(sum == Approx(1.0));
      REQUIRE((reproduced - f.point).norm() <= 1e-9);
      REQUIRE((p - f.point).norm() <= brute_force_quad(p, x, 400) + 1e-12);
    }
  }
}

namespace {

// A surface mesh: node positions and facets (triangles: nodes[3] = kNoNode).
struct Mesh {
  std::vector<Vec3> node;
  std::vector<std::array<std::uint32_t, 4>> facet;
};

// Node ids of an (n + 1) x (n + 1) grid, row by row.
std::uint32_t grid_id(int i, int j, int n) { return static_cast<std::uint32_t>(i + (n + 1) * j); }

// A flat n x n grid of unit quads (or each split into two triangles, the
// diagonals alternating so that vertices have 4, 6 or 8 facets), in the plane
// through `origin` spanned by the columns u, v of `frame`.
// With `jiggle`, the interior nodes move at random by up to +-jiggle / 2 in
// the plane (fixed seed): an irregular mesh that is still flat.
Mesh flat_grid(int n, bool triangles, const gfem::Mat3& frame, const Vec3& origin, double jiggle = 0.0) {
  Mesh m;
  std::mt19937 rng(7000u);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool interior = i > 0 && i < n && j > 0 && j < n;
      const Vec3 shift = interior ? Vec3(jiggle * u(rng), jiggle * u(rng), 0.0) : Vec3::Zero();
      m.node.push_back(origin + frame * (Vec3(i, j, 0.0) + shift));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t c0 = grid_id(i, j, n), c1 = grid_id(i + 1, j, n), c2 = grid_id(i + 1, j + 1, n),
                          c3 = grid_id(i, j + 1, n);
      if (!triangles) {
        m.facet.push_back({c0, c1, c2, c3});
      } else if ((i + j) % 2 == 0) {
        m.facet.push_back({c0, c1, c2, kNoNode});
        m.facet.push_back({c0, c2, c3, kNoNode});
      } else {
        m.facet.push_back({c0, c1, c3, kNoNode});
        m.facet.push_back({c1, c2, c3, kNoNode});
      }
    }
  return m;
}

// What the detection would hand over: every facet, with its closest point.
std::vector<FacetCandidate> candidates(const Mesh& m, const Vec3& centre) {
  std::vector<FacetCandidate> out;
  for (const auto& f : m.facet) {
    FacetCandidate c;
    c.nodes = f;
    if (f[3] == kNoNode) {
      c.closest = gfem::closest_point_on_triangle(centre, m.node[f[0]], m.node[f[1]], m.node[f[2]]);
    } else {
      c.closest = gfem::closest_point_on_quad(centre, {m.node[f[0]], m.node[f[1]], m.node[f[2]], m.node[f[3]]});
    }
    c.distance = (centre - c.closest.point).norm();
    out.push_back(c);
  }
  return out;
}

struct Contact {
  FeatureId feature;
  Vec3 point;
  double distance;
  Vec3 normal;  // centre minus contact point, unit
};

std::vector<Contact> contacts(const Mesh& m, const Vec3& centre, double radius) {
  const std::vector<FacetCandidate> c = candidates(m, centre);
  std::vector<std::uint32_t> selected;
  gfem::select_facet_contacts(c, radius, selected);
  REQUIRE(std::is_sorted(selected.begin(), selected.end()));
  std::vector<Contact> out;
  for (std::uint32_t k : selected)
    out.push_back({gfem::feature_of(c[k]), c[k].closest.point, c[k].distance,
                   (centre - c[k].closest.point) / c[k].distance});
  return out;
}

// Two flat 3 x 3 quad meshes meeting along the x axis at the angle `angle`
// (rad): a floor (z = 0, y in [0, 3]) and a wall rising from the x axis in
// the direction (0, cos angle, sin angle), sharing the nodes of the fold. The
// side between them is concave, the opposite one convex.
Vec3 wall_direction(double angle) { return {0.0, std::cos(angle), std::sin(angle)}; }

Mesh fold(double angle = std::numbers::pi / 2) {
  Mesh m;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) m.node.push_back(Vec3(i, j, 0.0));  // floor: grid_id(i, j, 3)
  auto wall_id = [](int i, int k) { return k == 0 ? grid_id(i, 0, 3) : static_cast<std::uint32_t>(16 + i + 4 * (k - 1)); };
  for (int k = 1; k <= 3; ++k)
    for (int i = 0; i <= 3; ++i) m.node.push_back(Vec3(i, 0.0, 0.0) + k * wall_direction(angle));
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      m.facet.push_back({grid_id(i, j, 3), grid_id(i + 1, j, 3), grid_id(i + 1, j + 1, 3), grid_id(i, j + 1, 3)});
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) m.facet.push_back({wall_id(i, k), wall_id(i, k + 1), wall_id(i + 1, k + 1), wall_id(i + 1, k)});
  return m;
}

gfem::Mat3 grid_frame(bool turned) {
  if (!turned) return gfem::Mat3::Identity();
  // A fixed, generic orientation: nothing lies on a coordinate plane, so a
  // point "exactly" over an edge is only so up to rounding.
  return Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
}

void require_one_plane_contact(const Mesh& m, const gfem::Mat3& frame, const Vec3& origin, double x, double y,
                               double radius) {
  const double height = 0.8 * radius;
  const Vec3 normal = frame.col(2);
  const Vec3 centre = origin + frame * Vec3(x, y, height);
  CAPTURE(x, y, radius);
  const std::vector<Contact> found = contacts(m, centre, radius);
  REQUIRE(found.size() == 1);
  CAPTURE(name(found[0].feature.kind));
  REQUIRE(found[0].distance == Approx(height).epsilon(1e-12));
  // The contact point may sit on an edge or vertex up to about 1e-9 of a
  // facet (the margin of closest_point_*) or, where rounding decides, up to
  // about sqrt(machine epsilon) x the distance (the farthest the distances
  // of two points can be told apart) from the foot of the centre: with facets
  // of 1 and heights of 0.24 or more that turns the normal by a few 1e-8.
  REQUIRE((found[0].normal - normal).norm() <= 1e-7);
}

}  // namespace

TEST_CASE("a sphere anywhere over a flat mesh gets one contact with the plane's distance and normal", "[facet]") {
  const bool triangles = GENERATE(false, true);
  const bool turned = GENERATE(false, true);
  // Smaller than a facet, and wider than one (it reaches two rings of facets).
  const double radius = GENERATE(0.3, 1.7);
  const gfem::Mat3 frame = grid_frame(turned);
  const Vec3 origin(0.2, -0.1, 0.4);
  const Mesh m = flat_grid(3, triangles, frame, origin);
  CAPTURE(triangles, turned);
  SECTION("at random positions") {
    std::mt19937 rng(6000u);
    std::uniform_real_distribution<double> u(0.0, 3.0);
    for (int k = 0; k < 200; ++k) require_one_plane_contact(m, frame, origin, u(rng), u(rng), radius);
  }
  SECTION("exactly over vertices, edge midpoints, facet centres and diagonals") {
    const int i = GENERATE(range(1, 6));
    const int j = GENERATE(range(1, 6));
    require_one_plane_contact(m, frame, origin, 0.5 * i, 0.5 * j, radius);
  }
  SECTION("within a hair of a vertex, where the distances to its features tie by rounding") {
    std::mt19937 rng(6100u);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 1; i <= 2; ++i)
      for (int j = 1; j <= 2; ++j)
        for (int k = 0; k < 100; ++k) {
          const double hair = std::pow(10.0, -10.0 + 3.0 * u(rng));
          const double turn = 2.0 * std::numbers::pi * u(rng);
          require_one_plane_contact(m, frame, origin, i + hair * std::cos(turn), j + hair * std::sin(turn), radius);
        }
  }
  SECTION("along edges and within rounding of them") {
    const double offset = GENERATE(0.0, 1e-15, -1e-15, 1e-10, -1e-10, 1e-8);
    const double along = GENERATE(0.0, 0.37, 1.0, 1.81, 2.5);
    require_one_plane_contact(m, frame, origin, 1.0 + offset, along, radius);
    require_one_plane_contact(m, frame, origin, along, 2.0 + offset, radius);
    require_one_plane_contact(m, frame, origin, along + offset, along, radius);  // the diagonals of the triangles
  }
}

TEST_CASE("a sphere over an irregular flat mesh gets one contact with the plane's distance and normal", "[facet]") {
  const bool triangles = GENERATE(false, true);
  const bool turned = GENERATE(false, true);
  const double radius = GENERATE(0.3, 1.7);
  const gfem::Mat3 frame = grid_frame(turned);
  const Vec3 origin(0.2, -0.1, 0.4);
  const Mesh m = flat_grid(3, triangles, frame, origin, 0.5);
  CAPTURE(triangles, turned);
  // Positions in the mesh's own plane coordinates, recovered from the nodes.
  auto plane_xy = [&](const Vec3& node) {
    const Vec3 local = frame.transpose() * (node - origin);
    return std::pair{local.x(), local.y()};
  };
  SECTION("at random positions") {
    std::mt19937 rng(8000u);
    std::uniform_real_distribution<double> u(0.0, 3.0);
    for (int k = 0; k < 200; ++k) require_one_plane_contact(m, frame, origin, u(rng), u(rng), radius);
  }
  SECTION("over every node and every edge's midpoint") {
    for (const auto& f : m.facet) {
      const int corners = f[3] == kNoNode ? 3 : 4;
      for (int i = 0; i < corners; ++i) {
        const auto [x, y] = plane_xy(m.node[f[i]]);
        const auto [x2, y2] = plane_xy(m.node[f[(i + 1) % corners]]);
        require_one_plane_contact(m, frame, origin, x, y, radius);
        require_one_plane_contact(m, frame, origin, 0.5 * (x + x2), 0.5 * (y + y2), radius);
      }
    }
  }
}

TEST_CASE("a sphere in a concave fold touching both faces gets both face contacts", "[facet]") {
  const Mesh m = fold();
  const double radius = 0.4;
  const double x = GENERATE(0.3, 1.0, 1.5, 2.0, 2.6);
  const double y = GENERATE(0.25, 0.32, 0.39);
  const double z = GENERATE(0.25, 0.32, 0.39);
  CAPTURE(x, y, z);
  const std::vector<Contact> found = contacts(m, Vec3(x, y, z), radius);
  REQUIRE(found.size() == 2);
  // One on the floor at height z, one on the wall at distance y, in either order.
  const Contact& floor = found[0].normal.z() > 0.5 ? found[0] : found[1];
  const Contact& wall = found[0].normal.z() > 0.5 ? found[1] : found[0];
  REQUIRE(floor.distance == Approx(z));
  REQUIRE((floor.normal - Vec3::UnitZ()).norm() <= 1e-8);
  REQUIRE(wall.distance == Approx(y));
  REQUIRE((wall.normal - Vec3::UnitY()).norm() <= 1e-8);
}

TEST_CASE("a sphere in a concave fold of any angle touching both faces gets both face contacts", "[facet]") {
  const double degrees = GENERATE(45.0, 60.0, 120.0, 150.0);
  const double angle = degrees * std::numbers::pi / 180.0;
  const Mesh m = fold(angle);
  const double radius = 0.4;
  const double x = GENERATE(0.3, 1.0, 1.5, 2.0);
  const double skew = GENERATE(-0.05, 0.0, 0.05);  // rad off the bisector
  // On the bisector (turned by skew) at the distance that puts the centre
  // 0.7 r from both faces when skew = 0.
  const double half = 0.5 * angle + skew;
  const double reach = 0.7 * radius / std::sin(0.5 * angle);
  const Vec3 centre(x, reach * std::cos(half), reach * std::sin(half));
  const Vec3 wall_normal(0.0, std::sin(angle), -std::cos(angle));  // towards the concave side
  CAPTURE(degrees, x, skew);
  const std::vector<Contact> found = contacts(m, centre, radius);
  REQUIRE(found.size() == 2);
  const bool first_on_floor = found[0].normal.dot(Vec3::UnitZ()) > found[1].normal.dot(Vec3::UnitZ());
  const Contact& floor = first_on_floor ? found[0] : found[1];
  const Contact& wall = first_on_floor ? found[1] : found[0];
  REQUIRE(floor.distance == Approx(centre.z()));
  REQUIRE((floor.normal - Vec3::UnitZ()).norm() <= 1e-8);
  REQUIRE(wall.distance == Approx(centre.dot(wall_normal)));
  REQUIRE((wall.normal - wall_normal).norm() <= 1e-8);
}

TEST_CASE("a sphere on the convex side of a fold touching only the shared edge gets one edge contact", "[facet]") {
  // 90 degrees: the outside of a box's corner; 135 and 150: the rim of a
  // hopper's outlet, seen from below.
  const double degrees = GENERATE(45.0, 90.0, 135.0, 150.0);
  const double angle = degrees * std::numbers::pi / 180.0;
  const Mesh m = fold(angle);
  const double radius = 0.4;
  const double x = GENERATE(0.3, 1.0, 1.5, 2.0);
  const double reach = GENERATE(0.1, 0.25, 0.39);
  const double skew = GENERATE(-0.3, 0.0, 0.3);  // rad off the outward bisector, still outside both faces
  const double half = 0.5 * angle + std::numbers::pi + skew * (std::numbers::pi - angle) / std::numbers::pi;
  const Vec3 centre(x, reach * std::cos(half), reach * std::sin(half));
  CAPTURE(degrees, x, reach, skew);
  REQUIRE(centre.y() <= 0.0);
  REQUIRE(centre.dot(wall_direction(angle)) <= 0.0);
  const std::vector<Contact> found = contacts(m, centre, radius);
  REQUIRE(found.size() == 1);
  // The edge of the fold is the x axis: the contact is the centre's foot on
  // it, on the fold's edge or one of its vertices.
  REQUIRE(found[0].distance == Approx(reach));
  REQUIRE((found[0].point - Vec3(x, 0.0, 0.0)).norm() <= 1e-12);
  REQUIRE(found[0].feature.kind != FacetFeature::face);
  for (std::uint32_t node : found[0].feature.nodes) REQUIRE((node == kNoNode || node < 4));
}

TEST_CASE("a sphere over the free rim of a sheet gets one contact with the rim", "[facet]") {
  // The top rim of a box wall: beyond the last row of a flat mesh, in reach
  // of its boundary edges and vertices only.
  const bool triangles = GENERATE(false, true);
  const Mesh m = flat_grid(3, triangles, grid_frame(false), Vec3::Zero());
  const double radius = 0.4;
  const double x = GENERATE(0.0, 0.4, 1.0, 1.7, 2.0, 3.0);
  const double beyond = GENERATE(0.0, 0.1, 0.3);
  const double height = GENERATE(0.0, 0.05, 0.2, -0.2);
  if (beyond == 0.0 && height == 0.0) return;  // the centre on the rim itself
  CAPTURE(triangles, x, beyond, height);
  const std::vector<Contact> found = contacts(m, Vec3(x, 3.0 + beyond, height), radius);
  REQUIRE(found.size() == 1);
  REQUIRE(found[0].distance == Approx(std::hypot(beyond, height)));
  REQUIRE((found[0].point - Vec3(x, 3.0, 0.0)).norm() <= 1e-12);
}

TEST_CASE("a sphere behind a wall over a fold gets the wall's face, not the fold's edge", "[facet]") {
  // Behind the wall (y < 0) above the floor's level (z > 0): the wall's face
  // is nearest, the floor's nearest point is the fold's edge, also in reach.
  const Mesh m = fold();
  const double radius = 0.4;
  const double x = GENERATE(0.3, 1.0, 1.5);
  const Vec3 centre(x, -0.2, 0.25);
  CAPTURE(x);
  const std::vector<Contact> found = contacts(m, centre, radius);
  REQUIRE(found.size() == 1);
  REQUIRE(found[0].distance == Approx(0.2));
  REQUIRE((found[0].normal + Vec3::UnitY()).norm() <= 1e-8);
}

namespace {

// History of one step's contacts: the previous step's, matched.
std::vector<int> hand_over(const std::vector<Contact>& previous, const std::vector<Contact>& current) {
  std::vector<FeatureId> pf, cf;
  std::vector<Vec3> pp, cp;
  for (const Contact& c : previous) {
    pf.push_back(c.feature);
    pp.push_back(c.point);
  }
  for (const Contact& c : current) {
    cf.push_back(c.feature);
    cp.push_back(c.point);
  }
  std::vector<int> continues;
  gfem::match_facet_history(pf, pp, cf, cp, continues);
  REQUIRE(continues.size() == current.size());
  return continues;
}

}  // namespace

TEST_CASE("a sphere rolling across a flat mesh keeps its contact history over edges and vertices", "[facet]") {
  const bool triangles = GENERATE(false, true);
  const double radius = GENERATE(0.3, 1.2);
  const bool turned = GENERATE(false, true);
  const gfem::Mat3 frame = grid_frame(turned);
  const Mesh m = flat_grid(3, triangles, frame, Vec3::Zero());
  // Lines in steps of 1/20: through two vertices along the diagonal, along
  // the edge y = 1, and across edges at a generic angle.
  const int line = GENERATE(0, 1, 2);
  CAPTURE(triangles, radius, line);
  std::vector<Contact> previous;
  for (int k = 4; k <= 56; ++k) {
    const double s = k / 20.0;
    const Vec3 at = line == 0 ? Vec3(s, s, 0.0) : line == 1 ? Vec3(s, 1.0, 0.0) : Vec3(s, 0.6 + 0.6 * s, 0.0);
    const Vec3 centre = frame * (at + 0.8 * radius * Vec3::UnitZ());
    CAPTURE(turned, k);
    const std::vector<Contact> current = contacts(m, centre, radius);
    REQUIRE(current.size() == 1);
    const std::vector<int> continues = hand_over(previous, current);
    if (!previous.empty()) REQUIRE(continues[0] == 0);
    previous = current;
  }
}

TEST_CASE("two contacts moving along a concave fold each keep their own history", "[facet]") {
  const Mesh m = fold();
  const double radius = 0.4;
  std::vector<Contact> previous;
  for (int k = 4; k <= 56; ++k) {
    const Vec3 centre(k / 20.0, 0.32, 0.3);
    CAPTURE(k);
    const std::vector<Contact> current = contacts(m, centre, radius);
    REQUIRE(current.size() == 2);
    const std::vector<int> continues = hand_over(previous, current);
    if (previous.empty()) {
      REQUIRE(continues == std::vector<int>{-1, -1});
    } else {
      for (std::size_t i = 0; i < current.size(); ++i) {
        REQUIRE(continues[i] >= 0);
        // The floor's contact continues the floor's, the wall's the wall's.
        REQUIRE(current[i].normal.dot(previous[static_cast<std::size_t>(continues[i])].normal) > 0.99);
      }
    }
    previous = current;
  }
}

TEST_CASE("a contact far from every previous one starts fresh", "[facet]") {
  const Mesh m = flat_grid(3, false, grid_frame(false), Vec3::Zero());
  const double radius = 0.3;
  // Over facet (0, 0), then over facet (2, 2): their nodes are disjoint.
  const std::vector<Contact> before = contacts(m, Vec3(0.5, 0.5, 0.2), radius);
  const std::vector<Contact> after = contacts(m, Vec3(2.5, 2.5, 0.2), radius);
  REQUIRE(before.size() == 1);
  REQUIRE(after.size() == 1);
  REQUIRE(hand_over(before, after) == std::vector<int>{-1});
  REQUIRE(hand_over({}, after) == std::vector<int>{-1});
  REQUIRE(hand_over(before, {}).empty());
}

TEST_CASE("a previous contact hands its history to one current contact only", "[facet]") {
  // One previous face contact; two current contacts on facets that both share
  // nodes with it: the nearer one continues it, the other starts fresh.
  const Mesh m = flat_grid(3, false, grid_frame(false), Vec3::Zero());
  const std::vector<Contact> before = contacts(m, Vec3(1.5, 1.5, 0.2), 0.3);
  const std::vector<Contact> near = contacts(m, Vec3(1.5, 2.5, 0.2), 0.3);
  const std::vector<Contact> far = contacts(m, Vec3(2.5, 2.5, 0.2), 0.3);
  REQUIRE(before.size() == 1);
  std::vector<Contact> current{far[0], near[0]};
  REQUIRE(hand_over(before, current) == std::vector<int>{-1, 0});
}
