#pragma once
// Rigid walls of a generated shape's flat faces, each face one quad cut
// into two triangles: the surface a CAD export (STL) of the plate, the open
// box or the hopper holds, with no refinement, since a rigid face needs
// none ([[shell_mesh]] with facets = "triangles", docs/scenarios.md). The
// LIGGGHTS peer of scenarios/hopper_rigid.toml reads these very triangles
// (`gfem mesh` writes them as STL, bench/peers/hopper.in).
//
// Each face (a, b, c, d), corners in order around it, gives the triangles
// (a, b, c) and (a, c, d). Points are numbered in order of first use, the
// faces in the order each generator lists. Spheres touch either side of a
// facet, so the faces' windings, given for completeness, do not matter.
#include "scenarios/mesh_import.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// The parallelogram corner + s edge_a + t edge_b (0 <= s, t <= 1, m): the
// face (corner, corner + edge_a, corner + edge_a + edge_b, corner + edge_b).
// Throws std::invalid_argument if edge_a and edge_b are parallel.
TriangleMesh triangulated_plate(const Vec3& corner, const Vec3& edge_a_m, const Vec3& edge_b_m);

// The open-top box of shell_mesh.hpp's open_box: floor corners f0..f3 and top
// corners t0..t3 counter-clockwise seen from above, from (-x, -y); the floor
// (f0, f1, f2, f3), then the side walls (f[i], f[i+1], t[i+1], t[i]) for
// i = 0..3 (indices mod 4). Throws std::invalid_argument on a size that is
// not finite and positive.
TriangleMesh triangulated_open_box(const Vec3& floor_centre, double width_x_m, double width_y_m, double height_m);

// The truncated square pyramid of shell_mesh.hpp's hopper: outlet corners
// o0..o3 and top corners t0..t3 as the box's, walls (o[i], o[i+1], t[i+1],
// t[i]) for i = 0..3. Throws std::invalid_argument on a size that is not
// finite and positive, or a top narrower than the outlet.
TriangleMesh triangulated_hopper(const Vec3& outlet_centre, double top_width_m, double outlet_width_m,
                                 double height_m);

}  // namespace gfem
