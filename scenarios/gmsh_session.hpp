#pragma once
// The one owner of Gmsh's process-wide state (docs/solids.md): Gmsh keeps a
// single current model, options and logger for the whole process, so every
// use of it goes through a GmshSession, which initialises it quietly and
// reproducibly and finalises it when done. Only gmsh_session.cpp,
// solid_shapes.cpp and solid_mesh_file.cpp include gmsh.h.
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

#include "scenarios/solid_mesh.hpp"

namespace gfem {

// A Gmsh error (its own message, or what gfem found wrong with its output).
class GmshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class GmshSession {
 public:
  // Gmsh initialised without configuration files (the user's gmshrc must not
  // change a mesh), General.Terminal 0 (nothing printed), one thread and a
  // fixed random seed: the same input gives the same mesh, bit for bit.
  // Sessions wait for one another: Gmsh has one state per process.
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

  // The tetrahedra (Gmsh element type 4) of the current model with the nodes
  // they use, numbered in the order of Gmsh's node tags, and `cell` the
  // element's Gmsh tag. Orientation and checks are the caller's.
  struct Tetrahedra {
    std::vector<Vec3> points;
    std::vector<std::array<std::uint32_t, 4>> tets;
    std::vector<std::size_t> element_tag;               // Gmsh's tag of each tetrahedron
    std::map<std::size_t, std::uint32_t> point_of_tag;  // Gmsh node tag -> index into points
    std::vector<std::size_t> unused_tags;               // nodes of the model no tetrahedron uses (left out)
  };
  // Throws GmshError naming the first 3-D element that is not a 4-node
  // tetrahedron (second-order tetrahedra, hexahedra, prisms, pyramids).
  Tetrahedra tetrahedra() const;

  // Nodes of each named physical group of the current model, as point indices
  // of `t` (nodes outside t's tetrahedra left out; empty groups dropped).
  std::map<std::string, std::vector<std::uint32_t>> physical_groups(const Tetrahedra& t) const;

 private:
  std::unique_lock<std::mutex> lock_;
};

}  // namespace gfem
