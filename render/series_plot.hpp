#pragma once
// A plot of a run against time, from its series.csv, as a PNG drawn
// off-screen with VTK's chart classes: kinetic energy, touching contacts,
// and the census (particles per region) when the run counts them.
#include <filesystem>

namespace gfem::render {

// Throws std::runtime_error naming series_csv (and the line) when it cannot
// be read, or the PNG when it cannot be written (atomically).
void plot_series(const std::filesystem::path& series_csv, const std::filesystem::path& png, int width = 1600,
                 int height = 1200);

}  // namespace gfem::render
