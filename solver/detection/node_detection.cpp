#include "solver/detection/node_detection.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "solver/core/csr.hpp"
#include "solver/detection/facet_detection.hpp"

namespace gfem {

namespace {

Bounds facet_box(const Model& model, std::size_t f) {
  Bounds box;
  for (std::size_t k = 0; k < model.facets.corner_count(f); ++k) box.include(model.nodes.position[model.facets.nodes[f][k]]);
  return box;
}

double squared_distance_to_facet_box(const Model& model, std::size_t f, const Vec3& x) {
  const Bounds box = facet_box(model, f);
  return (box.lower - x).cwiseMax(x - box.upper).cwiseMax(Vec3::Zero()).squaredNorm();
}

// m: how far behind a solid's face (one-sided, a body's) a node stays its
// candidate: the face's longest edge, the depth to which the kernel still
// takes a node as behind it and sees it go through (node_contacts.cpp).
// Shells' and walls' facets: none beyond the range in front.
double depth_behind(const Model& model, std::size_t f) {
  if (model.facets.body[f] == kNoBody) return 0.0;
  const auto& x = model.nodes.position;
  const auto& c = model.facets.nodes[f];
  double longest = 0.0;
  for (std::size_t k = 0; k < model.facets.corner_count(f); ++k)
    longest = std::max(longest, (x[c[k]] - x[c[(k + 1) % model.facets.corner_count(f)]]).norm());
  return longest;
}

// Signed distance of x from a solid's face's plane, along its outward normal (m).
double signed_distance_to_face(const Model& model, std::size_t f, const Vec3& x) {
  const auto& p = model.nodes.position;
  const auto& c = model.facets.nodes[f];
  const Vec3 normal = (p[c[1]] - p[c[0]]).cross(p[c[2]] - p[c[0]]);
  const double area2 = normal.norm();
  return area2 > 0.0 ? (x - p[c[0]]).dot(normal) / area2 : 0.0;
}

// Each facet's reach (m): the skin, both half thicknesses (the thickest
// contact node's), the depth behind a solid's face.
std::vector<double> node_facet_reach(const Model& model, double skin) {
  double thickest_node = 0.0;
  for (const double h : model.contact_nodes.half_thickness) thickest_node = std::max(thickest_node, h);
  std::vector<double> reach(model.facets.size());
  for (std::size_t f = 0; f < reach.size(); ++f)
    reach[f] = skin + model.facets.half_thickness[f] + thickest_node + depth_behind(model, f);
  return reach;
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
  bin_facets_by_reach(c.node_facet_bins, c.node_grid, model, node_facet_reach(model, c.skin));
}

// Calls visit(target, deep) for the targets within the skin of contact node
// `rank`, ascending: facets of other bodies (in the node's cell, binned in
// index order), then planes (a solid's node only: shell nodes touch solids'
// faces alone). deep: a solid's face the node is behind by more than the
// range, up to depth_behind.
template <class Visit>
void for_each_target(const ContactState& c, const Model& model, std::size_t rank, Visit&& visit) {
  const ContactNodes& cn = model.contact_nodes;
  const Vec3& x = model.nodes.position[cn.node[rank]];
  const std::size_t cell = c.node_grid.cell_index(c.node_grid.coordinates(x));
  const FacetBins& bins = c.node_facet_bins;
  for (std::uint32_t k = bins.cell_start[cell]; k < bins.cell_start[cell + 1]; ++k) {
    const std::uint32_t f = bins.facet_in_cell[k];
    if (!may_touch(cn, rank, model.facets, f)) continue;
    const double range = c.skin + model.facets.half_thickness[f] + cn.half_thickness[rank];
    const double box_distance_squared = squared_distance_to_facet_box(model, f, x);
    if (box_distance_squared <= range * range) {
      visit(f, false);
      continue;
    }
    const double reach = range + depth_behind(model, f);
    if (box_distance_squared <= reach * reach && signed_distance_to_face(model, f, x) < -range) visit(f, true);
  }
  if (is_shell_contact_node(cn, rank)) return;
  for (std::uint32_t p = 0; p < model.planes.size(); ++p)
    if (model.planes[p].signed_distance(x) <= c.skin) visit(kPlaneTarget | p, false);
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
      for_each_target(c, model, k, [&](std::uint32_t, bool) { ++count; });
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
      for_each_target(c, model, k, [&](std::uint32_t target, bool deep) {
        list.pairs.first[slot] = static_cast<std::uint32_t>(k);
        list.deep[slot] = deep ? 1 : 0;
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
