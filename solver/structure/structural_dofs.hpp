#pragma once
// The unknowns of a static or modal analysis (docs/architecture.md,
// "Structural analyses"): every DOF of a finite-element node that no
// support fixes; rotations only on nodes that a rotational kind (shells)
// carries, translations on every element node. Sphere nodes carry none.
#include <cstdint>
#include <string>
#include <vector>

#include "solver/model.hpp"

namespace gfem {

inline constexpr int kNodeDofs = 6;  // full DOF 6 v + k: k = 0-2 translations, 3-5 rotations

struct StructuralDofs {
  std::vector<int> unknown_of;  // per full DOF: its index among the unknowns, -1 where it is none
  std::vector<int> full_of;     // per unknown: its full DOF
  // Per full DOF: an element carries it (fixed or not); a fixed one has a reaction.
  std::vector<std::uint8_t> carried;
  int count() const { return static_cast<int>(full_of.size()); }
};

StructuralDofs structural_dofs(const Model& model);

// "node 17 (global id 17), rotation about y": how messages name a full DOF.
std::string describe_dof(const Model& model, int full_dof);

}  // namespace gfem
