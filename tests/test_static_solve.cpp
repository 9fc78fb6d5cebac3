// The linear static analysis K u = F (solver/structure/static_solve.hpp):
// the tetrahedra's patch test and cantilever against closed forms, the
// supports' reactions against the load, and the models that have no unique
// answer refused with the DOFs or the part named.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/elements/tet/tet_kind.hpp"
#include "solver/elements/tet/tet_stress.hpp"
#include "solver/model.hpp"
#include "solver/structure/static_solve.hpp"
#include "support/tet.hpp"

namespace {

using gfem::Vec3;
using Catch::Matchers::Contains;

const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};
constexpr gfem::DofMask kX = 1, kY = 2, kZ = 4;

gfem::Model model_of(const gfem::test::TetMesh& mesh) {
  gfem::Model model;
  model.materials = mesh.materials;
  model.nodes = mesh.nodes;
  gfem::solid_elements(model) = mesh.tets;
  return model;
}

// A box of tetrahedra fixed on its x = 0 face: a cantilever along x.
gfem::Model cantilever(std::size_t nx, std::size_t n_section, double length, double depth) {
  const gfem::test::TetMesh mesh = gfem::test::box_mesh(
      nx, n_section, n_section, Vec3(length / double(nx), depth / double(n_section), depth / double(n_section)), kSteel,
      gfem::TetFormulation::linear);
  gfem::Model model = model_of(mesh);
  for (std::size_t v = 0; v < model.nodes.size(); ++v)
    if (model.nodes.position[v].x() == 0.0) model.nodes.fixed[v] = gfem::kAllDofsFixed;
  return model;
}

// The rigid motions held by 3-2-1 supports at three corners of the cube [0, s]^3.
void hold_rigid_motion(gfem::Model& model, double side) {
  for (std::size_t v = 0; v < model.nodes.size(); ++v) {
    const Vec3& x = model.nodes.position[v];
    if (x.isZero()) model.nodes.fixed[v] = kX | kY | kZ;
    if (x.isApprox(Vec3(side, 0.0, 0.0))) model.nodes.fixed[v] = kY | kZ;
    if (x.isApprox(Vec3(0.0, side, 0.0))) model.nodes.fixed[v] = kZ;
  }
}

}  // namespace

TEST_CASE("static patch test: a distorted tetrahedral cube under the tractions of a constant stress has that "
          "stress in every element",
          "[static][tet]") {
  constexpr std::size_t n = 3;
  constexpr double side = 0.3, h = side / n;  // m
  // Interior nodes moved by up to 0.3 h, each its own way; the boundary stays plane.
  const auto distort = [&](const Vec3& x) {
    const bool interior = (x.array() > 1e-9).all() && (x.array() < side - 1e-9).all();
    if (!interior) return x;
    return Vec3(x + 0.3 * h * Vec3(std::sin(37.0 * x.y() + 11.0 * x.z()), std::cos(23.0 * x.x() - 7.0 * x.z()),
                                   std::sin(19.0 * x.x() + 29.0 * x.y())));
  };
  gfem::Model model = model_of(gfem::test::box_mesh(n, n, n, Vec3(h, h, h), kSteel, gfem::TetFormulation::linear, distort));
  hold_rigid_motion(model, side);
  // The consistent nodal forces of the boundary tractions sigma n of a constant
  // stress are f_a = sum_e V_e sigma grad N_a (interior sums vanish).
  const gfem::TetStress sigma{3.0e6, -1.0e6, 0.5e6, 0.4e6, -0.7e6, 1.1e6};  // Pa: xx yy zz yz zx xy
  const gfem::Mat3 s = gfem::tensor_of(sigma);
  std::vector<Vec3> force(model.nodes.size(), Vec3::Zero());
  const auto& tets = gfem::solid_elements(model);
  for (std::size_t e = 0; e < tets.size(); ++e) {
    std::array<Vec3, 4> x;
    for (int a = 0; a < 4; ++a) x[a] = model.nodes.position[tets.nodes[e][a]];
    const gfem::TetShape shape = gfem::tet_shape(x);
    for (int a = 0; a < 4; ++a) force[tets.nodes[e][a]] += shape.volume * (s * shape.gradient[a]);
  }
  for (std::uint32_t v = 0; v < model.nodes.size(); ++v) model.point_loads.push_back({v, force[v], Vec3::Zero()});

  const gfem::StaticSolution solution = gfem::solve_static(model, gfem::SparseSolver::cholmod);
  gfem::set_linear_states(model, solution.displacement);
  double worst = 0.0;
  for (std::size_t e = 0; e < tets.size(); ++e)
    for (std::size_t k = 0; k < 6; ++k) worst = std::max(worst, std::abs(tets.state[e].stress[k] - sigma[k]) / 3.0e6);
  CAPTURE(worst, solution.relative_residual);
  CHECK(worst < 1e-8);
  // A self-equilibrated load: the 3-2-1 supports take nothing.
  CHECK(solution.reaction.cwiseAbs().maxCoeff() < 1e-8 * 3.0e6 * h * h);
}

TEST_CASE("static cantilever of tetrahedra: the tip deflection approaches P L^3/(3EI) + P L/(kappa G A) from below "
          "as the mesh is refined",
          "[static][tet]") {
  constexpr double length = 1.0, depth = 0.1, tip_load = 1000.0;  // m, m, N
  const double inertia = std::pow(depth, 4) / 12.0, area = depth * depth;
  const double nu = kSteel.poisson, shear = kSteel.young / (2.0 * (1.0 + nu));
  const double kappa = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);  // Timoshenko's for a rectangle
  const double expected = tip_load * std::pow(length, 3) / (3.0 * kSteel.young * inertia) +
                          tip_load * length / (kappa * shear * area);
  double previous_error = 1.0;
  for (const std::size_t refinement : {1u, 2u, 4u}) {
    gfem::Model model = cantilever(10 * refinement, refinement, length, depth);
    std::vector<std::uint32_t> tip;
    for (std::uint32_t v = 0; v < model.nodes.size(); ++v)
      if (std::abs(model.nodes.position[v].x() - length) < 1e-12) tip.push_back(v);
    for (const std::uint32_t v : tip)
      model.point_loads.push_back({v, Vec3(0.0, 0.0, -tip_load / double(tip.size())), Vec3::Zero()});
    const gfem::StaticSolution solution = gfem::solve_static(model, gfem::SparseSolver::cholmod);
    double deflection = 0.0;
    for (const std::uint32_t v : tip) deflection -= solution.displacement[6 * v + 2] / double(tip.size());
    const double error = (expected - deflection) / expected;
    CAPTURE(refinement, deflection, expected, error, previous_error);
    CHECK(deflection < expected);
    // Linear tetrahedra lock in bending, so the meshes are far from the
    // asymptotic h^2: measured 0.78, 0.50, 0.21; each halving of h must take
    // off at least 30 % of the error.
    if (refinement > 1) CHECK(error < 0.7 * previous_error);
    previous_error = error;
  }
  CHECK(previous_error < 0.25);
}

TEST_CASE("static reactions: the supports of a cantilever under its own weight carry its whole weight",
          "[static][tet]") {
  gfem::Model model = cantilever(10, 1, 1.0, 0.1);
  model.gravity = Vec3(0.0, 0.0, -9.81);
  const gfem::StaticSolution solution = gfem::solve_static(model, gfem::SparseSolver::simplicial_ldlt);
  const double weight = kSteel.density * 1.0 * 0.1 * 0.1 * 9.81;  // N, rho V g
  Vec3 reaction = Vec3::Zero();
  for (std::size_t v = 0; v < model.nodes.size(); ++v) reaction += solution.reaction.segment<3>(6 * v);
  CAPTURE(reaction.transpose(), weight);
  CHECK(reaction.z() == Approx(weight).epsilon(1e-10));
  CHECK(std::abs(reaction.x()) + std::abs(reaction.y()) < 1e-9 * weight);
}

TEST_CASE("static solvers: CHOLMOD and SimplicialLDLT give the same answer", "[static][tet]") {
  gfem::Model model = cantilever(10, 2, 1.0, 0.1);
  model.gravity = Vec3(0.0, -9.81, -9.81);
  const gfem::StaticSolution a = gfem::solve_static(model, gfem::SparseSolver::cholmod);
  const gfem::StaticSolution b = gfem::solve_static(model, gfem::SparseSolver::simplicial_ldlt);
  CHECK((a.displacement - b.displacement).norm() < 1e-9 * a.displacement.norm());
}

TEST_CASE("static solve refuses a mechanism, naming its free DOFs", "[static][tet]") {
  const auto solver = GENERATE(gfem::SparseSolver::cholmod, gfem::SparseSolver::simplicial_ldlt);
  CAPTURE(gfem::solver_name(solver));
  // One corner held in translation: the cube may still turn about it.
  gfem::Model model = model_of(gfem::test::box_mesh(2, 2, 2, Vec3(0.1, 0.1, 0.1), kSteel, gfem::TetFormulation::linear));
  model.nodes.fixed[0] = kX | kY | kZ;
  model.gravity = Vec3(0.0, 0.0, -9.81);
  REQUIRE_THROWS_AS(gfem::solve_static(model, solver), gfem::StaticModelError);
  REQUIRE_THROWS_WITH(gfem::solve_static(model, solver), Contains("mechanism") && Contains("translation") &&
                                                             Contains("(global id"));
}

TEST_CASE("static solve refuses a part with no support, naming it", "[static][tet]") {
  gfem::Model model = cantilever(4, 1, 0.4, 0.1);
  // A second box beside the first, on its own nodes, with no support.
  const gfem::test::TetMesh loose = gfem::test::box_mesh(1, 1, 1, Vec3(0.1, 0.1, 0.1), kSteel, gfem::TetFormulation::linear,
                                                         [](const Vec3& x) { return Vec3(x + Vec3(0.0, 1.0, 0.0)); });
  const auto first = static_cast<std::uint32_t>(model.nodes.size());
  for (std::size_t v = 0; v < loose.nodes.size(); ++v) model.nodes.add(loose.nodes.position[v], loose.nodes.mass[v], 0.0);
  auto& tets = gfem::solid_elements(model);
  for (std::size_t e = 0; e < loose.tets.size(); ++e) {
    std::array<std::uint32_t, 4> corner = loose.tets.nodes[e];
    for (auto& c : corner) c += first;
    tets.add(corner, 0, gfem::TetFormulation::linear, model.nodes);
  }
  const auto parts = gfem::unsupported_parts(model);
  REQUIRE(parts.size() == 1);
  CHECK(parts[0].first_node == first);
  CHECK(parts[0].node_count == 8);
  REQUIRE_THROWS_WITH(gfem::solve_static(model), Contains("no support") && Contains("8 nodes"));
}
