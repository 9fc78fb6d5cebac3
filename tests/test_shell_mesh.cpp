// Shell mesh generators: the plate, the bin (open box) and the graded hopper
// cover exactly their surfaces, conform, face the documented side, keep their
// elements near the target size, and name the right nodes.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "scenarios/shell_mesh.hpp"

namespace {

using gfem::ShellMesh;
using gfem::Vec3;
using Edge = std::pair<std::uint32_t, std::uint32_t>;

// The reference geometry (the LIGGGHTS peer's walls, bench/peers/hopper.in):
// hopper outlet at z = 0.55 m, the bin's floor at z = 0.
const Vec3 outlet_centre(0.0, 0.0, 0.55);
constexpr double top_width = 0.966, outlet_width = 0.1, hopper_height = 0.25;
constexpr double bin_width = 0.48, bin_height = 0.5;

ShellMesh reference_hopper(double size) { return gfem::hopper(outlet_centre, top_width, outlet_width, hopper_height, size); }
ShellMesh reference_bin(double size) { return gfem::open_box(Vec3::Zero(), bin_width, bin_width, bin_height, size); }

Vec3 corner(const ShellMesh& m, std::size_t q, int k) { return m.points[m.quads[q][static_cast<std::size_t>(k) & 3u]]; }

// Along the normal of the counter-clockwise corners, length twice the area
// (exact for a flat quad).
Vec3 area_vector(const ShellMesh& m, std::size_t q) {
  return 0.5 * (corner(m, q, 2) - corner(m, q, 0)).cross(corner(m, q, 3) - corner(m, q, 1));
}

double total_area(const ShellMesh& m) {
  double area = 0.0;
  for (std::size_t q = 0; q < m.quads.size(); ++q) area += area_vector(m, q).norm();
  return area;
}

// How many quads use each edge, by its end points (lower index first), and
// how many use it in each direction.
struct EdgeUse {
  std::map<Edge, int> undirected, directed;
};

EdgeUse edge_use(const ShellMesh& m) {
  EdgeUse use;
  for (const auto& q : m.quads)
    for (int k = 0; k < 4; ++k) {
      const std::uint32_t a = q[static_cast<std::size_t>(k)], b = q[static_cast<std::size_t>((k + 1) % 4)];
      ++use.undirected[{std::min(a, b), std::max(a, b)}];
      ++use.directed[{a, b}];
    }
  return use;
}

std::vector<Edge> boundary_edges(const ShellMesh& m) {
  std::vector<Edge> edges;
  for (const auto& [edge, count] : edge_use(m).undirected)
    if (count == 1) edges.push_back(edge);
  return edges;
}

// Every edge used by one or two quads, and a shared edge run once each way,
// so that neighbours agree on which side is up.
void require_conforming(const ShellMesh& m) {
  const EdgeUse use = edge_use(m);
  for (const auto& [edge, count] : use.undirected) {
    INFO("edge " << edge.first << "-" << edge.second);
    REQUIRE((count == 1 || count == 2));
  }
  for (const auto& [edge, count] : use.directed) {
    INFO("directed edge " << edge.first << "->" << edge.second);
    REQUIRE(count == 1);
  }
  for (const auto& q : m.quads) {
    REQUIRE(std::all_of(q.begin(), q.end(), [&](std::uint32_t i) { return i < m.points.size(); }));
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) REQUIRE(q[static_cast<std::size_t>(a)] != q[static_cast<std::size_t>(b)]);
  }
}

bool contains(const std::vector<std::uint32_t>& sorted_ids, std::uint32_t id) {
  return std::binary_search(sorted_ids.begin(), sorted_ids.end(), id);
}

// The boundary edges are exactly those with both ends in one of `rims`, and
// each closed rim has as many edges as nodes (open curves: one fewer).
void require_boundary_is(const ShellMesh& m, const std::vector<std::vector<std::uint32_t>>& rims, bool closed) {
  const std::vector<Edge> boundary = boundary_edges(m);
  std::size_t expected = 0;
  for (const auto& rim : rims) expected += rim.size() - (closed ? 0 : 1);
  CHECK(boundary.size() == expected);
  for (const auto& [a, b] : boundary) {
    INFO("boundary edge " << a << "-" << b);
    CHECK(std::any_of(rims.begin(), rims.end(), [&](const auto& rim) { return contains(rim, a) && contains(rim, b); }));
  }
}

// The closest two points of the mesh (a sweep along x after sorting).
double smallest_point_gap(const ShellMesh& m) {
  std::vector<Vec3> p = m.points;
  std::sort(p.begin(), p.end(), [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size() && p[j].x() - p[i].x() < gap; ++j) gap = std::min(gap, (p[j] - p[i]).norm());
  return gap;
}

struct Quality {
  double min_edge = std::numeric_limits<double>::infinity(), max_edge = 0.0;
  double min_angle_deg = 360.0, max_angle_deg = 0.0;
  bool convex = true;  // every corner turns the same way as the quad's normal
};

Quality quality(const ShellMesh& m) {
  Quality r;
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    const Vec3 normal = area_vector(m, q);
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = corner(m, q, k), to_next = corner(m, q, k + 1) - p, to_prev = corner(m, q, k + 3) - p;
      r.min_edge = std::min(r.min_edge, to_next.norm());
      r.max_edge = std::max(r.max_edge, to_next.norm());
      const double angle = std::atan2(to_next.cross(to_prev).norm(), to_next.dot(to_prev)) * 180.0 / std::numbers::pi;
      r.min_angle_deg = std::min(r.min_angle_deg, angle);
      r.max_angle_deg = std::max(r.max_angle_deg, angle);
      r.convex = r.convex && to_next.cross(to_prev).dot(normal) > 0.0;
    }
  }
  return r;
}

// The points that satisfy `on`, as sorted indices.
template <class Predicate>
std::vector<std::uint32_t> points_where(const ShellMesh& m, Predicate on) {
  std::vector<std::uint32_t> ids;
  for (std::uint32_t i = 0; i < m.points.size(); ++i)
    if (on(m.points[i])) ids.push_back(i);
  return ids;
}

constexpr double tol = 1e-12;  // m: round-off on coordinates of order 1 m

}  // namespace

// ---------------------------------------------------------------- plate

TEST_CASE("a plate has ceil(length / size) divisions along each edge", "[mesh]") {
  const double size = GENERATE(0.01, 0.03, 0.07, 0.5);
  CAPTURE(size);
  const Vec3 a(0.3, 0.0, 0.0), b(0.0, 0.2, 0.0);
  const ShellMesh m = gfem::rectangular_plate(Vec3(1.0, 2.0, 3.0), a, b, size);
  const auto na = static_cast<std::size_t>(std::ceil(0.3 / size - 1e-9)), nb = static_cast<std::size_t>(std::ceil(0.2 / size - 1e-9));
  CHECK(m.quads.size() == na * nb);
  CHECK(m.points.size() == (na + 1) * (nb + 1));
  CHECK(m.node_sets.at("edge_a0").size() == na + 1);
  CHECK(m.node_sets.at("edge_b0").size() == nb + 1);
}

TEST_CASE("a skewed plate covers its parallelogram, conforms and faces along a x b", "[mesh]") {
  const double size = GENERATE(0.01, 0.025, 0.04);
  CAPTURE(size);
  const Vec3 a(0.3, 0.1, -0.05), b(-0.05, 0.25, 0.1), origin(-0.2, 0.4, 1.0);
  const ShellMesh m = gfem::rectangular_plate(origin, a, b, size);
  CHECK(total_area(m) == Approx(a.cross(b).norm()).epsilon(1e-12));
  require_conforming(m);
  require_boundary_is(m, {m.node_sets.at("boundary")}, true);
  for (std::size_t q = 0; q < m.quads.size(); ++q) REQUIRE(area_vector(m, q).dot(a.cross(b)) > 0.0);
  CHECK(smallest_point_gap(m) > 1e-9);
}

TEST_CASE("plate node sets hold exactly the points on their edges", "[mesh]") {
  const double size = GENERATE(0.02, 0.045);
  CAPTURE(size);
  const Vec3 a(0.3, 0.1, -0.05), b(-0.05, 0.25, 0.1), origin(-0.2, 0.4, 1.0);
  const ShellMesh m = gfem::rectangular_plate(origin, a, b, size);
  // Plate coordinates (alpha, beta) in [0, 1]^2 from the normal equations.
  Eigen::Matrix<double, 3, 2> basis;
  basis << a, b;
  const Eigen::Matrix2d gram = basis.transpose() * basis;
  auto coords = [&](const Vec3& p) -> Eigen::Vector2d { return gram.ldlt().solve(basis.transpose() * (p - origin)); };
  auto near = [](double x, double y) { return std::abs(x - y) < 1e-12; };
  const std::map<std::string, std::vector<std::uint32_t>> expected{
      {"edge_a0", points_where(m, [&](const Vec3& p) { return near(coords(p)(1), 0.0); })},
      {"edge_a1", points_where(m, [&](const Vec3& p) { return near(coords(p)(1), 1.0); })},
      {"edge_b0", points_where(m, [&](const Vec3& p) { return near(coords(p)(0), 0.0); })},
      {"edge_b1", points_where(m, [&](const Vec3& p) { return near(coords(p)(0), 1.0); })},
      {"boundary", points_where(m, [&](const Vec3& p) {
         const Eigen::Vector2d c = coords(p);
         return near(c(0), 0.0) || near(c(0), 1.0) || near(c(1), 0.0) || near(c(1), 1.0);
       })},
      {"corners", points_where(m, [&](const Vec3& p) {
         const Eigen::Vector2d c = coords(p);
         return (near(c(0), 0.0) || near(c(0), 1.0)) && (near(c(1), 0.0) || near(c(1), 1.0));
       })},
  };
  CHECK(m.node_sets.size() == expected.size());
  for (const auto& [name, ids] : expected) {
    INFO("node set " << name);
    REQUIRE(m.node_sets.count(name) == 1);
    CHECK(m.node_sets.at(name) == ids);
  }
  CHECK(m.node_sets.at("corners").size() == 4);
  CHECK(m.points[m.node_sets.at("corners").front()] == origin);
}

// ---------------------------------------------------------------- bin

TEST_CASE("the bin covers its floor and four walls", "[mesh]") {
  const double size = GENERATE(0.01, 0.02, 0.035, 0.07);
  CAPTURE(size);
  const ShellMesh m = reference_bin(size);
  CHECK(total_area(m) == Approx(bin_width * bin_width + 4.0 * bin_width * bin_height).epsilon(1e-12));
}

TEST_CASE("the bin conforms along its corner edges, and its only boundary is the top rim", "[mesh]") {
  const double size = GENERATE(0.013, 0.02, 0.07);
  CAPTURE(size);
  const ShellMesh m = reference_bin(size);
  require_conforming(m);
  require_boundary_is(m, {m.node_sets.at("top_rim")}, true);
  CHECK(smallest_point_gap(m) > 1e-9);
}

TEST_CASE("a box of unequal sides covers its surface and conforms", "[mesh]") {
  const double size = GENERATE(0.02, 0.05);
  CAPTURE(size);
  const Vec3 centre(0.3, -0.1, 0.2);
  const ShellMesh m = gfem::open_box(centre, 0.31, 0.17, 0.23, size);
  CHECK(total_area(m) == Approx(0.31 * 0.17 + 2.0 * (0.31 + 0.17) * 0.23).epsilon(1e-12));
  require_conforming(m);
  require_boundary_is(m, {m.node_sets.at("top_rim")}, true);
  for (const std::uint32_t i : m.node_sets.at("top_rim")) REQUIRE(m.points[i].z() == Approx(centre.z() + 0.23));
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    const Vec3 c = 0.25 * (corner(m, q, 0) + corner(m, q, 1) + corner(m, q, 2) + corner(m, q, 3));
    REQUIRE(area_vector(m, q).dot(centre + Vec3(0.0, 0.0, 0.115) - c) > 0.0);
  }
}

TEST_CASE("the bin's normals point into the bin", "[mesh]") {
  const ShellMesh m = reference_bin(GENERATE(0.02, 0.07));
  const Vec3 inside(0.0, 0.0, 0.5 * bin_height);
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    const Vec3 centre = 0.25 * (corner(m, q, 0) + corner(m, q, 1) + corner(m, q, 2) + corner(m, q, 3));
    INFO("quad " << q << " at " << centre.transpose());
    REQUIRE(area_vector(m, q).dot(inside - centre) > 0.0);
  }
}

TEST_CASE("the bin's elements are squares no larger than the target", "[mesh]") {
  const double size = GENERATE(0.013, 0.02, 0.07);
  CAPTURE(size);
  const Quality r = quality(reference_bin(size));
  CHECK(r.max_edge <= size * (1.0 + 1e-12));
  CHECK(r.min_edge >= 0.5 * size);
  CHECK(r.min_angle_deg == Approx(90.0));
  CHECK(r.max_angle_deg == Approx(90.0));
}

TEST_CASE("bin node sets hold exactly the points on the floor, its edges, the walls and the rim", "[mesh]") {
  const double size = GENERATE(0.02, 0.035);
  CAPTURE(size);
  const ShellMesh m = reference_bin(size);
  const double half = 0.5 * bin_width;
  auto on_wall = [&](const Vec3& p) { return std::abs(std::abs(p.x()) - half) < tol || std::abs(std::abs(p.y()) - half) < tol; };
  auto on_floor = [&](const Vec3& p) { return std::abs(p.z()) < tol; };
  const std::map<std::string, std::vector<std::uint32_t>> expected{
      {"floor", points_where(m, on_floor)},
      {"floor_edges", points_where(m, [&](const Vec3& p) { return on_floor(p) && on_wall(p); })},
      {"top_rim", points_where(m, [&](const Vec3& p) { return std::abs(p.z() - bin_height) < tol; })},
      {"walls", points_where(m, on_wall)},
  };
  CHECK(m.node_sets.size() == expected.size());
  for (const auto& [name, ids] : expected) {
    INFO("node set " << name);
    REQUIRE(m.node_sets.count(name) == 1);
    CHECK(m.node_sets.at(name) == ids);
  }
  const auto n = static_cast<std::size_t>(std::ceil(bin_width / size - 1e-9));
  CHECK(m.node_sets.at("top_rim").size() == 4 * n);
  CHECK(m.node_sets.at("floor_edges").size() == 4 * n);
}

// ---------------------------------------------------------------- hopper

TEST_CASE("the hopper covers its four trapezoids", "[mesh]") {
  const double size = GENERATE(0.01, 0.015, 0.02, 0.025, 0.03, 0.04, 0.05);
  CAPTURE(size);
  const double slant = std::hypot(hopper_height, 0.5 * (top_width - outlet_width));
  CHECK(total_area(reference_hopper(size)) == Approx(4.0 * 0.5 * (top_width + outlet_width) * slant).epsilon(1e-12));
}

TEST_CASE("the hopper conforms, its corner edges included, and is open at both rims only", "[mesh]") {
  const double size = GENERATE(0.01, 0.015, 0.02, 0.025, 0.03, 0.04, 0.05);
  CAPTURE(size);
  const ShellMesh m = reference_hopper(size);
  require_conforming(m);
  require_boundary_is(m, {m.node_sets.at("top_rim"), m.node_sets.at("outlet_rim")}, true);
  CHECK(smallest_point_gap(m) > 1e-9);
}

TEST_CASE("the hopper's normals point into the hopper", "[mesh]") {
  const double size = GENERATE(0.01, 0.02, 0.05);
  CAPTURE(size);
  const ShellMesh m = reference_hopper(size);
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    const Vec3 centre = 0.25 * (corner(m, q, 0) + corner(m, q, 1) + corner(m, q, 2) + corner(m, q, 3));
    const Vec3 axis_point(outlet_centre.x(), outlet_centre.y(), centre.z());
    INFO("quad " << q << " at " << centre.transpose());
    REQUIRE(area_vector(m, q).dot(axis_point - centre) > 0.0);
  }
}

TEST_CASE("the graded hopper keeps edges within 0.4..1.6 x target and angles within 30..150 degrees", "[mesh]") {
  const double size = GENERATE(0.008, 0.01, 0.012, 0.015, 0.018, 0.02, 0.022, 0.025, 0.03, 0.035, 0.04, 0.05);
  const ShellMesh m = reference_hopper(size);
  const Quality r = quality(m);
  INFO("size " << size << ": edges " << r.min_edge / size << ".." << r.max_edge / size << " x size, angles "
               << r.min_angle_deg << ".." << r.max_angle_deg << " deg, " << m.quads.size() << " quads");
  CHECK(r.min_edge >= 0.4 * size);
  CHECK(r.max_edge <= 1.6 * size);
  CHECK(r.min_angle_deg >= 30.0);
  CHECK(r.max_angle_deg <= 150.0);
  CHECK(r.convex);
}

TEST_CASE("the hopper has fewer columns at the outlet than at the top", "[mesh]") {
  const double size = GENERATE(0.01, 0.02, 0.05);
  CAPTURE(size);
  const ShellMesh m = reference_hopper(size);
  // Each rim edge near the target size: the columns follow the wall's width.
  const auto outlet = m.node_sets.at("outlet_rim").size(), top = m.node_sets.at("top_rim").size();
  CHECK(outlet == 4 * static_cast<std::size_t>(std::ceil(outlet_width / size - 1e-9)));
  CHECK(4.0 * top_width / static_cast<double>(top) == Approx(size).epsilon(0.25));
}

TEST_CASE("hopper rim node sets hold exactly the points at the top and at the outlet", "[mesh]") {
  const double size = GENERATE(0.01, 0.02, 0.035);
  CAPTURE(size);
  const ShellMesh m = reference_hopper(size);
  const double top_z = outlet_centre.z() + hopper_height;
  const auto top = points_where(m, [&](const Vec3& p) { return std::abs(p.z() - top_z) < tol; });
  const auto outlet = points_where(m, [&](const Vec3& p) { return std::abs(p.z() - outlet_centre.z()) < tol; });
  CHECK(m.node_sets.size() == 2);
  CHECK(m.node_sets.at("top_rim") == top);
  CHECK(m.node_sets.at("outlet_rim") == outlet);
  // On the square rims themselves, not merely at their heights.
  for (const std::uint32_t i : top) {
    const Vec3 d = m.points[i] - outlet_centre;
    REQUIRE(std::max(std::abs(d.x()), std::abs(d.y())) == Approx(0.5 * top_width).epsilon(1e-12));
  }
  for (const std::uint32_t i : outlet) {
    const Vec3 d = m.points[i] - outlet_centre;
    REQUIRE(std::max(std::abs(d.x()), std::abs(d.y())) == Approx(0.5 * outlet_width).epsilon(1e-12));
  }
}

TEST_CASE("every hopper point lies on the pyramid's surface", "[mesh]") {
  const double size = GENERATE(0.01, 0.02, 0.05);
  CAPTURE(size);
  const ShellMesh m = reference_hopper(size);
  for (const Vec3& p : m.points) {
    const Vec3 d = p - outlet_centre;
    const double half = 0.5 * (outlet_width + (top_width - outlet_width) * d.z() / hopper_height);
    INFO("point " << p.transpose());
    REQUIRE(d.z() >= -tol);
    REQUIRE(d.z() <= hopper_height + tol);
    REQUIRE(std::max(std::abs(d.x()), std::abs(d.y())) == Approx(half).margin(tol));
  }
}

TEST_CASE("hoppers of other shapes conform, cover their walls and face inwards", "[mesh]") {
  // Steeper, shallower and straight walls. Only the reference hopper is held
  // to the size and angle bounds: steep walls widen too slowly for the
  // template rows, and their longest edges reach about 1.7 x target.
  const auto [top, outlet, height] = GENERATE(table<double, double, double>(
      {{0.4, 0.1, 0.5}, {0.6, 0.05, 0.3}, {1.5, 0.08, 0.2}, {0.3, 0.3, 0.4}, {0.5, 0.3, 0.2}}));
  const double size = GENERATE(0.01, 0.03);
  CAPTURE(top, outlet, height, size);
  const Vec3 centre(0.1, -0.2, 1.0);
  const ShellMesh m = gfem::hopper(centre, top, outlet, height, size);
  const double slant = std::hypot(height, 0.5 * (top - outlet));
  CHECK(total_area(m) == Approx(2.0 * (top + outlet) * slant).epsilon(1e-12));
  require_conforming(m);
  require_boundary_is(m, {m.node_sets.at("top_rim"), m.node_sets.at("outlet_rim")}, true);
  CHECK(smallest_point_gap(m) > 1e-9);
  CHECK(quality(m).convex);
  for (std::size_t q = 0; q < m.quads.size(); ++q) {
    const Vec3 c = 0.25 * (corner(m, q, 0) + corner(m, q, 1) + corner(m, q, 2) + corner(m, q, 3));
    REQUIRE(area_vector(m, q).dot(Vec3(centre.x(), centre.y(), c.z()) - c) > 0.0);
  }
}

// ---------------------------------------------------------------- selections and bad input

TEST_CASE("nodes_inside_box selects the points inside, bounds included, sorted", "[mesh]") {
  const ShellMesh m = reference_bin(0.04);
  const Vec3 lower(-0.1, -0.3, -0.01), upper(0.12, 0.0, 0.2);
  const auto selected = gfem::nodes_inside_box(m, lower, upper);
  CHECK(selected == points_where(m, [&](const Vec3& p) {
          return p.x() >= lower.x() && p.x() <= upper.x() && p.y() >= lower.y() && p.y() <= upper.y() &&
                 p.z() >= lower.z() && p.z() <= upper.z();
        }));
  CHECK_FALSE(selected.empty());
  // A box that only touches the floor's plane takes the whole floor.
  CHECK(gfem::nodes_inside_box(m, Vec3(-1, -1, 0), Vec3(1, 1, 0)) == m.node_sets.at("floor"));
  CHECK(gfem::nodes_inside_box(m, Vec3(2, 2, 2), Vec3(3, 3, 3)).empty());
}

TEST_CASE("nearest_node finds the closest point, the lowest index on a tie", "[mesh]") {
  const ShellMesh m = gfem::rectangular_plate(Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 1, 0), 0.5);  // 3 x 3 nodes
  CHECK(gfem::nearest_node(m, Vec3(0.9, 0.6, 0.3)) == 5);  // (1, 0.5)
  CHECK(gfem::nearest_node(m, Vec3(0.25, 0.25, 0.0)) == 0);  // four equally close: 0, 1, 3, 4
  CHECK(gfem::nearest_node(m, Vec3(0.75, 1.0, 0.0)) == 7);   // 7 and 8 equally close
  CHECK_THROWS_AS(gfem::nearest_node(ShellMesh{}, Vec3::Zero()), std::invalid_argument);
}

TEST_CASE("generators refuse sizes that are not finite and positive, and an inverted hopper", "[mesh]") {
  const double bad = GENERATE(0.0, -0.01, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity());
  CAPTURE(bad);
  CHECK_THROWS_AS(gfem::rectangular_plate(Vec3::Zero(), Vec3(1, 0, 0), Vec3(0, 1, 0), bad), std::invalid_argument);
  CHECK_THROWS_AS(gfem::open_box(Vec3::Zero(), 1.0, 1.0, 1.0, bad), std::invalid_argument);
  CHECK_THROWS_AS(gfem::hopper(Vec3::Zero(), 1.0, 0.1, 0.2, bad), std::invalid_argument);
  CHECK_THROWS_AS(gfem::open_box(Vec3::Zero(), bad, 1.0, 1.0, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(gfem::hopper(Vec3::Zero(), 0.1, 1.0, 0.2, 0.02), std::invalid_argument);
  CHECK_THROWS_AS(gfem::rectangular_plate(Vec3::Zero(), Vec3(1, 0, 0), Vec3(2, 0, 0), 0.1), std::invalid_argument);
  CHECK_THROWS_AS(gfem::open_box(Vec3::Zero(), 1.0, 1.0, 1.0, 1e-9), std::invalid_argument);  // 1e18 points
}
