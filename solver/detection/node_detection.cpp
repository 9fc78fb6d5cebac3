#include "solver/detection/node_detection.hpp"

#include <algorithm>
#include <utility>

#include "solver/core/csr.hpp"

namespace gfem {

namespace {

double squared_distance_to_facet_box(const Model& model, std::size_t f, const Vec3& x) {
  Bounds box;
  for (std::size_t k = 0; k < model.facets.corner_count(f); ++k) box.include(model.nodes.position[model.facets.nodes[f][k]]);
  return (box.lower - x).cwiseMax(x - box.upper).cwiseMax(Vec3::Zero()).squaredNorm();
}

// Cells as wide as the largest solid facet (or the skin): a facet then
// lands in a few cells. The grid has at most about 2 cells per contact node.
void plan_node_grid(ContactState& c, const Model& model) {
  const ContactNodes& cn = model.contact_nodes;
  Bounds nodes_box;
  for (const std::uint32_t v : cn.node) nodes_box.include(model.nodes.position[v]);
  double widest = c.skin;
  for (std::size_t f = 0; f < model.facets.size(); ++f) {
    if (model.facets.body[f] == kNoBody) continue;
    Bounds box;
    for (std::size_t k = 0; k < model.facets.corner_count(f); ++k) box.include(model.nodes.position[model.facets.nodes[f][k]]);
    widest = std::max(widest, (box.upper - box.lower).maxCoeff());
  }
  plan_grid(c.node_grid, nodes_box, widest > 0.0 ? widest : 1.0, cn.size());
  bin_facets(c.node_facet_bins, c.node_grid, model, c.skin);
}

// Calls visit(target) for the targets within the skin of contact node
// `rank`, ascending: facets of other bodies (in the node's cell, binned in
// index order), then planes.
template <class Visit>
void for_each_target(const ContactState& c, const Model& model, std::size_t rank, Visit&& visit) {
  const ContactNodes& cn = model.contact_nodes;
  const Vec3& x = model.nodes.position[cn.node[rank]];
  const std::size_t cell = c.node_grid.cell_index(c.node_grid.coordinates(x));
  const FacetBins& bins = c.node_facet_bins;
  for (std::uint32_t k = bins.cell_start[cell]; k < bins.cell_start[cell + 1]; ++k) {
    const std::uint32_t f = bins.facet_in_cell[k];
    if (!may_touch(cn, rank, model.facets, f)) continue;
    const double range = c.skin + model.facets.half_thickness[f];
    if (squared_distance_to_facet_box(model, f, x) <= range * range) visit(f);
  }
  for (std::uint32_t p = 0; p < model.planes.size(); ++p)
    if (model.planes[p].signed_distance(x) <= c.skin) visit(kPlaneTarget | p);
}

}  // namespace

void rebuild_node_contact_list(ContactState& c, const Model& model, const RangeLoop& over_nodes) {
  const ContactNodes& cn = model.contact_nodes;
  const std::size_t n = cn.size();
  plan_node_grid(c, model);
  c.counts.resize(n);
  over_nodes(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      std::uint32_t count = 0;
      for_each_target(c, model, k, [&](std::uint32_t) { ++count; });
      c.counts[k] = count;
    }
  });
  counts_to_offsets(c.counts, c.offsets);
  std::swap(c.previous_node_contacts, c.node_contacts);
  NodeContactList& list = c.node_contacts;
  list.resize(c.offsets[n]);
  list.node_start = c.offsets;
  over_nodes(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      std::size_t slot = c.offsets[k];
      const std::uint32_t id = model.nodes.id[cn.node[k]];
      for_each_target(c, model, k, [&](std::uint32_t target) {
        list.pairs.first[slot] = static_cast<std::uint32_t>(k);
        list.pairs.second[slot] = target;
        list.pairs.key[slot] = pair_key(id, target);
        ++slot;
      });
    }
  });
  carry_node_contact_history(c.previous_node_contacts, list);
  build_node_contact_incidence(c.node_incidence, list, model);
}

}  // namespace gfem
