#pragma once
// All-quad surface meshes for shell structures (plates, the bin, the hopper)
// and the node selections that supports and loads are put on.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "solver/vec3.hpp"

namespace gfem {

// A conforming quad mesh: neighbouring quads share the nodes of every shared
// edge, and no two points coincide. Each quad lists its corners
// counter-clockwise seen from the side its normal points to; every generator
// says which side that is.
struct ShellMesh {
  std::vector<Vec3> points;                                   // m
  std::vector<std::array<std::uint32_t, 4>> quads;            // indices into points
  std::map<std::string, std::vector<std::uint32_t>> node_sets;  // sorted, unique point indices
};

// A flat parallelogram from `corner` spanned by edge_a and edge_b (m),
// ceil(|edge_a| / size) x ceil(|edge_b| / size) quads. Normal: along
// edge_a x edge_b. Node sets: "boundary", "edge_a0" (from corner along
// edge_a), "edge_a1" (the opposite edge), "edge_b0" (from corner along
// edge_b), "edge_b1", "corners".
ShellMesh rectangular_plate(const Vec3& corner, const Vec3& edge_a_m, const Vec3& edge_b_m, double target_size_m);

// An open-top box, axes along x, y, z: the floor (its centre at
// floor_centre) and four side walls of the given height. Normals point into
// the box. Node sets: "floor" (every floor node, its perimeter included),
// "floor_edges" (the floor's perimeter), "top_rim" (the open top's edge),
// "walls" (every wall node, floor perimeter and top rim included).
ShellMesh open_box(const Vec3& floor_centre, double width_x_m, double width_y_m, double height_m,
                   double target_size_m);

// The four trapezoidal walls of a truncated square pyramid, axis along z,
// open at both ends: the square outlet (side outlet_width) centred at
// outlet_centre, the square top (side top_width >= outlet_width) `height`
// above it. The number of columns falls towards the outlet through 3-to-1
// transition templates, so that elements stay near the target size. Normals
// point into the hopper. Node sets: "top_rim", "outlet_rim".
// Tested bounds: for the reference hopper (966 mm top, 100 mm outlet, 250 mm
// high) at 8 to 50 mm every edge is within 0.51..1.50 x target and every
// angle within 47..146 degrees. Walls that widen more slowly (less than about
// 1.5 m per m of slant) still conform, but their template rows get edges up
// to about 1.7 x target and angles down to 40 degrees.
ShellMesh hopper(const Vec3& outlet_centre, double top_width_m, double outlet_width_m, double height_m,
                 double target_size_m);

// How many equal divisions an edge of length_m gets: ceil(length / size), at
// least 1. Throws std::invalid_argument on a size or length that is not
// finite and positive, or on more divisions than a mesh may hold.
std::uint32_t edge_divisions(double length_m, double target_size_m);

// Points inside the axis-aligned box [lower, upper] (bounds included), sorted.
std::vector<std::uint32_t> nodes_inside_box(const ShellMesh& mesh, const Vec3& lower, const Vec3& upper);

// The point closest to `point`; of equally close ones the lowest index.
// Throws std::invalid_argument on a mesh without points.
std::uint32_t nearest_node(const ShellMesh& mesh, const Vec3& point);

}  // namespace gfem
