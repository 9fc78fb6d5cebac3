#pragma once
// Cylinders and spheres of tetrahedra, meshed by Gmsh (docs/solids.md).
#include <cstddef>

#include "scenarios/solid_mesh.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// The cylinder whose one end is centred on base_m, whose axis runs along
// axis_m (its length the cylinder's length) and of radius radius_m, meshed
// by Gmsh's Delaunay mesher with edges of about target_size_m. Node sets:
// "bottom" (the end at base), "top" (the end at base + axis), "side". The
// faceted mesh lies inside the cylinder: its nodes are on the surface.
// Throws std::invalid_argument on sizes that are not finite and positive,
// or when the mesh would have more than about max_tets elements (estimated
// from the volume before meshing); GmshError when Gmsh fails.
SolidMesh tetrahedral_cylinder(const Vec3& base_m, const Vec3& axis_m, double radius_m, double target_size_m,
                               std::size_t max_tets);

// The ball of radius_m around centre_m, as the cylinder. Node set: "surface".
SolidMesh tetrahedral_sphere(const Vec3& centre_m, double radius_m, double target_size_m, std::size_t max_tets);

}  // namespace gfem
