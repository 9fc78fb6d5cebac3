#include "solver/structure/nonlinear_static.hpp"

#include <fmt/format.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <chrono>
#include <cmath>

#include "solver/elements/shell_kind.hpp"
#include "solver/elements/tet/tet_kernel.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "solver/elements/tet/tet_stiffness.hpp"
#include "solver/elements/tet/tet_tangent.hpp"
#include "solver/structure/stiffness_assembly.hpp"

namespace gfem {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// A residual this many times the load is a divergence, not a slow approach:
// no later iteration is worth its factorisation.
constexpr double kDivergedResidual = 1e6;

Eigen::VectorXd restrict_to(const Eigen::VectorXd& full, const StructuralDofs& dofs) {
  Eigen::VectorXd out(dofs.count());
  for (int u = 0; u < dofs.count(); ++u) out[u] = full[dofs.full_of[static_cast<std::size_t>(u)]];
  return out;
}

Eigen::VectorXd expand(const Eigen::VectorXd& unknowns, const StructuralDofs& dofs, Eigen::Index full_size) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(full_size);
  for (int u = 0; u < dofs.count(); ++u) out[dofs.full_of[static_cast<std::size_t>(u)]] = unknowns[u];
  return out;
}

std::array<Vec3, 4> displaced_corners(const Model& model, const std::array<std::uint32_t, 4>& n,
                                      const Eigen::VectorXd& displacement) {
  std::array<Vec3, 4> x;
  for (int a = 0; a < 4; ++a)
    x[a] = model.nodes.position[n[a]] + displacement.segment<3>(kNodeDofs * static_cast<Eigen::Index>(n[a]));
  return x;
}

// dR/du over the unknowns at the displacement: each almansi element's
// consistent tangent on its displaced corners, each linear one's K.
Eigen::SparseMatrix<double> assemble_tangent(const Model& model, const StructuralDofs& dofs,
                                             const Eigen::VectorXd& displacement) {
  const TetElements& tets = solid_elements(model);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(144 * tets.size());
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const Material& material = model.materials[tets.material[e]];
    const Eigen::Matrix<double, 12, 12> k =
        tets.formulation[e] == TetFormulation::linear
            ? tet_stiffness(tets.reference[e].position, material)
            : tet_almansi_tangent(tets.reference[e], displaced_corners(model, tets.nodes[e], displacement), lame(material));
    add_unknowns_entries(k, tets.nodes[e], 3, dofs, entries);
  }
  Eigen::SparseMatrix<double> out(dofs.count(), dofs.count());
  out.setFromTriplets(entries.begin(), entries.end());
  return out;
}

std::string default_element_name(std::size_t e) { return fmt::format("tetrahedron {}", e); }

// What the Newton iterations carry from step to step.
struct NewtonState {
  const Model& model;
  const StructuralDofs& dofs;
  const Eigen::VectorXd& load;  // F over the unknowns
  const NonlinearStaticSettings& settings;
  const NewtonObserver& observe;
  const ElementNamer& name_element;
  TetElements tets;                // the kernel's working copy (its stresses change)
  Eigen::VectorXd displacement;    // full DOFs
  Eigen::VectorXd internal;        // R(u), full DOFs
  std::vector<NewtonIterate> history;
  double reached = 0.0;            // the last converged load factor
};

[[noreturn]] void fail(const NewtonState& s, const NewtonIterate& at, const std::string& why) {
  throw NonlinearStaticFailure(
      fmt::format("{} at load factor {:g} (step {} of {}, iteration {}); the load factor reached is {:g}", why,
                  at.load_factor, at.step, s.settings.load_steps, at.iteration, s.reached),
      s.reached);
}

// R(u) of the state's displacement into s.internal; fails on an element
// the kernel skipped (inverted or not finite).
void evaluate_internal_force(NewtonState& s, const NewtonIterate& at) {
  ElementTally tally;
  s.internal = tet_internal_force(s.model, s.tets, s.displacement, tally);
  if (tally.failed() == 0) return;
  const FailureRecord& r = tally.first_failure;
  const std::string name = s.name_element ? s.name_element(r.index) : default_element_name(r.index);
  if (r.kind == FailureKind::element_inverted)
    fail(s, at, fmt::format("{} inverted (volume {:.3g} m3, centre [{:.4g}, {:.4g}, {:.4g}] m; {} elements in all)",
                            name, r.value, r.position.x(), r.position.y(), r.position.z(), tally.inverted));
  fail(s, at, fmt::format("the internal force of {} is not finite", name));
}

// Newton iterations of one load step; returns when converged.
void solve_step(NewtonState& s, int step) {
  const double load_factor = static_cast<double>(step) / static_cast<double>(s.settings.load_steps);
  const double load_norm = s.load.norm();
  for (int iteration = 0;; ++iteration) {
    NewtonIterate at{step, load_factor, iteration, 0.0};
    evaluate_internal_force(s, at);
    const Eigen::VectorXd residual = restrict_to(s.internal, s.dofs) - load_factor * s.load;
    at.relative_residual = load_norm > 0.0 ? residual.norm() / load_norm : residual.norm();
    s.history.push_back(at);
    if (s.observe) s.observe(at);
    if (at.relative_residual <= s.settings.tolerance) break;
    if (!std::isfinite(at.relative_residual) || at.relative_residual > kDivergedResidual)
      fail(s, at, fmt::format("Newton diverged (|R - lambda F| / |F| = {:.3g})", at.relative_residual));
    if (iteration == s.settings.max_iterations)
      fail(s, at, fmt::format("Newton did not converge in {} iterations (|R - lambda F| / |F| = {:.3g}, tolerance {:g})",
                              s.settings.max_iterations, at.relative_residual, s.settings.tolerance));
    // The tangent is not symmetric (tet_tangent.hpp): LU, not Cholesky.
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(assemble_tangent(s.model, s.dofs, s.displacement));
    if (lu.info() != Eigen::Success) fail(s, at, "the tangent stiffness is singular (a buckling or limit point)");
    s.displacement -= expand(lu.solve(residual), s.dofs, s.displacement.size());
  }
  s.reached = load_factor;
}

}  // namespace

std::string nonlinear_static_refusal(const Model& model) {
  if (shell_elements(model).size() > 0)
    return "shell elements have no internal force as a function of the displacement (the Belytschko-Lin-Tsay "
           "element is a rate form, path-dependent)";
  const TetElements& tets = solid_elements(model);
  for (std::size_t e = 0; e < tets.size(); ++e)
    if (tets.formulation[e] == TetFormulation::updated_lagrangian)
      return fmt::format("{} is of formulation updated_lagrangian, a rate form whose stress depends on the path, not "
                         "on the displacement alone",
                         default_element_name(e));
  return "";
}

Eigen::VectorXd tet_internal_force(const Model& model, TetElements& tets, const Eigen::VectorXd& displacement,
                                   ElementTally& tally) {
  NodeStore nodes = model.nodes;
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    nodes.position[v] += displacement.segment<3>(kNodeDofs * static_cast<Eigen::Index>(v));
    nodes.velocity[v].setZero();  // a static state: no viscous stress
  }
  TetCornerLoads loads;
  loads.resize(tets.size(), false);
  tally = tet_internal_forces(tets, model.materials, nodes, 0.0, 0, tets.size(), loads);
  Eigen::VectorXd out = Eigen::VectorXd::Zero(displacement.size());
  for (std::size_t e = 0; e < tets.size(); ++e)
    for (int a = 0; a < 4; ++a)
      out.segment<3>(kNodeDofs * static_cast<Eigen::Index>(tets.nodes[e][a])) -= loads.force[e][a];
  return out;
}

NonlinearStaticSolution solve_nonlinear_static(const Model& model, const NonlinearStaticSettings& settings,
                                               const PartNamer& name_part, const NewtonObserver& observe,
                                               const ElementNamer& name_element) {
  if (const std::string why = nonlinear_static_refusal(model); !why.empty())
    throw StaticModelError("geometry = \"nonlinear\" needs an internal force R(u): " + why);
  const auto start = Clock::now();
  // The linear analysis's checks on the initial tangent (it is K at u = 0):
  // unsupported parts, mechanisms, degenerate elements; and its load F.
  const StaticSolution linear = solve_static(model, default_sparse_solver(), name_part);
  const StructuralDofs dofs = structural_dofs(model);
  const Eigen::VectorXd load = restrict_to(linear.load, dofs);
  NewtonState s{model, dofs, load, settings, observe, name_element, solid_elements(model),
                Eigen::VectorXd::Zero(linear.load.size()), {}, {}, 0.0};
  for (int step = 1; step <= settings.load_steps; ++step) solve_step(s, step);

  NonlinearStaticSolution out;
  out.unknowns = dofs.count();
  out.solver = linear.solver;  // of the initial checks; the iterations factor with SparseLU
  out.load = linear.load;
  out.displacement = s.displacement;
  out.history = std::move(s.history);
  out.load_factor = s.reached;
  out.relative_residual = out.history.back().relative_residual;
  out.reaction = s.internal - out.load;
  for (Eigen::Index d = 0; d < out.reaction.size(); ++d)
    if (!dofs.carried[static_cast<std::size_t>(d)] || dofs.unknown_of[static_cast<std::size_t>(d)] >= 0)
      out.reaction[d] = 0.0;
  out.solve_s = seconds_since(start);
  return out;
}

void set_nonlinear_states(Model& model, const Eigen::VectorXd& displacement) {
  ElementTally ignored;  // the solution's elements were all sound when it converged
  tet_internal_force(model, solid_elements(model), displacement, ignored);
}

}  // namespace gfem
