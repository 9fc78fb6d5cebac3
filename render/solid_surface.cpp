#include "render/solid_surface.hpp"

#include <algorithm>

namespace gfem::render {

SolidSurface solid_surface(const std::vector<std::array<std::uint32_t, 4>>& cells) {
  // The face opposite corner a, outward for (x1 - x0) . ((x2 - x0) x (x3 - x0)) > 0.
  static constexpr std::array<std::array<int, 3>, 4> kFaces{{{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}}};
  struct Face {
    std::array<std::uint32_t, 3> key;  // sorted corners
    std::uint32_t cell;
    std::uint8_t opposite;
  };
  std::vector<Face> faces;
  faces.reserve(4 * cells.size());
  for (std::uint32_t c = 0; c < cells.size(); ++c)
    for (std::uint8_t a = 0; a < 4; ++a) {
      Face f{{cells[c][kFaces[a][0]], cells[c][kFaces[a][1]], cells[c][kFaces[a][2]]}, c, a};
      std::sort(f.key.begin(), f.key.end());
      faces.push_back(f);
    }
  std::vector<std::uint32_t> order(faces.size());
  for (std::uint32_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return faces[a].key < faces[b].key; });
  std::vector<bool> boundary(faces.size(), false);
  for (std::size_t k = 0; k < order.size();) {
    std::size_t same = k + 1;
    while (same < order.size() && faces[order[same]].key == faces[order[k]].key) ++same;
    if (same == k + 1) boundary[order[k]] = true;  // shared faces are inside the solid
    k = same;
  }
  SolidSurface surface;
  for (std::size_t k = 0; k < faces.size(); ++k) {
    if (!boundary[k]) continue;
    const auto& corners = cells[faces[k].cell];
    const auto& local = kFaces[faces[k].opposite];
    surface.triangles.push_back({corners[local[0]], corners[local[1]], corners[local[2]]});
    surface.cell.push_back(faces[k].cell);
  }
  return surface;
}

}  // namespace gfem::render
