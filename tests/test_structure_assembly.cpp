// The static and modal analyses' stiffness: each kind's element matrix
// against an independent formation and the explicit kernel, and the
// assembled matrix of shells and tetrahedra sharing nodes against rigid
// motion; which DOFs are unknowns.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>

#include "solver/elements/shell_kind.hpp"
#include "solver/elements/tet/tet_kind.hpp"
#include "solver/elements/tet/tet_stiffness.hpp"
#include "solver/model.hpp"
#include "solver/structure/stiffness_assembly.hpp"
#include "solver/structure/structural_dofs.hpp"
#include "support/tet.hpp"

namespace {

const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};

std::array<gfem::Vec3, 4> distorted_corners() {
  const gfem::Mat3 turn = Eigen::AngleAxisd(0.7, gfem::Vec3(0.3, -0.5, 0.8).normalized()).toRotationMatrix();
  const gfem::Vec3 shift(0.4, -1.2, 2.0);
  const gfem::Vec3 shape[4] = {{0.0, 0.0, 0.0}, {1.1, 0.15, -0.1}, {0.2, 0.9, 0.05}, {0.3, 0.25, 0.7}};
  std::array<gfem::Vec3, 4> x;
  for (int a = 0; a < 4; ++a) x[a] = turn * shape[a] + shift;
  return x;
}

// A 2 x 2 x 1 box of tetrahedra (0.1 m cubes) with a 2 x 2 shell plate on
// its top face, on the same nodes: those nodes carry rotations as well.
gfem::Model box_with_plate_on_top() {
  const gfem::test::TetMesh box =
      gfem::test::box_mesh(2, 2, 1, gfem::Vec3(0.1, 0.1, 0.1), kSteel, gfem::TetFormulation::linear);
  gfem::Model model;
  model.materials = {kSteel};
  model.nodes = box.nodes;
  gfem::solid_elements(model) = box.tets;
  auto& shells = gfem::shell_elements(model);
  for (std::size_t j = 0; j < 2; ++j)
    for (std::size_t i = 0; i < 2; ++i)
      shells.add({box.node(i, j, 1), box.node(i + 1, j, 1), box.node(i + 1, j + 1, 1), box.node(i, j + 1, 1)}, 0.01, 0);
  gfem::add_shell_lumped_mass(shells, model.materials, model.nodes);
  return model;
}

}  // namespace

TEST_CASE("tet stiffness: the analysis element is V B^T C B, formed independently", "[structure][tet]") {
  const std::array<gfem::Vec3, 4> x = distorted_corners();
  const Eigen::Matrix<double, 12, 12> k = gfem::tet_stiffness(x, kSteel);
  const Eigen::Matrix<double, 12, 12> reference = gfem::test::element_stiffness(x, kSteel);
  const double difference = (k - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
  INFO("max |K - V B^T C B| / max |V B^T C B| = " << difference);
  CHECK(difference < 1e-13);
  CHECK((k - k.transpose()).cwiseAbs().maxCoeff() < 1e-13 * k.cwiseAbs().maxCoeff());
}

TEST_CASE("tet stiffness: K u is the linear kernel's internal force for the same u", "[structure][tet]") {
  gfem::test::TetMesh m;
  m.materials = {kSteel};
  const std::array<gfem::Vec3, 4> x = distorted_corners();
  for (const gfem::Vec3& p : x) m.nodes.add(p, 0.0, 0.0);
  m.tets.add({0, 1, 2, 3}, 0, gfem::TetFormulation::linear, m.nodes);
  const int seed = GENERATE(1, 2, 3);
  CAPTURE(seed);
  Eigen::Matrix<double, 12, 1> u = 1e-4 * Eigen::Matrix<double, 12, 1>::Random();
  for (int s = 0; s < seed; ++s) u = 1e-4 * Eigen::Matrix<double, 12, 1>::Random();
  for (int a = 0; a < 4; ++a) m.nodes.position[a] += u.segment<3>(3 * a);
  gfem::TetCornerLoads loads;
  loads.resize(1, false);
  REQUIRE(gfem::tet_internal_forces(m.tets, m.materials, m.nodes, 1e-6, 0, 1, loads).failed() == 0);
  Eigen::Matrix<double, 12, 1> internal;
  for (int a = 0; a < 4; ++a) internal.segment<3>(3 * a) = -loads.force[0][a];
  const Eigen::Matrix<double, 12, 1> ku = gfem::tet_stiffness(x, kSteel) * u;
  const double difference = (internal - ku).cwiseAbs().maxCoeff() / ku.cwiseAbs().maxCoeff();
  INFO("max |f - K u| / max |K u| = " << difference);
  CHECK(difference < 1e-10);
}

TEST_CASE("assembled stiffness: rigid motions of shells and tetrahedra on shared nodes do no work",
          "[structure]") {
  const gfem::Model model = box_with_plate_on_top();
  const Eigen::SparseMatrix<double> k = gfem::assemble_stiffness(model);
  const gfem::StructuralDofs dofs = gfem::structural_dofs(model);
  const gfem::Vec3 centre(0.1, 0.1, 0.05);
  const int mode = GENERATE(range(0, 6));
  CAPTURE(mode);
  // Translation along an axis, or a small rotation theta about it:
  // u = theta x (x - c), and theta itself on the nodes that carry rotations.
  Eigen::VectorXd r = Eigen::VectorXd::Zero(k.rows());
  const gfem::Vec3 axis = gfem::Vec3::Unit(mode % 3);
  for (std::size_t v = 0; v < model.nodes.size(); ++v) {
    const gfem::Vec3 u = mode < 3 ? axis : gfem::Vec3(axis.cross(model.nodes.position[v] - centre));
    r.segment<3>(6 * static_cast<Eigen::Index>(v)) = u;
    if (mode >= 3 && dofs.carried[6 * v + 3]) r.segment<3>(6 * static_cast<Eigen::Index>(v) + 3) = axis;
  }
  const Eigen::VectorXd kr = k * r;
  // Scale: what one DOF's unit displacement loads, times the motion's size.
  const double scale = k.diagonal().cwiseAbs().maxCoeff() * r.cwiseAbs().maxCoeff();
  INFO("max |K r| / (max K_ii max |r|) = " << kr.cwiseAbs().maxCoeff() / scale);
  CHECK(kr.cwiseAbs().maxCoeff() < 1e-9 * scale);
}

TEST_CASE("assembled stiffness: a kind's elements add their own matrices on their nodes' DOFs", "[structure]") {
  const gfem::Model model = box_with_plate_on_top();
  const Eigen::MatrixXd k(gfem::assemble_stiffness(model));
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(k.rows(), k.cols());
  const auto& tets = gfem::solid_elements(model);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    const Eigen::Matrix<double, 12, 12> ke = gfem::tet_stiffness(tets.reference[e].position, kSteel);
    for (int a = 0; a < 12; ++a)
      for (int b = 0; b < 12; ++b) sum(6 * tets.nodes[e][a / 3] + a % 3, 6 * tets.nodes[e][b / 3] + b % 3) += ke(a, b);
  }
  const auto& shells = gfem::shell_elements(model);
  for (std::size_t e = 0; e < shells.size(); ++e) {
    const Eigen::Matrix<double, 24, 24> ke = gfem::ShellKind::stiffness(shells, e, model.materials, model.nodes);
    for (int a = 0; a < 24; ++a)
      for (int b = 0; b < 24; ++b) sum(6 * shells.nodes[e][a / 6] + a % 6, 6 * shells.nodes[e][b / 6] + b % 6) += ke(a, b);
  }
  CHECK((k - sum).cwiseAbs().maxCoeff() < 1e-12 * sum.cwiseAbs().maxCoeff());
}

TEST_CASE("structural DOFs: tetrahedron nodes have three unknowns, shell nodes six, supports none",
          "[structure]") {
  gfem::Model model = box_with_plate_on_top();
  const gfem::test::TetMesh layout =
      gfem::test::box_mesh(2, 2, 1, gfem::Vec3(0.1, 0.1, 0.1), kSteel, gfem::TetFormulation::linear);
  const std::uint32_t bottom = layout.node(0, 0, 0), top = layout.node(1, 1, 1), supported = layout.node(2, 0, 0);
  model.nodes.fixed[supported] = 0x05;  // x and z
  const gfem::StructuralDofs dofs = gfem::structural_dofs(model);
  auto unknowns_at = [&](std::uint32_t node) {
    int n = 0;
    for (int k = 0; k < 6; ++k) n += dofs.unknown_of[6 * node + k] >= 0;
    return n;
  };
  CHECK(unknowns_at(bottom) == 3);
  CHECK(unknowns_at(top) == 6);
  CHECK(unknowns_at(supported) == 1);
  CHECK(dofs.unknown_of[6 * supported + 1] >= 0);
  const std::size_t nodes = model.nodes.size(), top_nodes = 9;
  CHECK(dofs.count() == static_cast<int>(3 * nodes + 3 * top_nodes - 2));
  for (int u = 0; u < dofs.count(); ++u) REQUIRE(dofs.unknown_of[static_cast<std::size_t>(dofs.full_of[u])] == u);
  const Eigen::VectorXd mass = gfem::lumped_mass(model, dofs);
  CHECK(mass[dofs.unknown_of[6 * top + 3]] == model.nodes.rotary_inertia[top]);
  CHECK(mass[dofs.unknown_of[6 * bottom]] == model.nodes.mass[bottom]);
}
