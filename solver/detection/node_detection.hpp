#pragma once
// Node-to-surface candidates (docs/solids.md, "Contact between bodies"): for
// every contact node (Model::contact_nodes, in node-id order), the facets of
// other bodies and the planes within the Verlet skin. Facets are binned into
// a grid of their own over the contact nodes, grown by the skin, so that a
// node finds every facet it may touch in its own cell. Part of the detection
// rebuild (solver/detection/rebuild.hpp): the same skin test, the same
// two-pass count and fill into each node's own slots, history by key.
#include "solver/contact/contact_state.hpp"
#include "solver/core/range_loop.hpp"
#include "solver/model.hpp"

namespace gfem {

// Rebuilds c.node_contacts (keys (node id, target) ascending), carries the
// history by key from the old list and builds c.node_incidence.
void rebuild_node_contact_list(ContactState& c, const Model& model, const RangeLoop& over_nodes);

}  // namespace gfem
