#pragma once
// nodes.csv: one row per finite-element node (every node an element of any
// kind has), in node order: id (global), x, y, z (m, the node's reference
// position: at t = 0, or the static analysis's undeformed one), ux, uy, uz
// (m), rx, ry, rz (rad; only a static analysis's linear rotations, empty in
// a dynamic run, which integrates rotations as velocities only), then the
// reaction of its supports fx, fy, fz (N), mx, my, mz (N m): the force the
// supports put on the structure on each fixed DOF an element carries, 0 on
// the others.
#include <filesystem>
#include <optional>
#include <vector>

#include "solver/model.hpp"
#include "solver/structure/static_solve.hpp"

namespace gfem {

struct NodeResults {
  std::vector<Vec3> reference;     // m, per node
  std::vector<Vec3> displacement;  // m, per node
  std::optional<std::vector<Vec3>> rotation;  // rad, per node; none in a dynamic run
  std::vector<Vec3> reaction_force, reaction_moment;  // N, N m, per node
};

inline constexpr const char* kNodeTableName = "nodes.csv";

// From a static solution on the model's present (undeformed) positions.
NodeResults static_node_results(const Model& model, const StaticSolution& solution);

// At the end of a dynamic run: displacement x - X of the synchronised
// positions x from the reference positions X, reactions -(F + m g) and -T on the supported DOFs, F and T the
// nodes' summed forces and torques of the last step (the supports hold them).
NodeResults dynamic_node_results(const Model& model, const std::vector<Vec3>& positions,
                                 const std::vector<Vec3>& reference_positions);

// Writes DIR/nodes.csv atomically (tasks/atomic_file.hpp); none without elements.
void write_node_table(const std::filesystem::path& dir, const Model& model, const NodeResults& results);

}  // namespace gfem
