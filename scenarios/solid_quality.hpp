#pragma once
// The shape quality of a solid mesh's tetrahedra, as `gfem check` reports it
// and the scenario's warnings say it (docs/solids.md, "Quality").
#include <cstdint>
#include <string>

#include "scenarios/scenario.hpp"

namespace gfem {

// Above this aspect ratio (longest edge / smallest altitude; 1.22 for the
// regular tetrahedron) an element is a sliver, needle or cap whose stable
// step is well below what its size suggests: a warning names it.
inline constexpr double kTetAspectWarning = 10.0;

struct WorstTet {
  double aspect_ratio = 0.0;  // -, longest edge / smallest altitude
  std::uint32_t element = 0;  // within the mesh (0-based)
  double stable_step_s = 0.0;  // that element's
  // How many times that element's stable step is below a regular
  // tetrahedron's with the same longest edge (its cost in dt).
  double step_shrink = 0.0;
};

// The worst-shaped tetrahedron of a [[solid_mesh]] (wall.element_kind is the
// tetrahedron's), on the model's current node positions.
WorstTet worst_tetrahedron(const Model& model, const WallSource& wall);

// The warning for a mesh whose worst element is above kTetAspectWarning, or empty.
std::string aspect_ratio_warning(const WallSource& wall, const WorstTet& worst);

}  // namespace gfem
