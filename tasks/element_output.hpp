#pragma once
// Each element kind's stresses at the end of a run: one table per kind that
// the model has (Kind::csv_file, shells.csv for the shell quads), one row per
// element in index order: element, cx, cy, cz (centroid, m), then the kind's
// own columns (Kind::csv_header; for shells the local-frame membrane
// resultants nxx, nyy, nxy in N/m, bending mxx, myy, mxy in N m/m, and the von
// Mises stress at the bottom, middle and top surfaces in Pa).
#include <filesystem>

#include "tasks/simulation.hpp"

namespace gfem {

// Writes each table atomically (tasks/atomic_file.hpp); none for a kind
// without elements.
void write_element_tables(const std::filesystem::path& dir, const Simulation& sim);
void write_element_tables(const std::filesystem::path& dir, const Model& model);  // a static analysis's

}  // namespace gfem
