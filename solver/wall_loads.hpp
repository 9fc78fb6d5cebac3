#pragma once
// The loads on the walls over time ([output] wall_loads, docs/scenarios.md
// "Output"): per plane and per mesh the total contact force on it and its
// moment about a point, and per mesh the sum of its supports' reactions.
// Read from the force records and gathered node forces of the step just
// taken, at its synchronised positions; summed serially in list and node
// order, so the same bits on any thread count.
#include <cstdint>
#include <string>
#include <vector>

#include "solver/contact/pair_list.hpp"
#include "solver/model.hpp"

namespace gfem {

struct WallLoadPlan {
  // m, per plane of the model (all measured: their columns) the point its
  // moment is taken about.
  std::vector<Vec3> plane_points;
  // The meshes by their node ranges (a [[shell_mesh]] or [[solid_mesh]],
  // rigid or not), each with the point of its moment (m).
  struct Mesh {
    std::string name;
    std::uint32_t first_node = 0, node_count = 0;
    Vec3 point = Vec3::Zero();
  };
  std::vector<Mesh> meshes;
};

struct WallLoad {
  Vec3 force = Vec3::Zero();   // N, the contacts' total force on the wall
  Vec3 moment = Vec3::Zero();  // N m, their moment about the wall's point of the WallLoadPlan
};

struct WallLoads {
  std::vector<WallLoad> planes;  // per plane of the model (WallLoadPlan::planes)
  std::vector<WallLoad> meshes;  // per WallLoadPlan::meshes
  std::vector<Vec3> reactions;   // N, per mesh the sum of its nodes' support_reaction
};

// What the support holds a node with (N): on each fixed translation, minus
// the loads on it of the step (internal, contact, applied: NodeStore::force)
// and its weight, which the support balances while the node stays put; 0 on
// a free one.
Vec3 support_reaction(const Model& model, std::uint32_t node);

// A plane's load is the opposite of what its contacts (sphere-plane pairs,
// contact nodes against it) put on the other body, at that body's node x:
// -F and -((x - point) x F + torque_first), which holds for any point since
// the pair's forces balance. A mesh's is the sum over its nodes of the
// gathered contact force and its moment (x - point) x f: the contacts'
// forces reach the corners in shares whose moment is the contact point's,
// without the couples a shell's contacts put on its nodes (the half
// thickness's offset; a rolling resistance's torque on a facet).
WallLoads measure_wall_loads(const Model& model, const std::vector<Vec3>& position, const PairList& plane_pairs,
                             const PairList& node_pairs, const WallLoadPlan& plan);

}  // namespace gfem
