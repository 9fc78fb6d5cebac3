#pragma once
// Node-to-surface contacts between deformable bodies (docs/solids.md,
// "Contact between bodies"): the candidates of each contact node (facets of
// other bodies and planes within the skin, solver/detection/node_detection),
// the history each keeps, the kernel that picks at most one contact per node
// and target body and applies the penalty law, and the gather of its forces.
#include <array>
#include <cstdint>
#include <vector>

#include "solver/contact/contact_forces.hpp"
#include "solver/contact/pair_list.hpp"
#include "solver/model.hpp"

namespace gfem {

// A target that is a plane: kPlaneTarget | plane index (facets are below it).
inline constexpr std::uint32_t kPlaneTarget = 0x80000000u;
inline bool is_plane_target(std::uint32_t target) { return (target & kPlaneTarget) != 0; }

struct NodeContactList {
  // first: contact-node rank (Model::contact_nodes), second: target (facet
  // index, or kPlaneTarget | plane), key: (node id, target). record.force
  // acts on the node; a facet's corners take -weight[k] * record.force each.
  // engaged: 1 where the slot was the node's contact at the last contact
  // stage (after a rebuild: where its carried history is not empty).
  PairList pairs;
  std::vector<std::array<double, 4>> weight;
  // 1 where the slot's target is a solid's face that the node was behind,
  // deeper than the skin, at the last rebuild: kept so that a node sinking
  // through a face is still seen (a failure past half its longest edge), but
  // never taken as a node that starts behind the face (thin bodies put the
  // nodes above them behind their far faces).
  std::vector<std::uint8_t> deep;
  // Per contact node + 1: rank k has the slots [start[k], start[k + 1]).
  std::vector<std::size_t> node_start;

  std::size_t size() const { return pairs.size(); }
  void resize(std::size_t n) {
    pairs.resize(n);
    weight.resize(n);
    deep.resize(n);
  }
};

// The history each slot's key had in `previous`, or none (and engaged where
// there is one); clear records and weights.
void carry_node_contact_history(const NodeContactList& previous, NodeContactList& fresh);

// Contacts of the contact nodes of ranks [begin, end): each node reads and
// writes only its own slots.
ContactTally compute_node_contacts(const Model& model, NodeContactList& list, double dt_s, std::size_t begin,
                                   std::size_t end);

// CSR map from each node to the slots acting on it: entry = slot * 8 + role,
// role 0 for the contact node, 1 + k for the target facet's corner k.
struct NodeContactIncidence {
  std::vector<std::uint32_t> start;  // per node, + 1 sentinel
  std::vector<std::uint32_t> entry;
};
void build_node_contact_incidence(NodeContactIncidence& incidence, const NodeContactList& list, const Model& model);

// Adds the touching slots' forces on nodes [begin, end), in slot order, to
// their contact_force and force (after gather_contact_forces wrote them).
void add_node_contact_forces(NodeStore& nodes, const NodeContactIncidence& incidence, const NodeContactList& list,
                             std::size_t begin, std::size_t end);

}  // namespace gfem
