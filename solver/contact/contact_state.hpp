#pragma once
// Contact detection state carried from step to step: the cell grid, the two
// Verlet pair lists with their history, and the node maps for the gather.
#include <cstdint>
#include <vector>

#include "solver/detection/cell_grid.hpp"
#include "solver/contact/facet_contacts.hpp"
#include "solver/contact/node_contacts.hpp"
#include "solver/detection/facet_detection.hpp"
#include "solver/gather/node_incidence.hpp"
#include "solver/detection/pair_detection.hpp"
#include "solver/contact/pair_list.hpp"

namespace gfem {

struct ContactState {
  double skin = 0.0;  // m, extra range of the Verlet lists
  SizeClasses sizes;  // set once and at a renumbering (solver/renumbering.hpp): radii do not change
  // Sphere positions by ascending id (spheres_by_id): detection lays the
  // lists out in this order, so they are sorted by key. Set with `sizes`.
  std::vector<std::uint32_t> sphere_by_id;
  CellGrid grid;
  PairList sphere_pairs;
  PairList plane_pairs;
  PairList previous_pairs;  // scratch for the history merge
  NodeIncidence sphere_incidence;
  NodeIncidence plane_incidence;
  FacetBins facet_bins;
  FacetContactList facet_contacts;
  FacetContactList previous_facet_contacts;  // scratch for the history merge
  FacetIncidence facet_incidence;
  // Node-to-surface contacts of the deformable bodies (Model::contact_nodes;
  // solver/detection/node_detection.hpp): a grid over the contact nodes with
  // the facets binned in it, the list, its scratch twin and its gather map.
  CellGrid node_grid;
  FacetBins node_facet_bins;
  NodeContactList node_contacts;
  NodeContactList previous_node_contacts;  // scratch for the history merge
  NodeContactIncidence node_incidence;
  // Per node (spheres' and walls' alike): the lists hold while no node has
  // moved more than half the skin since they were built.
  std::vector<Vec3> position_at_build;
  // The planes as they were placed at the last build: a moving plane that
  // came more than half the skin towards a sphere or contact node since
  // rebuilds the lists too (solver/wall_motion.hpp).
  std::vector<Plane> planes_at_build;
  bool rebuild_due = true;
  std::uint64_t rebuild_count = 0;

  // Scratch of the two-pass detection.
  std::vector<std::uint32_t> counts;
  std::vector<std::size_t> offsets;
};

}  // namespace gfem
