#include "solver/structure/static_solve.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "solver/elements/element_kinds.hpp"
#include "solver/structure/sparse_factor.hpp"
#include "solver/structure/stiffness_assembly.hpp"

namespace gfem {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A pivot below this fraction of its DOF's diagonal entry of K is round-off
// of zero: the DOF has (almost) no stiffness left once the DOFs before it
// are eliminated, a mechanism. Scale-free: translations and rotations are
// judged each against itself.
constexpr double kPivotRatio = 1e-10;
constexpr std::size_t kNamedDofs = 6;  // at most this many DOFs in a message

template <class Kind>
void add_pressure_loads(const Model& model, Eigen::VectorXd& load) {
  const auto& arrays = model.elements.of<Kind>();
  if (arrays.size() == 0) return;
  CornerLoads<Kind::corners> corner_loads;
  corner_loads.resize(arrays.size(), Kind::rotational);
  for (auto& element : corner_loads.force) element.fill(Vec3::Zero());
  Kind::pressure_loads(arrays, model.nodes, 0, arrays.size(), corner_loads);
  for (std::size_t e = 0; e < arrays.size(); ++e)
    for (std::size_t a = 0; a < Kind::corners; ++a)
      load.segment<3>(kNodeDofs * static_cast<Eigen::Index>(arrays.nodes[e][a])) += corner_loads.force[e][a];
}

Eigen::VectorXd restrict_to(const Eigen::VectorXd& full, const StructuralDofs& dofs) {
  Eigen::VectorXd out(dofs.count());
  for (int u = 0; u < dofs.count(); ++u) out[u] = full[dofs.full_of[static_cast<std::size_t>(u)]];
  return out;
}

[[noreturn]] void refuse_mechanism(const Model& model, const StructuralDofs& dofs, const Eigen::VectorXd& pivots,
                                   const Eigen::SparseMatrix<double>& k) {
  std::vector<int> weak;
  for (int u = 0; u < dofs.count(); ++u)
    if (!(pivots[u] > kPivotRatio * k.coeff(u, u))) weak.push_back(u);
  std::string named;
  for (std::size_t i = 0; i < std::min(weak.size(), kNamedDofs); ++i)
    named += fmt::format("\n  {}", describe_dof(model, dofs.full_of[static_cast<std::size_t>(weak[i])]));
  if (weak.size() > kNamedDofs) named += fmt::format("\n  and {} more", weak.size() - kNamedDofs);
  throw StaticModelError(fmt::format(
      "the supports leave a mechanism: {} of the {} free DOFs have no stiffness of their own once the others are "
      "held (pivot at most {:g} of the DOF's diagonal stiffness); support or connect them:{}",
      weak.size(), dofs.count(), kPivotRatio, named));
}

}  // namespace

const char* solver_name(SparseSolver solver) {
  switch (solver) {
    case SparseSolver::cholmod: return "CHOLMOD supernodal Cholesky (SuiteSparse)";
    case SparseSolver::simplicial_ldlt: return "Eigen SimplicialLDLT";
  }
  return "";
}

SparseSolver default_sparse_solver() { return SparseSolver::cholmod; }

Eigen::VectorXd static_load(const Model& model) {
  const StructuralDofs dofs = structural_dofs(model);
  Eigen::VectorXd load = Eigen::VectorXd::Zero(kNodeDofs * static_cast<Eigen::Index>(model.nodes.size()));
  for (const Model::PointLoad& p : model.point_loads) {
    load.segment<3>(kNodeDofs * p.node) += p.force;
    load.segment<3>(kNodeDofs * p.node + 3) += p.moment;
  }
  for (std::size_t v = 0; v < model.nodes.size(); ++v)
    if (dofs.carried[kNodeDofs * v]) load.segment<3>(kNodeDofs * static_cast<Eigen::Index>(v)) += model.nodes.mass[v] * model.gravity;
  for_each_element_kind([&]<class Kind>() { add_pressure_loads<Kind>(model, load); });
  // Loads on DOFs no element carries (a rigid wall's node) move nothing here.
  for (Eigen::Index d = 0; d < load.size(); ++d)
    if (!dofs.carried[static_cast<std::size_t>(d)]) load[d] = 0.0;
  return load;
}

StaticSolution solve_static(const Model& model, SparseSolver solver, const PartNamer& name_part) {
  const StructuralDofs dofs = structural_dofs(model);
  if (const auto parts = unsupported_parts(model); !parts.empty()) {
    std::string named;
    for (const UnsupportedPart& p : parts)
      named += "\n  " + (name_part ? name_part(p)
                                    : fmt::format("the elements connected to node {} ({} nodes)", p.first_node,
                                                  p.node_count));
    throw StaticModelError(fmt::format("{} of the structure {} no support and would move as a rigid body; give "
                                       "each a [[shell_mesh.support]] or [[solid_mesh.support]], or connect it to a supported part:{}",
                                       parts.size() == 1 ? "a part" : fmt::format("{} parts", parts.size()),
                                       parts.size() == 1 ? "has" : "have", named));
  }
  if (dofs.count() == 0) throw StaticModelError("every DOF of the elements is supported: nothing to solve");
  StaticSolution out;
  out.solver = solver;
  out.unknowns = dofs.count();
  auto start = Clock::now();
  const Eigen::SparseMatrix<double> k = assemble_unknowns_stiffness(model, dofs);
  out.load = static_load(model);
  const Eigen::VectorXd f = restrict_to(out.load, dofs);
  out.assemble_s = seconds_since(start);

  start = Clock::now();
  const std::unique_ptr<SparseFactor> factor = make_sparse_factor(solver);
  const bool factored = factor->factor(k);
  const Eigen::VectorXd pivots = factor->pivots();
  out.factor_s = seconds_since(start);
  if (!factored && solver == SparseSolver::cholmod) {
    // LL^T stops at the first pivot that is not positive and leaves the rest
    // unknown; LDL^T goes on to the end, so it names every weak DOF.
    const std::unique_ptr<SparseFactor> diagnosis = make_sparse_factor(SparseSolver::simplicial_ldlt);
    diagnosis->factor(k);
    refuse_mechanism(model, dofs, diagnosis->pivots(), k);
  }
  for (int u = 0; u < dofs.count(); ++u)
    if (!factored || !(pivots[u] > kPivotRatio * k.coeff(u, u))) refuse_mechanism(model, dofs, pivots, k);

  start = Clock::now();
  const Eigen::VectorXd u = factor->solve(f);
  out.solve_s = seconds_since(start);
  const double load_norm = f.norm();
  out.relative_residual = load_norm > 0.0 ? (k * u - f).norm() / load_norm : u.norm();
  if (!(out.relative_residual <= kStaticResidualLimit))
    throw std::runtime_error(fmt::format("the static solve left a relative residual |K u - F| / |F| = {:.3g}, above "
                                         "{:g}: the stiffness is too badly conditioned to trust the answer",
                                         out.relative_residual, kStaticResidualLimit));
  out.displacement = Eigen::VectorXd::Zero(out.load.size());
  for (int i = 0; i < dofs.count(); ++i) out.displacement[dofs.full_of[static_cast<std::size_t>(i)]] = u[i];
  out.reaction = stiffness_times(model, out.displacement) - out.load;
  for (Eigen::Index d = 0; d < out.reaction.size(); ++d)
    if (!dofs.carried[static_cast<std::size_t>(d)] || dofs.unknown_of[static_cast<std::size_t>(d)] >= 0)
      out.reaction[d] = 0.0;
  return out;
}

void set_linear_states(Model& model, const Eigen::VectorXd& displacement) {
  for_each_element_kind([&]<class Kind>() {
    auto& arrays = model.elements.of<Kind>();
    constexpr int per_corner = Kind::rotational ? 6 : 3;
    for (std::size_t e = 0; e < arrays.size(); ++e) {
      ElementDisplacement<Kind::corners, Kind::rotational> u;
      for (std::size_t a = 0; a < Kind::corners; ++a)
        u.template segment<per_corner>(per_corner * static_cast<Eigen::Index>(a)) =
            displacement.segment<per_corner>(kNodeDofs * static_cast<Eigen::Index>(arrays.nodes[e][a]));
      arrays.state[e] = Kind::linear_state(arrays, e, model.materials, model.nodes, u);
    }
  });
}

}  // namespace gfem
