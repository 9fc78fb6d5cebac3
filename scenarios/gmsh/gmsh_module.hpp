#pragma once
// The interface of gfem's Gmsh module (docs/solids.md): the one place that
// links Gmsh's C++ SDK and owns its process-wide state. The module is a
// shared library loaded on first use (scenarios/gmsh_backend.hpp), so that
// a gfem process that meshes no cylinder or sphere and reads no .msh file
// does not load Gmsh and its 60 libraries (0.35 s at every start).
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "solver/vec3.hpp"

namespace gfem {

// The tetrahedra (Gmsh element type 4) of a Gmsh model with the nodes they
// use, numbered in the order of Gmsh's node tags. Orientation and checks
// are the caller's.
struct GmshTetrahedra {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::vector<std::size_t> element_tag;                         // Gmsh's tag of each tetrahedron
  std::vector<std::size_t> unused_tags;                         // nodes of the model no tetrahedron uses (left out)
  std::map<std::string, std::vector<std::uint32_t>> node_sets;  // named physical groups, as point indices
};

// What the module does. Each call runs one Gmsh session: initialised without
// configuration files (a user's gmshrc must not change a mesh), with
// General.Terminal 0 (nothing printed), one thread and a fixed random seed,
// so the same input gives the same mesh bit for bit; finalised at the end.
// Calls wait for one another (Gmsh has one state per process). Failures
// throw std::runtime_error with Gmsh's message or what is wrong with its
// output (a 3-D element that is not a 4-node tetrahedron, named by tag).
struct GmshModule {
  // OpenCASCADE cylinder from base along axis (m), Delaunay-meshed with
  // edges of about size_m.
  GmshTetrahedra (*cylinder)(const Vec3& base_m, const Vec3& axis_m, double radius_m, double size_m);
  GmshTetrahedra (*sphere)(const Vec3& centre_m, double radius_m, double size_m);
  // The mesh of a .msh file (gmsh::open), with its named physical groups.
  GmshTetrahedra (*read_msh)(const std::string& file);
};

}  // namespace gfem

// The module's one exported symbol.
extern "C" const gfem::GmshModule* gfem_gmsh_module();
