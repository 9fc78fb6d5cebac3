#include "solver/contact/contact_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "solver/elements/shell_quad.hpp"
#include "solver/elements/tet/tet_kernel.hpp"
#include "solver/model.hpp"

namespace gfem {

namespace {

void append_contact_node(ContactNodes& c, std::uint32_t node, std::uint32_t body, std::uint16_t material,
                         double penalty_eigenvalue, double half_thickness) {
  c.node.push_back(node);
  c.body.push_back(body);
  c.material.push_back(material);
  c.penalty_eigenvalue.push_back(penalty_eigenvalue);
  c.half_thickness.push_back(half_thickness);
}

// Keeps the whole set sorted by node id (a permutation of all entries), so
// that the node-contact lists laid out in this order are sorted by key.
void sort_by_node_id(ContactNodes& c, const NodeStore& nodes) {
  std::vector<std::size_t> order(c.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return nodes.id[c.node[a]] < nodes.id[c.node[b]]; });
  ContactNodes sorted;
  for (const std::size_t k : order)
    append_contact_node(sorted, c.node[k], c.body[k], c.material[k], c.penalty_eigenvalue[k], c.half_thickness[k]);
  c = std::move(sorted);
}

}  // namespace

void add_contact_nodes(ContactNodes& contact_nodes, const Facets& facets, std::size_t first_facet,
                       std::size_t facet_count, const TetElements& tets, std::size_t first_tet, std::size_t tet_count,
                       std::uint32_t body, std::uint16_t material, const std::vector<Material>& materials,
                       double penalty_factor, const NodeStore& nodes) {
  // Per boundary node (in order of first appearance): the smallest step of its elements.
  std::unordered_map<std::uint32_t, std::size_t> slot;
  std::vector<std::uint32_t> boundary;
  std::vector<double> step;
  for (std::size_t f = first_facet; f < first_facet + facet_count; ++f)
    for (std::size_t k = 0; k < 3; ++k) {
      const auto [it, fresh] = slot.try_emplace(facets.nodes[f][k], boundary.size());
      if (fresh) {
        boundary.push_back(facets.nodes[f][k]);
        step.push_back(std::numeric_limits<double>::infinity());
      }
    }
  for (std::size_t e = first_tet; e < first_tet + tet_count; ++e) {
    const double element_step = tet_element_stable_step(tets, e, materials, nodes);
    for (const std::uint32_t v : tets.nodes[e])
      if (const auto it = slot.find(v); it != slot.end()) step[it->second] = std::min(step[it->second], element_step);
  }
  for (std::size_t k = 0; k < boundary.size(); ++k)
    append_contact_node(contact_nodes, boundary[k], body, material, penalty_factor * 4.0 / (step[k] * step[k]), 0.0);
  sort_by_node_id(contact_nodes, nodes);
}

void add_shell_contact_nodes(ContactNodes& contact_nodes, const ShellElements& shells,
                             const std::vector<Material>& materials, double penalty_factor, const NodeStore& nodes) {
  // Per shell node (in order of first appearance): its elements' smallest
  // step, largest thickness and the first element's material.
  std::unordered_map<std::uint32_t, std::size_t> slot;
  std::vector<std::uint32_t> shell_node;
  std::vector<double> step, thickness;
  std::vector<std::uint16_t> material;
  for (std::size_t e = 0; e < shells.size(); ++e) {
    const double element_step = shell_element_stable_step(shells, e, materials, nodes);
    for (const std::uint32_t v : shells.nodes[e]) {
      const auto [it, fresh] = slot.try_emplace(v, shell_node.size());
      if (fresh) {
        shell_node.push_back(v);
        step.push_back(element_step);
        thickness.push_back(shells.thickness[e]);
        material.push_back(shells.material[e]);
        continue;
      }
      step[it->second] = std::min(step[it->second], element_step);
      thickness[it->second] = std::max(thickness[it->second], shells.thickness[e]);
    }
  }
  for (std::size_t k = 0; k < shell_node.size(); ++k)
    append_contact_node(contact_nodes, shell_node[k], kNoBody, material[k],
                        penalty_factor * 4.0 / (step[k] * step[k]), 0.5 * thickness[k]);
  sort_by_node_id(contact_nodes, nodes);
}

double contact_penalty_eigenvalue(const ContactNodes& c) {
  double lambda = 0.0;
  for (const double l : c.penalty_eigenvalue) lambda = std::max(lambda, l);
  return lambda;
}

double default_node_contact_skin(const Model& model) {
  if (model.contact_nodes.empty()) return 0.0;
  double shortest = std::numeric_limits<double>::infinity();
  const auto& x = model.nodes.position;
  for (std::size_t f = 0; f < model.facets.size(); ++f) {
    if (model.facets.body[f] == kNoBody) continue;
    const auto& c = model.facets.nodes[f];
    for (int k = 0; k < 3; ++k) shortest = std::min(shortest, (x[c[k]] - x[c[(k + 1) % 3]]).norm());
  }
  return std::isfinite(shortest) ? 0.1 * shortest : 0.0;
}

}  // namespace gfem
