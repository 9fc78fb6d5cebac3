#include "solver/detection/rebuild.hpp"

#include <cstdint>
#include <utility>
#include <vector>

#include "solver/core/csr.hpp"
#include "solver/detection/facet_detection.hpp"
#include "solver/detection/node_detection.hpp"
#include "solver/detection/pair_detection.hpp"
#include "solver/gather/node_incidence.hpp"

namespace gfem {

namespace {

// The two passes: c.counts[k] = count(k) for every sphere, the offsets, then
// fill(k, c.offsets[k]) writes the slots of the sphere of rank k in id order
// (c.sphere_by_id[k]), so that the lists come out sorted by key however the
// spheres are stored (docs/architecture.md, "Ids and keys"). `between` runs after the
// offsets are known and before the fill (swap the lists, size the new one).
template <class Count, class Between, class Fill>
void count_and_fill(ContactState& c, std::size_t n, const RangeLoop& over_spheres, Count&& count,
                    Between&& between, Fill&& fill) {
  c.counts.resize(n);
  over_spheres(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) c.counts[i] = count(static_cast<std::uint32_t>(i));
  });
  counts_to_offsets(c.counts, c.offsets);
  between();
  over_spheres(n, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) fill(static_cast<std::uint32_t>(i), c.offsets[i]);
  });
}

// One sphere-sphere or sphere-plane list, sorted by key; then history carry
// and the gather map.
template <class Count, class Fill>
void rebuild_list(PairList& pairs, PairList& previous, NodeIncidence& incidence, ContactState& c,
                  const Model& model, const RangeLoop& over_spheres, bool second_is_sphere, Count&& count,
                  Fill&& fill) {
  const std::size_t n = model.spheres.size();
  count_and_fill(
      c, n, over_spheres, count,
      [&] {
        std::swap(previous, pairs);
        // The history carry reads only the old list's keys and histories:
        // its records go now, before the new list allocates its own, so
        // that one set of records exists at a time (a third of the memory
        // per particle).
        std::vector<ForceRecord>().swap(previous.record);
        std::vector<std::uint8_t>().swap(previous.engaged);
        pairs.resize(c.offsets[n]);
      },
      [&](std::uint32_t i, std::size_t offset) { fill(i, offset, pairs); });
  carry_history(previous, pairs);
  build_incidence(incidence, pairs, model.spheres, model.nodes.size(), second_is_sphere);
}

void rebuild_facet_list(ContactState& c, const Model& model, const DetectionInput& in,
                        const RangeLoop& over_spheres) {
  bin_facets(c.facet_bins, c.grid, model, c.sizes.grid_radius + c.skin);
  const std::size_t n = model.spheres.size();
  FacetContactList& list = c.facet_contacts;
  count_and_fill(
      c, n, over_spheres, [&](std::uint32_t k) { return count_facet_candidates(in, c.facet_bins, c.sphere_by_id[k]); },
      [&] {
        std::swap(c.previous_facet_contacts, list);
        list.resize(c.offsets[n]);
        list.sphere_start = c.offsets;
      },
      [&](std::uint32_t k, std::size_t offset) {
        fill_facet_candidates(in, c.facet_bins, c.sphere_by_id[k], offset, list.pairs);
      });
  carry_facet_history(c.previous_facet_contacts, list);
  build_facet_incidence(c.facet_incidence, list, model);
}

}  // namespace

void rebuild_contact_lists(ContactState& c, const Model& model, const RangeLoop& over_spheres) {
  const DetectionInput in{model, c.grid, c.skin, c.sizes};
  const auto& by_id = c.sphere_by_id;
  rebuild_list(c.sphere_pairs, c.previous_pairs, c.sphere_incidence, c, model, over_spheres, true,
               [&](std::uint32_t k) { return count_sphere_candidates(in, by_id[k]); },
               [&](std::uint32_t k, std::size_t o, PairList& p) { fill_sphere_candidates(in, by_id[k], o, p); });
  rebuild_list(c.plane_pairs, c.previous_pairs, c.plane_incidence, c, model, over_spheres, false,
               [&](std::uint32_t k) { return count_plane_candidates(in, by_id[k]); },
               [&](std::uint32_t k, std::size_t o, PairList& p) { fill_plane_candidates(in, by_id[k], o, p); });
  if (model.facets.size() > 0) rebuild_facet_list(c, model, in, over_spheres);
  if (!model.contact_nodes.empty()) rebuild_node_contact_list(c, model, over_spheres);
  c.position_at_build = model.nodes.position;
  c.planes_at_build = model.planes;
  c.rebuild_due = false;
  ++c.rebuild_count;
}

}  // namespace gfem
