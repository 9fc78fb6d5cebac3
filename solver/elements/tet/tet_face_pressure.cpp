#include "solver/elements/tet/tet_face_pressure.hpp"

namespace gfem {

void add_face_pressure(const std::array<double, 4>& pressure_pa, const std::array<Vec3, 4>& x,
                       std::array<Vec3, 4>& loads) {
  for (int a = 0; a < 4; ++a) {
    if (pressure_pa[a] == 0.0) continue;
    const int b = (a + 1) % 4, c = (a + 2) % 4, d = (a + 3) % 4;
    Vec3 area = 0.5 * (x[c] - x[b]).cross(x[d] - x[b]);  // m2, A n up to its sign
    if (area.dot(x[a] - x[b]) > 0.0) area = -area;       // outward: away from the corner opposite
    const Vec3 corner_force = -pressure_pa[a] / 3.0 * area;  // N
    loads[b] += corner_force;
    loads[c] += corner_force;
    loads[d] += corner_force;
  }
}

void add_tet_face_pressure_loads(const TetElements& tets, const NodeStore& nodes, std::size_t begin, std::size_t end,
                                 CornerLoads<4>& out) {
  for (std::size_t e = begin; e < end; ++e) {
    const std::array<double, 4>& p = tets.face_pressure[e];
    if (p[0] == 0.0 && p[1] == 0.0 && p[2] == 0.0 && p[3] == 0.0) continue;
    const auto& n = tets.nodes[e];
    const std::array<Vec3, 4> x{nodes.position[n[0]], nodes.position[n[1]], nodes.position[n[2]], nodes.position[n[3]]};
    add_face_pressure(p, x, out.force[e]);
  }
}

}  // namespace gfem
