// The tetrahedron kernel runs four elements side by side (lanes, solver/lanes.hpp)
// and the odd ones alone: both paths must give every element the same bits,
// whichever elements share its block (docs/architecture.md rule 2).
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <bit>
#include <cstdint>
#include <random>

#include "solver/elements/tet/tet_face_pressure.hpp"
#include "solver/elements/tet/tet_kernel_alone.hpp"
#include "support/tet.hpp"

namespace {

const gfem::Material kSteel{"steel", 2.0e11, 0.3, 7800.0};
const gfem::Material kRubber{"rubber", 5.0e6, 0.45, 1100.0};

// Eleven random elements (two full blocks and three left over) of two
// materials, their own nodes strained by up to 5 %, turned and moving, each
// with a random stored stress and pressures on two faces; the formulation of
// element 5 is `odd` (a block of two formulations when odd differs from how).
gfem::test::TetMesh random_elements(gfem::TetFormulation how, gfem::TetFormulation odd, std::mt19937& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  gfem::test::TetMesh m;
  m.materials = {kSteel, kRubber};
  const gfem::Vec3 regular[4] = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.9, 0}, {0.5, 0.3, 0.8}};
  for (std::uint32_t e = 0; e < 11; ++e) {
    std::array<std::uint32_t, 4> corner;
    for (std::uint32_t a = 0; a < 4; ++a) {
      const double dx = unit(random), dy = unit(random), dz = unit(random);
      corner[a] = static_cast<std::uint32_t>(m.nodes.add(0.1 * (regular[a] + 0.15 * gfem::Vec3(dx, dy, dz)), 0.0, 0.0));
    }
    m.tets.add(corner, static_cast<std::uint16_t>(e % 3 == 0 ? 1 : 0), e == 5 ? odd : how, m.nodes);
    for (double& s : m.tets.state.back().stress) s = 1e6 * unit(random);
  }
  const double angle = unit(random);
  const gfem::Mat3 turn = Eigen::AngleAxisd(angle, gfem::Vec3(0.2, -0.6, 0.7).normalized()).toRotationMatrix();
  for (std::size_t n = 0; n < m.nodes.size(); ++n) {
    const double sx = unit(random), sy = unit(random), sz = unit(random);
    m.nodes.position[n] = turn * (m.nodes.position[n] + 0.005 * gfem::Vec3(sx, sy, sz));
    for (int d = 0; d < 3; ++d) m.nodes.velocity[n][d] = unit(random);
  }
  m.tets.face_pressure.resize(m.tets.size());
  for (std::array<double, 4>& p : m.tets.face_pressure) p = {1e5 * unit(random), 0.0, 1e5 * unit(random), 0.0};
  return m;
}

// The kernel and the face pressures, as TetKind::internal_forces runs them.
gfem::ElementTally element_loads(gfem::test::TetMesh& m, double dt, std::size_t begin, std::size_t end,
                                 bool in_blocks, gfem::TetCornerLoads& loads) {
  const gfem::ElementTally tally =
      in_blocks ? gfem::tet_internal_forces(m.tets, m.materials, m.nodes, dt, begin, end, loads)
                : gfem::tet_internal_forces_one_at_a_time(m.tets, m.materials, m.nodes, dt, begin, end, loads);
  gfem::add_tet_face_pressure_loads(m.tets, m.nodes, begin, end, loads);
  return tally;
}

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

}  // namespace

TEST_CASE("tet kernel in blocks of four gives each element the bits of the element alone", "[tet]") {
  const gfem::TetFormulation how = GENERATE(gfem::TetFormulation::updated_lagrangian, gfem::TetFormulation::almansi,
                                            gfem::TetFormulation::linear);
  const gfem::TetFormulation odd = GENERATE(gfem::TetFormulation::updated_lagrangian, gfem::TetFormulation::linear);
  const double damping_s = GENERATE(0.0, 2e-6);
  const std::size_t first = GENERATE(0u, 1u);  // blocks that start off the first element
  CAPTURE(gfem::test::formulation_name(how), gfem::test::formulation_name(odd), damping_s, first);
  std::mt19937 random(7);
  gfem::test::TetMesh lanes = random_elements(how, odd, random);
  lanes.tets.stiffness_damping_s = damping_s;
  gfem::test::TetMesh alone = lanes;
  const double dt = 1e-5;
  const std::size_t count = lanes.tets.size();
  gfem::TetCornerLoads lane_loads, alone_loads;
  lane_loads.resize(count, false);
  alone_loads.resize(count, false);

  const gfem::ElementTally lane_tally = element_loads(lanes, dt, first, count, true, lane_loads);
  const gfem::ElementTally alone_tally =
      element_loads(alone, dt, first, count, false, alone_loads);
  REQUIRE(lane_tally.failed() == 0);
  REQUIRE(alone_tally.failed() == 0);
  for (std::size_t e = first; e < count; ++e) {
    CAPTURE(e);
    for (std::size_t k = 0; k < gfem::kTetStressCount; ++k) {
      CAPTURE(k);
      CHECK(bits(lanes.tets.state[e].stress[k]) == bits(alone.tets.state[e].stress[k]));
    }
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) {
        CAPTURE(a, d);
        CHECK(lane_loads.force[e][a][d] != 0.0);
        CHECK(bits(lane_loads.force[e][a][d]) == bits(alone_loads.force[e][a][d]));
      }
  }
}

TEST_CASE("tet kernel in blocks reports an inverted element in a block as the element alone does", "[tet]") {
  const gfem::TetFormulation how = GENERATE(gfem::TetFormulation::updated_lagrangian, gfem::TetFormulation::almansi,
                                            gfem::TetFormulation::linear);
  CAPTURE(gfem::test::formulation_name(how));
  std::mt19937 random(11);
  gfem::test::TetMesh lanes = random_elements(how, how, random);
  // Element 2's corner 3 pushed through its opposite face; element 6 given a NaN velocity.
  // grad N_3 is normal to the face 0-1-2, towards corner 3: mirror corner 3 in that face.
  const auto& n2 = lanes.tets.nodes[2];
  std::array<gfem::Vec3, 4> x2;
  for (int a = 0; a < 4; ++a) x2[a] = lanes.nodes.position[n2[a]];
  const gfem::Vec3 normal = gfem::tet_shape(x2).gradient[3].normalized();
  lanes.nodes.position[n2[3]] = x2[3] - 2.0 * (x2[3] - x2[0]).dot(normal) * normal;
  lanes.nodes.velocity[lanes.tets.nodes[6][1]].x() = std::numeric_limits<double>::quiet_NaN();
  gfem::test::TetMesh alone = lanes;
  gfem::TetCornerLoads lane_loads, alone_loads;
  lane_loads.resize(lanes.tets.size(), false);
  alone_loads.resize(lanes.tets.size(), false);
  const gfem::ElementTally t1 = element_loads(lanes, 1e-5, 0, lanes.tets.size(), true, lane_loads);
  const gfem::ElementTally t2 =
      element_loads(alone, 1e-5, 0, alone.tets.size(), false, alone_loads);
  CHECK(t1.inverted == 1);
  CHECK(t1.non_finite == (how == gfem::TetFormulation::updated_lagrangian ? 1u : 0u));
  CHECK(t1.inverted == t2.inverted);
  CHECK(t1.non_finite == t2.non_finite);
  CHECK(t1.first_failure.index == 2);
  CHECK(t1.first_failure.kind == t2.first_failure.kind);
  CHECK(bits(t1.first_failure.value) == bits(t2.first_failure.value));
  CHECK(t1.first_failure.other == t2.first_failure.other);
  for (std::size_t e = 0; e < lanes.tets.size(); ++e)
    for (int a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) CHECK(bits(lane_loads.force[e][a][d]) == bits(alone_loads.force[e][a][d]));
}
