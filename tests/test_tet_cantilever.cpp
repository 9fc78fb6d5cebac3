// A cantilever of constant-strain tetrahedra under a tip load against
// Timoshenko's deflection, approached from below as the mesh is refined.
// The linear formulation's internal force is exactly K u, so the static
// solution K u = P comes from conjugate gradients with the real kernel as
// the matrix-vector product.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "support/tet.hpp"

namespace {

// Steel with nu = 0: a clamped face then constrains no Poisson contraction,
// as the beam theory assumes. L = 1 m, square section b = L / 8.
const gfem::Material kSteelNoPoisson{"steel", 2.0e11, 0.0, 7800.0};
constexpr double kLength = 1.0;          // m
constexpr double kDepth = kLength / 8;   // m
constexpr double kTipLoad = 1.0e5;       // N, along z

// Timoshenko: P L^3 / (3 E I) + P L / (kappa G A), kappa = 5/6 (rectangle).
double timoshenko_tip_deflection() {
  const double e = kSteelNoPoisson.young, g = e / (2.0 * (1.0 + kSteelNoPoisson.poisson));
  const double area = kDepth * kDepth, inertia = kDepth * kDepth * kDepth * kDepth / 12.0;
  return kTipLoad * std::pow(kLength, 3) / (3.0 * e * inertia) + kTipLoad * kLength / (5.0 / 6.0 * g * area);
}

struct Cantilever {
  gfem::test::TetMesh mesh;
  std::vector<gfem::Vec3> reference;
  std::vector<Eigen::Index> free;  // DOFs 3 v + d not on the clamped face x = 0
  Eigen::VectorXd load;            // N, over all DOFs
};

// `cells` along the length, cells / 8 across: cubes. The tip face's uniform
// shear traction as a quarter of each square's share on its corners.
Cantilever cantilever(std::size_t cells) {
  const std::size_t across = cells / 8;
  const double h = kLength / double(cells);
  Cantilever c{gfem::test::box_mesh(cells, across, across, gfem::Vec3::Constant(h), kSteelNoPoisson,
                                    gfem::TetFormulation::linear),
               {}, {}, {}};
  gfem::test::TetMesh& m = c.mesh;
  c.reference = m.nodes.position;
  for (std::size_t v = 0; v < m.nodes.size(); ++v)
    if (m.nodes.position[v].x() < 1e-12) m.nodes.fixed[v] = gfem::kAllDofsFixed;
  c.free = gfem::test::free_dofs(m.nodes);
  c.load = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(m.nodes.size()));
  const double square_share = kTipLoad / double(across * across) / 4.0;
  for (std::size_t j = 0; j < across; ++j)
    for (std::size_t k = 0; k < across; ++k)
      for (std::size_t dj = 0; dj < 2; ++dj)
        for (std::size_t dk = 0; dk < 2; ++dk) c.load[3 * m.node(cells, j + dj, k + dk) + 2] += square_share;
  return c;
}

// K u over the free DOFs, by the kernel: nodes at X + u, f = -(gathered corner loads).
Eigen::VectorXd kernel_product(Cantilever& c, const Eigen::VectorXd& u_free, gfem::TetCornerLoads& loads) {
  gfem::test::TetMesh& m = c.mesh;
  m.nodes.position = c.reference;
  for (std::size_t i = 0; i < c.free.size(); ++i)
    m.nodes.position[static_cast<std::size_t>(c.free[i] / 3)][c.free[i] % 3] += u_free[static_cast<Eigen::Index>(i)];
  REQUIRE(gfem::tet_internal_forces(m.tets, m.materials, m.nodes, 1e-6, 0, m.tets.size(), loads).failed() == 0);
  gfem::test::gather(m.tets, loads, m.nodes);
  Eigen::VectorXd f(static_cast<Eigen::Index>(c.free.size()));
  for (std::size_t i = 0; i < c.free.size(); ++i)
    f[static_cast<Eigen::Index>(i)] = -m.nodes.force[static_cast<std::size_t>(c.free[i] / 3)][c.free[i] % 3];
  return f;
}

// Conjugate gradients on K_ff u = P_f, preconditioned by diag K (from the
// element stiffnesses of support/tet.hpp), to a relative residual of 1e-10.
struct Solution {
  Eigen::VectorXd u;
  int iterations = 0;
  double residual = 0.0;  // |P - K u| / |P|
};
Solution solve(Cantilever& c) {
  const gfem::test::TetMesh& m = c.mesh;
  const auto n = static_cast<Eigen::Index>(c.free.size());
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(3 * static_cast<Eigen::Index>(m.nodes.size()));
  for (std::size_t e = 0; e < m.tets.size(); ++e) {
    const Eigen::Matrix<double, 12, 12> ke = gfem::test::element_stiffness(m.tets.reference[e].position, m.materials[0]);
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) diagonal[3 * m.tets.nodes[e][a] + d] += ke(3 * a + d, 3 * a + d);
  }
  Eigen::VectorXd p_free(n), inverse_diagonal(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    p_free[i] = c.load[c.free[static_cast<std::size_t>(i)]];
    inverse_diagonal[i] = 1.0 / diagonal[c.free[static_cast<std::size_t>(i)]];
  }
  gfem::TetCornerLoads loads;
  loads.resize(m.tets.size(), false);
  Solution s;
  s.u.setZero(n);
  Eigen::VectorXd r = 1.0 * p_free;  // (a plain copy trips a false -Wstringop-overflow in GCC 12)
  Eigen::VectorXd z = inverse_diagonal.cwiseProduct(r);
  Eigen::VectorXd d = 1.0 * z;
  double rz = r.dot(z);
  while (s.iterations < 20000 && (s.residual = r.norm() / p_free.norm()) > 1e-10) {
    const Eigen::VectorXd kd = kernel_product(c, d, loads);
    const double step = rz / d.dot(kd);
    s.u += step * d;
    r -= step * kd;
    z = inverse_diagonal.cwiseProduct(r);
    const double next = r.dot(z);
    d = z + (next / rz) * d;
    rz = next;
    ++s.iterations;
  }
  return s;
}

// The tip face's mean u_z (m).
double tip_deflection(const Cantilever& c, const Solution& s) {
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < c.free.size(); ++i) {
    const auto v = static_cast<std::size_t>(c.free[i] / 3);
    if (c.free[i] % 3 == 2 && c.reference[v].x() > kLength - 1e-12) {
      sum += s.u[static_cast<Eigen::Index>(i)];
      ++count;
    }
  }
  return sum / count;
}

}  // namespace

TEST_CASE("tet cantilever: the tip deflection approaches P L^3/(3EI) + PL/(kGA) from below", "[tet]") {
  const double expected = timoshenko_tip_deflection();
  std::vector<double> deflection;
  for (const std::size_t cells : {8u, 16u, 32u}) {
    Cantilever c = cantilever(cells);
    const Solution s = solve(c);
    INFO(cells << " cells: " << s.iterations << " iterations, residual " << s.residual);
    REQUIRE(s.residual <= 1e-10);
    deflection.push_back(tip_deflection(c, s));
  }
  INFO("tip deflection / closed form: " << deflection[0] / expected << ", " << deflection[1] / expected << ", "
                                        << deflection[2] / expected << " (closed form " << expected << " m)");
  CHECK(deflection[0] < deflection[1]);
  CHECK(deflection[1] < deflection[2]);
  CHECK(deflection[2] < expected);
  // Measured 0.245, 0.550, 0.825 of the closed form: constant-strain
  // tetrahedra lock in bending, four cells through the depth are still far
  // from converged. Displacements converge as h^2, so the error should at
  // least halve from 16 to 32 cells (measured: 0.39 of it), and the finest
  // mesh is held to 0.80 of the closed form (measured 0.8245).
  CHECK(expected - deflection[2] < 0.5 * (expected - deflection[1]));
  CHECK(deflection[2] > 0.80 * expected);
}
