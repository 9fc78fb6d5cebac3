// The hopper: four trapezoidal walls, meshed in graded rows.
//
// One wall is meshed in its own plane, coordinates (u, s): u across the wall
// from its centre line, s up the slant from the outlet. Rows run along
// constant s, so every row line meets the two slanted side edges at the same
// s on every wall and the corner edges conform. A plain row keeps its number
// of columns; a transition row turns some of its cells into 3-to-1 templates
// (one edge below, three above, four quads and two interior nodes), each of
// which adds two columns. The wall widens by (top - outlet) / slant per unit
// of s, so the templates keep the column width near the target size from the
// 100 mm outlet to the 966 mm top of the reference hopper instead of shrinking
// a fixed number of columns to slivers at the outlet.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "scenarios/shell_mesh.hpp"

namespace gfem {

namespace {

struct WallRow {
  double height_m;                        // along the slant
  std::vector<std::uint32_t> templates;  // cells (from u = min) that become 3-to-1 templates
};

// A template's two interior nodes sit at mid height, moved this fraction of
// the coarse edge in from the straight line between their lower and upper
// corners: far enough from the flanks to keep the angles open, not so far
// that the edge between them becomes short.
constexpr double template_inset = 0.2;
// Templates stay off this fraction of the row at each side: there the rows
// already lean with the slanted side edge, and a template would add its own
// lean to it.
constexpr double template_margin = 0.2;

// Which rows the wall gets: walk up the slant, adding a plain row while its
// top would keep the columns no wider than the target, else a transition row
// with the templates that bring the columns back to the target.
std::vector<WallRow> plan_rows(double outlet_width_m, double top_width_m, double slant_m, double target_size_m,
                               std::uint32_t outlet_columns) {
  const double widening = (top_width_m - outlet_width_m) / slant_m;
  const double side_factor = std::hypot(1.0, 0.5 * widening);  // side edge length per unit of s
  // A plain row is sized so that its central edges (length h) and its side
  // edges (h times side_factor) straddle the target; a transition row is
  // taller, because each template splits it into two layers, but its side
  // edges stay below 1.45 x target.
  const double plain_m = 2.0 * target_size_m / (1.0 + side_factor);
  const double transition_m = std::min(1.1 * target_size_m, 1.45 * target_size_m / side_factor);
  auto width = [&](double s) { return outlet_width_m + widening * std::min(s, slant_m); };

  std::vector<WallRow> rows;
  double s = 0.0;
  std::uint32_t columns = outlet_columns;
  double phase = 0.0;
  // Stop once less than half a row is left: the rows are then stretched to
  // the slant height, by half a row over the whole slant at most.
  while (slant_m - s > 0.5 * plain_m || rows.empty()) {
    if (width(s + plain_m) / columns <= target_size_m) {
      rows.push_back({plain_m, {}});
      s += plain_m;
      continue;
    }
    const double wanted = std::round((width(s + transition_m) / target_size_m - columns) / 2.0);
    const auto count = static_cast<std::uint32_t>(std::max(1.0, wanted));
    // Spread the templates over the middle of the row, and shift them by the
    // golden ratio from one transition row to the next so that they do not
    // stack into a column of templates.
    phase = std::fmod(phase + 0.6180339887498949, 1.0);
    const double lo = template_margin * columns, hi = (1.0 - template_margin) * columns;
    std::vector<std::uint32_t> cells;
    for (std::uint32_t j = 0; j < count; ++j) {
      const double x = lo + (hi - lo) * (j + phase) / count;
      auto cell = static_cast<std::uint32_t>(std::clamp(std::floor(x), 0.0, columns - 1.0));
      // Two templates side by side would share a flank and make a node of
      // valence six: take the next free cell that has no template beside it.
      auto taken = [&](std::uint32_t c) {
        return std::any_of(cells.begin(), cells.end(), [&](std::uint32_t t) { return t + 1 >= c && t <= c + 1; });
      };
      std::uint32_t tries = 0;
      while (taken(cell) && tries < columns) {
        cell = (cell + 1) % columns;
        ++tries;
      }
      // A row too narrow for all of them takes what fits; the next rows
      // make up the rest.
      if (tries < columns) cells.push_back(cell);
    }
    std::sort(cells.begin(), cells.end());
    columns += 2 * static_cast<std::uint32_t>(cells.size());
    rows.push_back({transition_m, std::move(cells)});
    s += transition_m;
  }
  for (auto& row : rows) row.height_m *= slant_m / s;
  return rows;
}

// One wall in its plane: points (u, s), quads counter-clockwise in (u, s),
// and for every row line the index of its first node; a line's nodes are
// contiguous from u = min to u = max.
struct Wall {
  std::vector<std::array<double, 2>> points;
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::vector<std::uint32_t> line_start, line_columns;
};

Wall mesh_wall(double outlet_width_m, double top_width_m, double slant_m, std::uint32_t outlet_columns,
               const std::vector<WallRow>& rows) {
  Wall wall;
  // Row lines first, each evenly divided, so that their nodes are contiguous.
  double s = 0.0;
  std::uint32_t columns = outlet_columns;
  for (std::size_t k = 0; k <= rows.size(); ++k) {
    if (k == rows.size()) s = slant_m;  // the top rim exactly, whatever the sum's round-off
    const double width = outlet_width_m + (top_width_m - outlet_width_m) * s / slant_m;
    wall.line_start.push_back(static_cast<std::uint32_t>(wall.points.size()));
    wall.line_columns.push_back(columns);
    for (std::uint32_t i = 0; i <= columns; ++i)
      wall.points.push_back({width * (static_cast<double>(i) / columns - 0.5), s});
    if (k < rows.size()) {
      s += rows[k].height_m;
      columns += 2 * static_cast<std::uint32_t>(rows[k].templates.size());
    }
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::uint32_t below = wall.line_start[k], above = wall.line_start[k + 1];
    std::uint32_t j = 0;  // the column above that the next cell starts at
    auto next_template = rows[k].templates.begin();
    for (std::uint32_t i = 0; i < wall.line_columns[k]; ++i) {
      const std::uint32_t b0 = below + i, b1 = below + i + 1, t0 = above + j;
      if (next_template == rows[k].templates.end() || *next_template != i) {
        wall.quads.push_back({b0, b1, t0 + 1, t0});
        ++j;
        continue;
      }
      ++next_template;
      const auto interior = [&](std::uint32_t bottom, std::uint32_t top, double inward) {
        const auto& pb = wall.points[bottom];
        const auto& pt = wall.points[top];
        const double coarse = wall.points[b1][0] - wall.points[b0][0];
        wall.points.push_back({0.5 * (pb[0] + pt[0]) + inward * template_inset * coarse, 0.5 * (pb[1] + pt[1])});
        return static_cast<std::uint32_t>(wall.points.size() - 1);
      };
      const std::uint32_t p1 = interior(b0, t0 + 1, 1.0), p2 = interior(b1, t0 + 2, -1.0);
      wall.quads.push_back({b0, b1, p2, p1});
      wall.quads.push_back({b0, p1, t0 + 1, t0});
      wall.quads.push_back({p1, p2, t0 + 2, t0 + 1});
      wall.quads.push_back({p2, b1, t0 + 3, t0 + 2});
      j += 3;
    }
  }
  return wall;
}

}  // namespace

ShellMesh hopper(const Vec3& outlet_centre, double top_width_m, double outlet_width_m, double height_m,
                 double target_size_m) {
  // edge_divisions checks the sizes; the top must not be narrower, since
  // the rows only ever gain columns going up.
  const std::uint32_t outlet_columns = edge_divisions(outlet_width_m, target_size_m);
  edge_divisions(top_width_m, target_size_m);
  edge_divisions(height_m, target_size_m);
  if (top_width_m < outlet_width_m) throw std::invalid_argument("hopper: the top is narrower than the outlet");
  const double slant_m = std::hypot(height_m, 0.5 * (top_width_m - outlet_width_m));
  // The other generators' limit of 5e7 points, on a bound of the count: four
  // walls of at most top x slant, at most about four points per target-size
  // square (the template rows are denser than one).
  if (4.0 * 4.0 * top_width_m * slant_m / (target_size_m * target_size_m) > 5e7)
    throw std::invalid_argument("shell mesh: the target size asks for more than 5e7 points");

  const std::vector<WallRow> rows = plan_rows(outlet_width_m, top_width_m, slant_m, target_size_m, outlet_columns);
  const Wall wall = mesh_wall(outlet_width_m, top_width_m, slant_m, outlet_columns, rows);
  const std::uint32_t lines = static_cast<std::uint32_t>(wall.line_start.size());

  // Wall w is wall 0 (at y = -half width, u along +x) turned by w quarter
  // turns about the axis; its u = max side edge is the u = min side edge of
  // wall w + 1. Each wall makes its points except those on its u = min side,
  // which are the previous wall's u = max points.
  std::vector<std::uint32_t> left_line(wall.points.size(), lines);  // lines: not on the u = min side
  for (std::uint32_t line = 0; line < lines; ++line) left_line[wall.line_start[line]] = line;
  ShellMesh mesh;
  std::array<std::vector<std::uint32_t>, 4> global;
  for (std::uint32_t w = 0; w < 4; ++w) {
    // Exact quarter turns (cos, sin of w x 90 degrees): the corner points of
    // neighbouring walls must coincide to the bit.
    constexpr std::array<std::array<double, 2>, 4> turns{{{1.0, 0.0}, {0.0, 1.0}, {-1.0, 0.0}, {0.0, -1.0}}};
    const auto [cx, sx] = turns[w];
    global[w].assign(wall.points.size(), 0);
    for (std::uint32_t p = 0; p < wall.points.size(); ++p) {
      if (left_line[p] < lines) continue;
      const auto [u, s] = wall.points[p];
      // The same width as mesh_wall's, to the bit, so that the walls are congruent.
      const double y = -0.5 * (outlet_width_m + (top_width_m - outlet_width_m) * s / slant_m);
      global[w][p] = static_cast<std::uint32_t>(mesh.points.size());
      mesh.points.push_back(outlet_centre + Vec3(cx * u - sx * y, sx * u + cx * y, height_m * s / slant_m));
    }
  }
  for (std::uint32_t w = 0; w < 4; ++w)
    for (std::uint32_t p = 0; p < wall.points.size(); ++p)
      if (left_line[p] < lines) {
        const std::uint32_t line = left_line[p];
        global[w][p] = global[(w + 3) % 4][wall.line_start[line] + wall.line_columns[line]];
      }

  // Counter-clockwise in (u, s) makes the normal u x s, which points out of
  // the hopper and down; reversed, the normal points in, to the particles.
  for (std::uint32_t w = 0; w < 4; ++w)
    for (const auto& q : wall.quads) mesh.quads.push_back({global[w][q[0]], global[w][q[3]], global[w][q[2]], global[w][q[1]]});

  auto rim = [&](std::uint32_t line) {
    std::vector<std::uint32_t> ids;
    for (std::uint32_t w = 0; w < 4; ++w)
      for (std::uint32_t i = 0; i <= wall.line_columns[line]; ++i) ids.push_back(global[w][wall.line_start[line] + i]);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
  };
  mesh.node_sets["outlet_rim"] = rim(0);
  mesh.node_sets["top_rim"] = rim(lines - 1);
  return mesh;
}

}  // namespace gfem
