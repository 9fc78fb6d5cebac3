// One contact per touched feature, and history hand-over between features.
// The rule and why it is what it is: see facet_contact_selection.hpp.
#include "solver/contact/facet_contact_selection.hpp"

#include <algorithm>
#include <cassert>

namespace gfem {
namespace {

int corner_count(const std::array<std::uint32_t, 4>& nodes) { return nodes[3] == kNoNode ? 3 : 4; }

int dimension(FacetFeature kind) {
  switch (kind) {
    case FacetFeature::face:
      return 2;
    case FacetFeature::edge:
      return 1;
    case FacetFeature::vertex:
      return 0;
  }
  return 0;
}

// Whether `feature` is the facet's face, one of its edges (two consecutive
// corners: a quad's diagonal is not an edge) or one of its corners.
bool facet_has(const std::array<std::uint32_t, 4>& nodes, const FeatureId& feature) {
  const int n = corner_count(nodes);
  switch (feature.kind) {
    case FacetFeature::face: {
      std::array<std::uint32_t, 4> sorted = nodes;
      std::sort(sorted.begin(), sorted.end());
      return sorted == feature.nodes;
    }
    case FacetFeature::edge:
      for (int i = 0; i < n; ++i) {
        const std::uint32_t u = nodes[static_cast<std::size_t>(i)];
        const std::uint32_t v = nodes[static_cast<std::size_t>((i + 1) % n)];
        if (std::min(u, v) == feature.nodes[0] && std::max(u, v) == feature.nodes[1]) return true;
      }
      return false;
    case FacetFeature::vertex:
      for (int i = 0; i < n; ++i)
        if (nodes[static_cast<std::size_t>(i)] == feature.nodes[0]) return true;
      return false;
  }
  return false;
}

// Contact points closer than this fraction of the radius are one point.
constexpr double kSamePoint = 1e-6;

// Marks an entry of `selected` as dropped while the merge step runs.
constexpr std::uint32_t kDropped = 0x80000000u;

bool shares_node(const FeatureId& a, const FeatureId& b) {
  for (std::uint32_t u : a.nodes)
    if (u != kNoNode && std::find(b.nodes.begin(), b.nodes.end(), u) != b.nodes.end()) return true;
  return false;
}

}  // namespace

FeatureId feature_of(const FacetCandidate& candidate) {
  const auto& nodes = candidate.nodes;
  const int n = corner_count(nodes);
  const std::size_t i = candidate.closest.index;
  FeatureId id;
  id.kind = candidate.closest.feature;
  switch (id.kind) {
    case FacetFeature::face:
      id.nodes = nodes;
      break;
    case FacetFeature::edge:
      id.nodes[0] = nodes[i];
      id.nodes[1] = nodes[(i + 1) % static_cast<std::size_t>(n)];
      break;
    case FacetFeature::vertex:
      id.nodes[0] = nodes[i];
      break;
  }
  std::sort(id.nodes.begin(), id.nodes.end());  // kNoNode, the largest, stays last
  return id;
}

void select_facet_contacts(std::span<const FacetCandidate> candidates, double radius_m,
                           std::vector<std::uint32_t>& selected) {
  // This runs for every sphere near a wall at every step, inside parallel
  // loops: no allocation beyond `selected`, whose capacity the caller keeps.
  // A sphere has a handful of candidates, so quadratic work is the cheap way,
  // and it keeps the result independent of any container order. Features are
  // recomputed where needed (feature_of sorts four ids) rather than stored.
  selected.clear();
  const std::size_t n = candidates.size();
  assert(n < kDropped && "candidate indices must leave the top bit free");
  auto touching = [&](std::size_t k) { return candidates[k].distance < radius_m; };

  // Steps 1 and 2: shadowing, and one count per feature.
  for (std::size_t k = 0; k < n; ++k) {
    if (!touching(k)) continue;
    const FeatureId fk = feature_of(candidates[k]);
    bool keep = true;
    for (std::size_t m = 0; m < n && keep; ++m) {
      if (m == k || !touching(m)) continue;
      const FeatureId fm = feature_of(candidates[m]);
      if (fm == fk) {
        keep = m > k;  // found by several facets: the first of them counts
        continue;
      }
      if (!facet_has(candidates[m].nodes, fk)) continue;
      // Facet m holds feature k but is closest elsewhere: the sphere is not
      // in feature k's region as seen from m, so feature k is not where the
      // surface is closest (shadowed). Among equally close features of one
      // dimension m's own choice stands (facets tie only by rounding).
      const int dm = dimension(fm.kind), dk = dimension(fk.kind);
      const double gap_m = candidates[m].distance, gap_k = candidates[k].distance;
      if (dm > dk || (dm == dk && gap_m <= gap_k) || gap_m < gap_k) keep = false;
    }
    if (keep) selected.push_back(static_cast<std::uint32_t>(k));
  }

  // Step 3: contacts of neighbouring features (one node in common) at one
  // point, to within rounding, are one contact (see the header). Of such a
  // group the closest counts (the higher dimension, then the first, among
  // equals). Dropped entries are marked in place with the top bit, because
  // the decision for each one looks at all the unshadowed ones.
  auto better = [&](std::size_t j, std::size_t k, const FeatureId& fj, const FeatureId& fk) {
    const double dj = candidates[j].distance, dk = candidates[k].distance;
    if (dj != dk) return dj < dk;
    const int mj = dimension(fj.kind), mk = dimension(fk.kind);
    return mj != mk ? mj > mk : j < k;
  };
  for (std::uint32_t& entry : selected) {
    const std::size_t k = entry & ~kDropped;
    const FeatureId fk = feature_of(candidates[k]);
    for (const std::uint32_t other : selected) {
      const std::size_t j = other & ~kDropped;
      if (j == k) continue;
      const FeatureId fj = feature_of(candidates[j]);
      if (better(j, k, fj, fk) && shares_node(fj, fk) &&
          (candidates[j].closest.point - candidates[k].closest.point).norm() <= kSamePoint * radius_m) {
        entry |= kDropped;
        break;
      }
    }
  }
  std::erase_if(selected, [](std::uint32_t entry) { return (entry & kDropped) != 0; });

  // Step 4: safety net for meshes the argument in the header does not cover
  // (non-conforming or duplicated facets): a sphere that touches keeps at
  // least its closest candidate.
  if (selected.empty()) {
    std::size_t best = n;
    for (std::size_t k = 0; k < n; ++k)
      if (touching(k) && (best == n || candidates[k].distance < candidates[best].distance)) best = k;
    if (best < n) selected.push_back(static_cast<std::uint32_t>(best));
  }
}

void match_facet_history(std::span<const FeatureId> previous, std::span<const Vec3> previous_points,
                         std::span<const FeatureId> current, std::span<const Vec3> current_points,
                         std::vector<int>& continues) {
  assert(previous.size() == previous_points.size() && current.size() == current_points.size());
  // Per sphere and step, like the selection: no allocation beyond
  // `continues`, and a handful of contacts on either side.
  continues.assign(current.size(), -1);
  auto claimed = [&](std::size_t j) {
    return std::find(continues.begin(), continues.end(), static_cast<int>(j)) != continues.end();
  };
  // The same feature, still touched.
  for (std::size_t i = 0; i < current.size(); ++i)
    for (std::size_t j = 0; j < previous.size(); ++j)
      if (previous[j] == current[i] && !claimed(j)) {
        continues[i] = static_cast<int>(j);
        break;
      }
  // A neighbouring feature (one node or more in common): the sphere moved
  // from one to the other. Pairs are taken closest contact points first, over
  // all pairs at once, so that two contacts moving side by side (a corner)
  // each keep their own history; ties go to the lower current, then the
  // lower previous index (the scan order with a strict comparison).
  for (;;) {
    double best2 = 0.0;
    std::size_t best_i = current.size(), best_j = previous.size();
    for (std::size_t i = 0; i < current.size(); ++i) {
      if (continues[i] >= 0) continue;
      for (std::size_t j = 0; j < previous.size(); ++j) {
        if (claimed(j) || !shares_node(current[i], previous[j])) continue;
        const double d2 = (current_points[i] - previous_points[j]).squaredNorm();
        if (best_i == current.size() || d2 < best2) {
          best2 = d2;
          best_i = i;
          best_j = j;
        }
      }
    }
    if (best_i == current.size()) break;
    continues[best_i] = static_cast<int>(best_j);
  }
}

}  // namespace gfem
