#include "solver/contact/contact_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "solver/elements/tet/tet_kernel.hpp"
#include "solver/model.hpp"

namespace gfem {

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
  for (std::size_t k = 0; k < boundary.size(); ++k) {
    contact_nodes.node.push_back(boundary[k]);
    contact_nodes.body.push_back(body);
    contact_nodes.material.push_back(material);
    contact_nodes.penalty_eigenvalue.push_back(penalty_factor * 4.0 / (step[k] * step[k]));
  }
  // Keep the whole set sorted by node id (a permutation of all entries).
  std::vector<std::size_t> order(contact_nodes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return nodes.id[contact_nodes.node[a]] < nodes.id[contact_nodes.node[b]];
  });
  ContactNodes sorted;
  for (const std::size_t k : order) {
    sorted.node.push_back(contact_nodes.node[k]);
    sorted.body.push_back(contact_nodes.body[k]);
    sorted.material.push_back(contact_nodes.material[k]);
    sorted.penalty_eigenvalue.push_back(contact_nodes.penalty_eigenvalue[k]);
  }
  contact_nodes = std::move(sorted);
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
