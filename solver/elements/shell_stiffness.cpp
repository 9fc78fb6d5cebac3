// Assembly of the linear shell stiffness and the static solve.
#include "solver/elements/shell_stiffness.hpp"

#include <Eigen/SparseCholesky>
#include <stdexcept>
#include <string>

#include "solver/elements/shell_quad.hpp"

namespace gfem {

namespace {

// The regulariser of the corner drilling modes, local frame: k_drill N m per
// rad on each corner's theta_z(i) - omega, omega = (dv/dx - du/dy)/2 at the
// centre (shell_stiffness.hpp).
void add_drilling_regulariser(const ShellGeometry& g, double k_drill, Eigen::Matrix<double, 24, 24>& k) {
  for (int i = 0; i < 4; ++i) {
    Eigen::Matrix<double, 1, 24> row = Eigen::Matrix<double, 1, 24>::Zero();
    row(6 * i + 5) = 1.0;
    for (int j = 0; j < 4; ++j) {
      row(6 * j + 1) -= 0.5 * g.b1[j];
      row(6 * j) += 0.5 * g.b2[j];
    }
    k += k_drill * row.transpose() * row;
  }
}

// Local DOFs = T global DOFs, T block diagonal of the rotation.
Eigen::Matrix<double, 24, 24> local_from_global(const ShellGeometry& g) {
  Eigen::Matrix<double, 24, 24> transform = Eigen::Matrix<double, 24, 24>::Zero();
  for (int b = 0; b < 8; ++b) transform.block<3, 3>(3 * b, 3 * b) = g.rotation;
  return transform;
}

}  // namespace

Eigen::Matrix<double, 24, 24> shell_element_stiffness(const ShellElements& shells, std::size_t element,
                                                      const std::vector<Material>& materials, const NodeStore& nodes,
                                                      double drilling_fraction) {
  using Matrix24 = Eigen::Matrix<double, 24, 24>;
  const auto& n = shells.nodes[element];
  const ShellGeometry g = shell_geometry(
      {nodes.position[n[0]], nodes.position[n[1]], nodes.position[n[2]], nodes.position[n[3]]});
  if (g.inverted)
    throw std::invalid_argument("shell_stiffness: element " + std::to_string(element) + " (nodes " +
                                std::to_string(n[0]) + ", " + std::to_string(n[1]) + ", " +
                                std::to_string(n[2]) + ", " + std::to_string(n[3]) +
                                ") is degenerate or not convex counter-clockwise about its normal");
  const Material& material = materials[shells.material[element]];
  const double t = shells.thickness[element];
  const ShellOperator op = shell_operator(g, t, material);
  Matrix24 k = op.strain.transpose() * op.weight.asDiagonal() * op.material * op.strain;

  add_drilling_regulariser(g, drilling_fraction * material.shear_modulus() * t * g.area, k);
  const Matrix24 transform = local_from_global(g);
  return transform.transpose() * k * transform;
}

Eigen::Matrix<double, 24, 24> shell_drilling_regulariser(const ShellElements& shells, std::size_t element,
                                                         const std::vector<Material>& materials,
                                                         const NodeStore& nodes, double drilling_fraction) {
  const auto& n = shells.nodes[element];
  const ShellGeometry g = shell_geometry(
      {nodes.position[n[0]], nodes.position[n[1]], nodes.position[n[2]], nodes.position[n[3]]});
  Eigen::Matrix<double, 24, 24> k = Eigen::Matrix<double, 24, 24>::Zero();
  if (g.inverted) return k;  // shell_element_stiffness names the element
  const double k_drill =
      drilling_fraction * materials[shells.material[element]].shear_modulus() * shells.thickness[element] * g.area;
  add_drilling_regulariser(g, k_drill, k);
  const Eigen::Matrix<double, 24, 24> transform = local_from_global(g);
  return transform.transpose() * k * transform;
}

Eigen::SparseMatrix<double> shell_stiffness(const ShellElements& shells, const std::vector<Material>& materials,
                                            const NodeStore& nodes, double drilling_fraction) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(shells.size() * 24 * 24);
  for (std::size_t e = 0; e < shells.size(); ++e) {
    const auto& n = shells.nodes[e];
    const Eigen::Matrix<double, 24, 24> global = shell_element_stiffness(shells, e, materials, nodes, drilling_fraction);
    for (int a = 0; a < 24; ++a)
      for (int b = 0; b < 24; ++b)
        entries.emplace_back(6 * static_cast<int>(n[a / 6]) + a % 6, 6 * static_cast<int>(n[b / 6]) + b % 6,
                             global(a, b));
  }
  const int dofs = 6 * static_cast<int>(nodes.size());
  Eigen::SparseMatrix<double> stiffness(dofs, dofs);
  stiffness.setFromTriplets(entries.begin(), entries.end());
  return stiffness;
}

Eigen::VectorXd shell_static_solve(const Eigen::SparseMatrix<double>& stiffness, const NodeStore& nodes,
                                   const Eigen::VectorXd& load) {
  const int dofs = static_cast<int>(stiffness.rows());
  if (dofs != 6 * static_cast<int>(nodes.size()) || load.size() != dofs)
    throw std::invalid_argument("shell_static_solve: K is " + std::to_string(dofs) + " DOFs, load " +
                                std::to_string(load.size()) + ", nodes " + std::to_string(nodes.size()) +
                                " (expected 6 per node)");
  // Free DOFs keep their order; fixed ones are eliminated (u = 0).
  std::vector<int> reduced(dofs, -1);
  int free_count = 0;
  for (int d = 0; d < dofs; ++d)
    if (!(nodes.fixed[d / 6] & (1u << (d % 6)))) reduced[d] = free_count++;
  std::vector<Eigen::Triplet<double>> entries;
  for (int col = 0; col < stiffness.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(stiffness, col); it; ++it)
      if (reduced[it.row()] >= 0 && reduced[it.col()] >= 0)
        entries.emplace_back(reduced[it.row()], reduced[it.col()], it.value());
  Eigen::SparseMatrix<double> k(free_count, free_count);
  k.setFromTriplets(entries.begin(), entries.end());
  Eigen::VectorXd f(free_count);
  for (int d = 0; d < dofs; ++d)
    if (reduced[d] >= 0) f[reduced[d]] = load[d];

  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(k);
  if (solver.info() != Eigen::Success)
    throw std::runtime_error("shell_static_solve: LDLT factorisation of " + std::to_string(free_count) +
                             " free DOFs failed (singular stiffness: a mechanism or missing supports)");
  const Eigen::VectorXd pivots = solver.vectorD();
  const double largest = pivots.cwiseAbs().maxCoeff();
  for (int i = 0; i < free_count; ++i)
    if (!(pivots[i] > 1e-14 * largest))
      throw std::runtime_error("shell_static_solve: pivot " + std::to_string(i) + " of " +
                               std::to_string(free_count) + " is " + std::to_string(pivots[i]) +
                               " (largest " + std::to_string(largest) +
                               "): the supports leave a mechanism");
  const Eigen::VectorXd u_free = solver.solve(f);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dofs);
  for (int d = 0; d < dofs; ++d)
    if (reduced[d] >= 0) u[d] = u_free[reduced[d]];
  return u;
}

}  // namespace gfem
