#pragma once
// The shell elements' stresses at the end of a run: shells.csv, one row per
// element (the per-element output of the shells issue; the VTK files of the
// rendering issue will carry the same per frame).
#include <filesystem>

#include "tasks/simulation.hpp"

namespace gfem {

// Writes dir/shells.csv atomically (tasks/atomic_file.hpp), one row per shell
// element in index order: element, cx, cy, cz (centroid, m), the membrane
// resultants nxx, nyy, nxy (N/m) and bending resultants mxx, myy, mxy (N m/m)
// in the element's local frame, and the von Mises stress at its bottom,
// middle and top surfaces (Pa). Nothing when the model has no shells.
void write_shells_csv(const std::filesystem::path& dir, const Simulation& sim);

}  // namespace gfem
