#pragma once
// Renumbering the sphere storage (a spatial sort, a domain's share of the
// spheres) while every sphere and node keeps its global id
// (docs/architecture.md, "Ids and keys"). Pair keys are made of ids, so the
// contact history and the order of every sum survive it unchanged.
#include <cstdint>
#include <span>
#include <vector>

#include "solver/contact/contact_state.hpp"
#include "solver/model.hpp"

namespace gfem {

// Puts the sphere at position order[k] at position k, for every k: its
// radius, material and id, and its node's state, setup data and id. The
// node data moves between the spheres' own node slots (spheres[k].node keeps
// its value), so wall and shell nodes, facets and shells keep their indices;
// point loads on sphere nodes follow their node. Throws
// std::invalid_argument unless order is a permutation of the positions.
void permute_spheres(Model& model, std::span<const std::uint32_t> order);

// The same renumbering of a contact state built for the model (`model` is
// the model after permute_spheres): the pairs' sphere indices are remapped,
// the lists keep their order (their keys are unchanged), the per-sphere
// data and the gather maps are remade, and the next step rebuilds the lists,
// carrying the history by key.
void permute_spheres(ContactState& contacts, const Model& model, std::span<const std::uint32_t> order);

// The order (as permute_spheres takes it) that puts the spheres with the
// given ids at positions 0, 1, ...; empty unless `ids` holds every sphere's
// id exactly once.
std::vector<std::uint32_t> order_of_ids(const SphereElements& spheres, std::span<const GlobalId> ids);

}  // namespace gfem
