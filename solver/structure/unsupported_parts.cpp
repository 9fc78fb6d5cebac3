// Which connected sets of finite elements have no support: a union-find over
// the element nodes (exact and cheap, so it runs before any factorisation).
#include <numeric>

#include "solver/elements/element_kinds.hpp"
#include "solver/structure/static_solve.hpp"

namespace gfem {

namespace {

struct NodeSets {
  std::vector<std::uint32_t> parent;
  explicit NodeSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t root(std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = root(a);
    b = root(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the root is the set's lowest node
  }
};

}  // namespace

std::vector<UnsupportedPart> unsupported_parts(const Model& model) {
  const std::size_t nodes = model.nodes.size();
  const StructuralDofs dofs = structural_dofs(model);
  NodeSets sets(nodes);
  std::vector<std::uint8_t> in_element(nodes, 0);
  for_each_element_kind([&]<class Kind>() {
    const auto& arrays = model.elements.of<Kind>();
    for (std::size_t e = 0; e < arrays.size(); ++e) {
      const auto& corner = arrays.nodes[e];
      for (const std::uint32_t v : corner) {
        in_element[v] = 1;
        sets.join(corner[0], v);
      }
    }
  });
  // A set is supported when one of its nodes has a fixed DOF that an element carries.
  std::vector<std::uint8_t> supported(nodes, 0);
  for (std::size_t d = 0; d < kNodeDofs * nodes; ++d)
    if (dofs.carried[d] && dofs.unknown_of[d] < 0) supported[sets.root(static_cast<std::uint32_t>(d / kNodeDofs))] = 1;
  std::vector<std::uint32_t> count(nodes, 0);
  for (std::uint32_t v = 0; v < nodes; ++v)
    if (in_element[v]) ++count[sets.root(v)];
  std::vector<UnsupportedPart> parts;
  for (std::uint32_t v = 0; v < nodes; ++v)
    if (in_element[v] && sets.root(v) == v && !supported[v]) parts.push_back({v, count[v]});
  return parts;
}

}  // namespace gfem
