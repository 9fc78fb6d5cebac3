// The nonlinear static analysis R(u) = lambda F (solver/structure/
// nonlinear_static.hpp) of almansi tetrahedra: the consistent tangent
// against differences of the kernel's force, a bar stretched well into
// large strain against the closed form, the same bar on an oblique axis and
// turned rigidly, a sheared block's homogeneous state, Newton's quadratic
// convergence, the small-load and linear-formulation limits, and through the
// program its history, its refusals and its failures.
#include <catch2/catch.hpp>

#include <cmath>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "solver/elements/tet/tet_kind.hpp"
#include "solver/elements/tet/tet_stiffness.hpp"
#include "solver/elements/tet/tet_tangent.hpp"
#include "solver/model.hpp"
#include "solver/structure/nonlinear_static.hpp"
#include "support/program.hpp"
#include "support/tet.hpp"

namespace {

using gfem::Vec3;
using gfem::Mat3;
using Catch::Matchers::Contains;

// nu = 0: a stretched bar keeps its section, so sigma_xx = E e_xx exactly.
const gfem::Material kRubber{"rubber", 1.0e7, 0.0, 1000.0};
constexpr double kLength = 0.4, kSide = 0.1;  // m
constexpr double kArea = kSide * kSide;       // m2, A0

gfem::Model model_of(const gfem::test::TetMesh& mesh) {
  gfem::Model model;
  model.materials = mesh.materials;
  model.nodes = mesh.nodes;
  gfem::solid_elements(model) = mesh.tets;
  return model;
}

// The stretch of a nu = 0 almansi bar under an end force F: with
// F = diag(lambda, 1, 1), e_xx = (1 - 1/lambda^2) / 2, sigma_xx = E e_xx on
// the unchanged section A0, so F = E A0 (1 - 1/lambda^2) / 2.
double closed_form_stretch(double force_n) { return 1.0 / std::sqrt(1.0 - 2.0 * force_n / (kRubber.young * kArea)); }

// A bar of 4 x 1 x 1 cubes along axis (the rotation q of x), clamped at its
// start, pulled at its end by a dead force F along the axis, distributed as
// the consistent loads of a uniform traction F / A0 on the end face.
struct Bar {
  gfem::Model model;
  Mat3 q;
  std::vector<std::uint32_t> end;  // the nodes of the loaded end
};

Bar bar(double force_n, const Mat3& q = Mat3::Identity(), gfem::TetFormulation how = gfem::TetFormulation::almansi) {
  Bar b{model_of(gfem::test::box_mesh(4, 1, 1, Vec3(kLength / 4, kSide, kSide), kRubber, how,
                                      [&](const Vec3& x) { return Vec3(q * x); })),
        q, {}};
  const Mat3 traction = q * Mat3(Vec3(force_n / kArea, 0.0, 0.0).asDiagonal()) * q.transpose();
  std::vector<Vec3> nodal(b.model.nodes.size(), Vec3::Zero());
  const auto& tets = gfem::solid_elements(b.model);
  for (std::size_t e = 0; e < tets.size(); ++e)
    for (int a = 0; a < 4; ++a)
      nodal[tets.nodes[e][a]] += tets.reference[e].volume * (traction * tets.reference[e].gradient[a]);
  for (std::uint32_t v = 0; v < b.model.nodes.size(); ++v) {
    const double along = (q.transpose() * b.model.nodes.position[v]).x();
    if (std::abs(along) < 1e-12) b.model.nodes.fixed[v] = gfem::kAllDofsFixed;
    if (std::abs(along - kLength) < 1e-12) {
      b.end.push_back(v);
      b.model.point_loads.push_back({v, nodal[v], Vec3::Zero()});
    }
  }
  return b;
}

// The mean stretch of the bar's end along its axis.
double end_stretch(const Bar& b, const gfem::StaticSolution& s) {
  double along = 0.0;
  for (const std::uint32_t v : b.end)
    along += (b.q.transpose() * (b.model.nodes.position[v] + s.displacement.segment<3>(6 * v))).x();
  return along / double(b.end.size()) / kLength;
}

// The largest deviation of any element's stress from sigma (relative to scale).
double stress_deviation(gfem::Model& model, const gfem::StaticSolution& s, const Mat3& sigma, double scale) {
  gfem::set_nonlinear_states(model, s.displacement);
  double worst = 0.0;
  for (const gfem::TetState& state : gfem::solid_elements(model).state)
    worst = std::max(worst, (gfem::tensor_of(state.stress) - sigma).cwiseAbs().maxCoeff() / scale);
  return worst;
}

// One element's internal force R(x) at corners x (the kernel's, through the solver).
Eigen::Matrix<double, 12, 1> element_force(const gfem::Model& model, const std::array<Vec3, 4>& x) {
  gfem::TetElements tets = gfem::solid_elements(model);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(24);
  for (int a = 0; a < 4; ++a) u.segment<3>(6 * a) = x[a] - model.nodes.position[a];
  gfem::ElementTally tally;
  const Eigen::VectorXd full = gfem::tet_internal_force(model, tets, u, tally);
  REQUIRE(tally.failed() == 0);
  Eigen::Matrix<double, 12, 1> out;
  for (int a = 0; a < 4; ++a) out.segment<3>(3 * a) = full.segment<3>(6 * a);
  return out;
}

gfem::Model one_tetrahedron(const gfem::Material& material) {
  gfem::Model model;
  model.materials = {material};
  const std::array<Vec3, 4> x{Vec3(0.0, 0.0, 0.0), Vec3(0.1, 0.01, 0.0), Vec3(0.02, 0.09, 0.01), Vec3(0.01, 0.02, 0.11)};
  for (const Vec3& p : x) model.nodes.add(p, 1.0, 0.0);
  gfem::solid_elements(model).add({0, 1, 2, 3}, 0, gfem::TetFormulation::almansi, model.nodes);
  return model;
}

Mat3 rotation(double angle_rad, const Vec3& axis) { return Eigen::AngleAxisd(angle_rad, axis.normalized()).matrix(); }

// Converged far below the default 1e-8, so that the answer is compared with
// the closed form and not with the tolerance (an error in the stretch of
// about lambda^3 times the residual: the bar softens as 1 / lambda^3).
gfem::NonlinearStaticSettings tight() {
  gfem::NonlinearStaticSettings settings;
  settings.tolerance = 1e-12;
  return settings;
}

}  // namespace

TEST_CASE("almansi tangent: equals central differences of the kernel's force in a large stretch, shear and turn",
          "[static][tet]") {
  const gfem::Material material{"m", 1.0e7, GENERATE(0.0, 0.3, 0.45), 1000.0};
  CAPTURE(material.poisson);
  const gfem::Model model = one_tetrahedron(material);
  const auto& reference = gfem::solid_elements(model).reference[0];
  // x = Q (I + H) X + c: a stretch of 1.8, shears of 0.3 and a turn of 1 rad.
  Mat3 stretch;
  stretch << 1.8, 0.3, 0.0, 0.1, 0.9, 0.2, 0.0, -0.3, 1.2;
  const Mat3 deformation = rotation(1.0, Vec3(1.0, 2.0, 3.0)) * stretch;
  std::array<Vec3, 4> x;
  for (int a = 0; a < 4; ++a) x[a] = deformation * reference.position[a] + Vec3(0.3, -0.2, 0.1);
  const Eigen::Matrix<double, 12, 12> k = gfem::tet_almansi_tangent(reference, x, gfem::lame(material));
  // Central differences: error h^2 f''' / 6, h = 1e-5 of the element's size.
  const double h = 1e-6;  // m
  Eigen::Matrix<double, 12, 12> differences;
  for (int j = 0; j < 12; ++j) {
    std::array<Vec3, 4> plus = x, minus = x;
    plus[j / 3][j % 3] += h;
    minus[j / 3][j % 3] -= h;
    differences.col(j) = (element_force(model, plus) - element_force(model, minus)) / (2.0 * h);
  }
  const double error = (k - differences).norm() / k.norm();
  const double asymmetry = (k - k.transpose()).norm() / k.norm();
  CAPTURE(error, asymmetry);
  CHECK(error < 1e-7);  // measured ~1e-10: the h^2 term and round-off of R / h
  // Cauchy-elastic, not hyperelastic: the tangent is not symmetric away from x = X.
  CHECK(asymmetry > 1e-3);
}

TEST_CASE("almansi tangent: at the reference it is the small-displacement stiffness, turned rigidly it is "
          "Q K Q^T, and a rigid turn leaves no force",
          "[static][tet]") {
  const gfem::Material material{"m", 1.0e7, 0.3, 1000.0};
  const gfem::Model model = one_tetrahedron(material);
  const auto& reference = gfem::solid_elements(model).reference[0];
  const Eigen::Matrix<double, 12, 12> k0 = gfem::tet_stiffness(reference.position, material);
  CHECK((gfem::tet_almansi_tangent(reference, reference.position, gfem::lame(material)) - k0).norm() < 1e-12 * k0.norm());
  const double angle = GENERATE(0.5, 1.5707963267948966, 3.0);  // rad
  CAPTURE(angle);
  const Mat3 q = rotation(angle, Vec3(-1.0, 0.5, 2.0));
  std::array<Vec3, 4> x;
  for (int a = 0; a < 4; ++a) x[a] = q * reference.position[a] + Vec3(1.0, 2.0, 3.0);
  Eigen::Matrix<double, 12, 12> big_q = Eigen::Matrix<double, 12, 12>::Zero();
  for (int a = 0; a < 4; ++a) big_q.block<3, 3>(3 * a, 3 * a) = q;
  const Eigen::Matrix<double, 12, 12> k = gfem::tet_almansi_tangent(reference, x, gfem::lame(material));
  CHECK((k - big_q * k0 * big_q.transpose()).norm() < 1e-10 * k0.norm());
  // R of a rigid motion, against the force of a 1 % strain (V E 0.01 |grad N|).
  const double strain_force = reference.volume * material.young * 0.01 * reference.gradient[0].norm();
  CHECK(element_force(model, x).norm() < 1e-10 * strain_force);
}

TEST_CASE("nonlinear static bar: an almansi bar with nu = 0 stretches as F = E A0 (1 - 1/lambda^2) / 2, every "
          "element's stress uniform",
          "[static][tet]") {
  const double fraction = GENERATE(0.05, 0.3, 0.45);  // F / (E A0); the bar has no answer beyond 1/2
  const double force = fraction * kRubber.young * kArea;
  Bar b = bar(force);
  const gfem::NonlinearStaticSolution s = gfem::solve_nonlinear_static(b.model, tight());
  const double stretch = end_stretch(b, s), expected = closed_form_stretch(force);
  CAPTURE(fraction, stretch, expected, s.history.size());
  CHECK(s.load_factor == 1.0);
  CHECK(stretch == Approx(expected).epsilon(1e-9));  // lambda = 1.054, 1.58, 3.16
  // sigma_xx = E (1 - 1/lambda^2) / 2 = F / A0 (Cauchy, the section unchanged).
  const double sigma = force / kArea;
  CHECK(stress_deviation(b.model, s, Mat3(Vec3(sigma, 0.0, 0.0).asDiagonal()), sigma) < 1e-9);
}

TEST_CASE("nonlinear static bar: on an oblique axis it stretches the same (objectivity)", "[static][tet]") {
  const double force = 0.4 * kRubber.young * kArea;
  const Mat3 q = rotation(GENERATE(0.7, 2.5), Vec3(1.0, -2.0, 0.5));
  Bar b = bar(force, q);
  const gfem::NonlinearStaticSolution s = gfem::solve_nonlinear_static(b.model, tight());
  const double stretch = end_stretch(b, s);
  CAPTURE(stretch, closed_form_stretch(force));
  CHECK(stretch == Approx(closed_form_stretch(force)).epsilon(1e-9));
  const double sigma = force / kArea;
  const Mat3 expected = q * Mat3(Vec3(sigma, 0.0, 0.0).asDiagonal()) * q.transpose();
  CHECK(stress_deviation(b.model, s, expected, sigma) < 1e-9);
  // The supports take the whole pull.
  Vec3 reaction = Vec3::Zero();
  for (std::size_t v = 0; v < b.model.nodes.size(); ++v) reaction += s.reaction.segment<3>(6 * v);
  CHECK((reaction + force * q.col(0)).norm() < 1e-8 * force);
}

TEST_CASE("nonlinear static: a block sheared and stretched by its dead boundary loads takes the homogeneous state, "
          "turned by its polar rotation, with the closed-form Almansi stress",
          "[static][tet]") {
  // x = F X with F e_x = e_x, F e_z = e_z, F e_y = (gamma, s, 0): the face
  // y = 0 does not move, so clamping it is exact. The loads are the
  // consistent nodal forces of the first Piola stress P = J sigma F^-T on
  // the reference boundary (f_a = sum_e V0 P grad_X N_a, interior sums
  // vanish); sigma = C e, e = 1/2 (I - F^-T F^-1).
  // Turns of 14, 21 and 27 degrees. With more shear than stretch (gamma =
  // 1 with s = 1.3, gamma = 1.5 with s = 1.6) the proportional dead-load
  // path inverts an element on the way: there is no step cutting yet.
  const auto [gamma, s_y] = GENERATE(std::pair{0.5, 1.0}, std::pair{1.0, 1.6}, std::pair{1.5, 2.0});
  Mat3 f = Mat3::Identity();
  f(0, 1) = gamma, f(1, 1) = s_y;
  const gfem::Material material{"m", 1.0e7, 0.3, 1000.0};
  const gfem::Lame c = gfem::lame(material);
  const Mat3 f_inverse = f.inverse();
  const Mat3 e = 0.5 * (Mat3::Identity() - f_inverse.transpose() * f_inverse);
  const Mat3 sigma = c.lambda * e.trace() * Mat3::Identity() + 2.0 * c.mu * e;
  const Mat3 piola = f.determinant() * sigma * f_inverse.transpose();
  // The rotation of F = R U, about z: its angle, for the record.
  const Eigen::JacobiSVD<Mat3> svd(f, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3 r = svd.matrixU() * svd.matrixV().transpose();
  const double turn_deg = std::atan2(r(1, 0), r(0, 0)) * 180.0 / 3.141592653589793;
  CAPTURE(gamma, s_y, turn_deg);

  gfem::Model model = model_of(gfem::test::box_mesh(2, 2, 2, Vec3(0.05, 0.05, 0.05), material, gfem::TetFormulation::almansi));
  std::vector<Vec3> nodal(model.nodes.size(), Vec3::Zero());
  const auto& tets = gfem::solid_elements(model);
  for (std::size_t el = 0; el < tets.size(); ++el)
    for (int a = 0; a < 4; ++a) nodal[tets.nodes[el][a]] += tets.reference[el].volume * (piola * tets.reference[el].gradient[a]);
  for (std::uint32_t v = 0; v < model.nodes.size(); ++v) {
    if (model.nodes.position[v].y() == 0.0) model.nodes.fixed[v] = gfem::kAllDofsFixed;
    else model.point_loads.push_back({v, nodal[v], Vec3::Zero()});
  }
  gfem::NonlinearStaticSettings settings = tight();
  settings.load_steps = 40;
  const gfem::NonlinearStaticSolution solution = gfem::solve_nonlinear_static(model, settings);
  double worst = 0.0;  // m, against x = F X
  for (std::size_t v = 0; v < model.nodes.size(); ++v) {
    const Vec3& x0 = model.nodes.position[v];
    worst = std::max(worst, (x0 + solution.displacement.segment<3>(6 * v) - f * x0).norm());
  }
  CAPTURE(worst, solution.history.size());
  CHECK(worst < 1e-9 * 0.1);
  CHECK(stress_deviation(model, solution, sigma, sigma.cwiseAbs().maxCoeff()) < 1e-8);
}

TEST_CASE("nonlinear static: Newton converges quadratically near the solution", "[static][tet]") {
  Bar b = bar(0.45 * kRubber.young * kArea);
  gfem::NonlinearStaticSettings settings;
  settings.tolerance = 1e-13;
  const gfem::NonlinearStaticSolution s = gfem::solve_nonlinear_static(b.model, settings);
  // Every step of the history: once the residual r_i is below 1e-2, the next
  // is below C r_i^2 (C of order the tangent's change over its inverse).
  int checked = 0;
  for (std::size_t i = 0; i + 1 < s.history.size(); ++i) {
    const gfem::NewtonIterate& now = s.history[i];
    const gfem::NewtonIterate& next = s.history[i + 1];
    if (next.step != now.step || now.relative_residual > 1e-2 || next.relative_residual < 1e-13) continue;
    CAPTURE(now.step, now.iteration, now.relative_residual, next.relative_residual);
    CHECK(next.relative_residual < 50.0 * now.relative_residual * now.relative_residual);
    ++checked;
  }
  CHECK(checked >= 5);
  // No step needs more than a handful of iterations.
  for (const gfem::NewtonIterate& at : s.history) CHECK(at.iteration <= 6);
}

TEST_CASE("nonlinear static: under small loads it equals the linear solution to O(load^2)", "[static][tet]") {
  // A cantilever of almansi tetrahedra under a transverse tip load.
  std::vector<double> differences;
  for (const double load : {10.0, 1.0}) {  // N
    gfem::Model model = model_of(gfem::test::box_mesh(8, 1, 1, Vec3(0.1, 0.1, 0.1), kRubber, gfem::TetFormulation::almansi));
    for (std::uint32_t v = 0; v < model.nodes.size(); ++v) {
      if (model.nodes.position[v].x() == 0.0) model.nodes.fixed[v] = gfem::kAllDofsFixed;
      if (std::abs(model.nodes.position[v].x() - 0.8) < 1e-12) model.point_loads.push_back({v, Vec3(0, 0, -load / 4), Vec3::Zero()});
    }
    const gfem::StaticSolution linear = gfem::solve_static(model);
    const gfem::NonlinearStaticSolution nonlinear = gfem::solve_nonlinear_static(model, {});
    differences.push_back((nonlinear.displacement - linear.displacement).norm());
    CAPTURE(load, differences.back(), linear.displacement.norm());
    CHECK(differences.back() < 0.05 * linear.displacement.norm());
  }
  // A tenth of the load: a hundredth of the difference (measured ratio ~100).
  const double ratio = differences[0] / differences[1];
  CAPTURE(ratio);
  CHECK(ratio > 70.0);
  CHECK(ratio < 130.0);
}

TEST_CASE("nonlinear static of linear-formulation tetrahedra is the linear solution, one Newton correction a step",
          "[static][tet]") {
  // R(u) = K u exactly: each step's first correction solves it.
  gfem::Model model = model_of(gfem::test::box_mesh(8, 1, 1, Vec3(0.1, 0.1, 0.1), kRubber, gfem::TetFormulation::linear));
  for (std::uint32_t v = 0; v < model.nodes.size(); ++v) {
    if (model.nodes.position[v].x() == 0.0) model.nodes.fixed[v] = gfem::kAllDofsFixed;
    if (std::abs(model.nodes.position[v].x() - 0.8) < 1e-12) model.point_loads.push_back({v, Vec3(0, 0, -1e4), Vec3::Zero()});
  }
  const gfem::StaticSolution linear = gfem::solve_static(model);
  gfem::NonlinearStaticSettings settings;
  settings.load_steps = 4;
  const gfem::NonlinearStaticSolution nonlinear = gfem::solve_nonlinear_static(model, settings);
  const double difference = (nonlinear.displacement - linear.displacement).norm() / linear.displacement.norm();
  CAPTURE(difference);
  CHECK(difference < 1e-10);
  CHECK(nonlinear.history.size() == 4 * 2);  // per step: the start and the converged iterate
}

TEST_CASE("nonlinear static refuses shells and updated_lagrangian tetrahedra (no R(u))", "[static][tet]") {
  Bar b = bar(1.0, Mat3::Identity(), gfem::TetFormulation::updated_lagrangian);
  REQUIRE_THROWS_AS(gfem::solve_nonlinear_static(b.model, {}), gfem::StaticModelError);
  REQUIRE_THROWS_WITH(gfem::solve_nonlinear_static(b.model, {}), Contains("updated_lagrangian") && Contains("rate form"));
}

TEST_CASE("nonlinear static: a load beyond the bar's largest, E A0 / 2, fails naming the load factor reached",
          "[static][tet]") {
  // 0.6 E A0 in ten steps: 0.48 E A0 at 0.8 has an answer, 0.54 at 0.9 none.
  Bar b = bar(0.6 * kRubber.young * kArea);
  REQUIRE_THROWS_AS(gfem::solve_nonlinear_static(b.model, {}), gfem::NonlinearStaticFailure);
  try {
    gfem::solve_nonlinear_static(b.model, {});
  } catch (const gfem::NonlinearStaticFailure& e) {
    CAPTURE(e.what());
    CHECK(e.load_factor_reached == Approx(0.8).margin(1e-12));
    CHECK_THAT(e.what(), Contains("at load factor 0.9") && Contains("the load factor reached is 0.8"));
  }
}

namespace {

using namespace gfem_test;

// The rubber column of test_static_program.cpp (nu = 0, 0.1 x 0.1 x 0.4 m,
// 24 tetrahedra) held at z = 0 and pulled along z at its top, nonlinearly.
std::string pulled_column(double force_n, const std::string& analysis_extra = "",
                          const std::string& formulation = "formulation = \"almansi\"\n") {
  return fmt::format(R"([analysis]
type = "static"
geometry = "nonlinear"
{}
[[material]]
name = "rubber"
young = 1e7
poisson = 0.0
density = 1000.0

[[solid_mesh]]
name = "column"
shape = "box"
material = "rubber"
{}corner = [0.0, 0.0, 0.0]
size = [0.1, 0.1, 0.4]
element_size = 0.1

[[solid_mesh.support]]
node_set = "z0"
fix = "x y z"

[[solid_mesh.load]]
node_set = "z1"
force = [0.0, 0.0, {}]
)",
                     analysis_extra, formulation, force_n);
}

Result run_column(const TempDir& dir, const std::string& text) {
  write_file(dir / "column.toml", text);
  return gfem_test::gfem(dir, "run column.toml --out out");
}

}  // namespace

TEST_CASE("nonlinear static through the program: a pulled column prints each iteration and stretches as the "
          "closed form",
          "[static][tet][cli]") {
  const double force = 0.3 * kRubber.young * kArea;  // N; lambda = 1.58
  const TempDir dir("nonlinear_column");
  const Result r = run_column(dir, pulled_column(force));
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.out, Contains("analysis: static, nonlinear") && Contains("load_steps: 10") &&
                        Contains("newton: step 1/10 load_factor 0.1 iteration 0 residual 1.000e-01") &&
                        Contains("newton: step 10/10 load_factor 1 iteration ") && Contains("solver: Eigen SparseLU"));
  CHECK_THAT(r.out, Contains(fmt::format("applied_load_n: [0, 0, {:.9g}]", force)));
  // The force is shared equally by the top's four nodes, not as the
  // consistent loads, so the top is not uniform: its mean, to 1 %.
  double top = 0.0;
  int count = 0;
  const auto lines = lines_of(read_file(dir / "out" / "nodes.csv"));
  for (std::size_t k = 1; k < lines.size(); ++k)
    if (const auto f = fields_of(lines[k]); std::abs(f[3] - 0.4) < 1e-12) top += f[6], ++count;
  REQUIRE(count == 4);
  const double stretch = 1.0 + top / count / 0.4;
  CAPTURE(stretch, closed_form_stretch(force));
  CHECK(stretch == Approx(closed_form_stretch(force)).epsilon(0.01));
  CHECK(lines_of(read_file(dir / "out" / "solids.csv")).size() == 1 + 24);
  CHECK(fs::exists(dir / "out" / "static_solids.vtu"));
}

TEST_CASE("nonlinear static through the program: a load beyond E A0 / 2 is exit 3 naming the load factor reached",
          "[static][tet][cli]") {
  const TempDir dir("nonlinear_overload");
  const Result r = run_column(dir, pulled_column(0.6 * kRubber.young * kArea));
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 3);
  CHECK_THAT(r.err, Contains("static analysis failed") && Contains("the load factor reached is 0.8"));
}

TEST_CASE("nonlinear static through the program: rate forms and bad [analysis] values are refused at their "
          "file:line:col",
          "[static][input][cli]") {
  struct Case {
    std::string text, message;
  };
  const std::string shells = R"([analysis]
type = "static"
geometry = "nonlinear"

[[material]]
name = "steel"
young = 2e11
poisson = 0.3
density = 7800.0

[[shell_mesh]]
name = "plate"
shape = "plate"
material = "steel"
thickness = 0.01
element_size = 0.5
corner = [0.0, 0.0, 0.0]
edge_a = [1.0, 0.0, 0.0]
edge_b = [0.0, 1.0, 0.0]
)";
  const Case c = GENERATE_COPY(
      Case{shells, "column.toml:11:1: error: [[shell_mesh]] #1 'plate': a nonlinear static analysis"},
      Case{pulled_column(1.0, "", ""), "column.toml:11:1: error: [[solid_mesh]] #1 'column'"},
      Case{pulled_column(1.0, "load_steps = 0"), "column.toml:4:14: error: [analysis].load_steps"},
      Case{pulled_column(1.0, "load_steps = 2.5"), "column.toml:4:14: error: [analysis].load_steps"},
      Case{pulled_column(1.0, "max_iterations = 0"), "column.toml:4:18: error: [analysis].max_iterations"},
      Case{pulled_column(1.0, "tolerance = 1.5"), "column.toml:4:13: error: [analysis].tolerance"},
      Case{pulled_column(1.0, "tolerance = 0.0"), "column.toml:4:13: error: [analysis].tolerance"});
  const TempDir dir("nonlinear_bad_input");
  const Result r = run_column(dir, c.text);
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains(c.message));
}

TEST_CASE("the Newton keys belong to geometry = \"nonlinear\"", "[static][input][cli]") {
  std::string text = pulled_column(1.0, "load_steps = 4");
  text.replace(text.find("geometry = \"nonlinear\""), 22, "geometry = \"linear\"");
  const TempDir dir("nonlinear_keys_linear");
  const Result r = run_column(dir, text);
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("column.toml:4:14: error: [analysis].load_steps") && Contains("this static analysis is linear"));
}

TEST_CASE("gfem check of a nonlinear static scenario prints its geometry and Newton settings", "[static][cli]") {
  const TempDir dir("nonlinear_check");
  write_file(dir / "column.toml", pulled_column(1.0, "load_steps = 5\ntolerance = 1e-10"));
  const Result r = gfem_test::gfem(dir, "check column.toml");
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.status == 0);
  CHECK_THAT(r.out, Contains("geometry: nonlinear\nload_steps: 5\ntolerance: 1e-10\nmax_iterations: 20"));
}

TEST_CASE("a nonlinear static run refuses --solver (its tangent is not symmetric: SparseLU)", "[static][cli]") {
  const TempDir dir("nonlinear_solver_option");
  write_file(dir / "column.toml", pulled_column(1.0));
  const Result r = gfem_test::gfem(dir, "run column.toml --out out --solver ldlt");
  INFO("stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Contains("--solver belongs to a linear static analysis"));
}
