#pragma once
// A scenario's walls as STL surfaces, for other codes to read the very
// facets gfem uses (`gfem mesh`; the LIGGGHTS peer runs of bench/peers/).
#include <string>

#include "scenarios/mesh_import.hpp"
#include "scenarios/scenario.hpp"
#include "solver/model.hpp"

namespace gfem {

// The wall's facets as triangles at the nodes' present positions, its nodes
// as the points (in node order): a triangle facet as it is, a quad facet
// (a, b, c, d) as (a, b, c) and (a, c, d), in facet order.
TriangleMesh wall_triangles(const Model& model, const WallSource& wall);

// ASCII STL: `solid NAME`, one facet per triangle with its unit normal by
// the right-hand rule, `endsolid NAME`. Coordinates are written in the
// shortest form that reads back as the same double (0.483, not
// 0.48299999999999998), so a reader in double precision gets the facets to
// the bit; STL readers in single precision (VTK's) round them to float.
std::string stl_text(const std::string& solid_name, const TriangleMesh& mesh);

}  // namespace gfem
