#include "tasks/node_output.hpp"

#include <fmt/format.h>

#include "solver/structure/structural_dofs.hpp"
#include "tasks/atomic_file.hpp"

namespace gfem {

namespace {

Vec3 segment(const Eigen::VectorXd& full, std::size_t node, int first) {
  return full.segment<3>(kNodeDofs * static_cast<Eigen::Index>(node) + first);
}

}  // namespace

NodeResults static_node_results(const Model& model, const StaticSolution& solution) {
  const std::size_t n = model.nodes.size();
  NodeResults r;
  r.reference = model.nodes.position;
  r.displacement.resize(n);
  r.rotation.emplace(n);
  r.reaction_force.resize(n);
  r.reaction_moment.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    r.displacement[v] = segment(solution.displacement, v, 0);
    (*r.rotation)[v] = segment(solution.displacement, v, 3);
    r.reaction_force[v] = segment(solution.reaction, v, 0);
    r.reaction_moment[v] = segment(solution.reaction, v, 3);
  }
  return r;
}

NodeResults dynamic_node_results(const Model& model, const std::vector<Vec3>& positions,
                                 const std::vector<Vec3>& reference_positions) {
  const std::size_t n = model.nodes.size();
  const StructuralDofs dofs = structural_dofs(model);
  NodeResults r;
  r.reference = reference_positions;
  r.displacement.resize(n);
  r.reaction_force.assign(n, Vec3::Zero());
  r.reaction_moment.assign(n, Vec3::Zero());
  for (std::size_t v = 0; v < n; ++v) {
    r.displacement[v] = positions[v] - reference_positions[v];
    const Vec3 held_force = -(model.nodes.force[v] + model.nodes.mass[v] * model.gravity);
    const Vec3 held_torque = -model.nodes.torque[v];
    for (int k = 0; k < 3; ++k) {
      const std::size_t d = kNodeDofs * v + static_cast<std::size_t>(k);
      if (dofs.carried[d] && dofs.unknown_of[d] < 0) r.reaction_force[v][k] = held_force[k];
      if (dofs.carried[d + 3] && dofs.unknown_of[d + 3] < 0) r.reaction_moment[v][k] = held_torque[k];
    }
  }
  return r;
}

void write_node_table(const std::filesystem::path& dir, const Model& model, const NodeResults& r) {
  const StructuralDofs dofs = structural_dofs(model);
  bool any = false;
  for (const std::uint8_t c : dofs.carried) any = any || c;
  if (!any) return;
  write_file_atomically(dir / kNodeTableName, [&](std::FILE* f) {
    fmt::print(f, "id,x,y,z,ux,uy,uz,rx,ry,rz,fx,fy,fz,mx,my,mz\n");
    for (std::size_t v = 0; v < model.nodes.size(); ++v) {
      if (!dofs.carried[kNodeDofs * v]) continue;
      const Vec3 &x = r.reference[v], &u = r.displacement[v], &fr = r.reaction_force[v], &mr = r.reaction_moment[v];
      fmt::print(f, "{},{},{},{},{},{},{},", model.nodes.id[v], x.x(), x.y(), x.z(), u.x(), u.y(), u.z());
      if (r.rotation) fmt::print(f, "{},{},{},", (*r.rotation)[v].x(), (*r.rotation)[v].y(), (*r.rotation)[v].z());
      else fmt::print(f, ",,,");
      fmt::print(f, "{},{},{},{},{},{}\n", fr.x(), fr.y(), fr.z(), mr.x(), mr.y(), mr.z());
    }
  });
}

}  // namespace gfem
