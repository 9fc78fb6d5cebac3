#include "solver/elements/shell_kind.hpp"

#include "solver/elements/shell_stiffness.hpp"

namespace gfem {

static_assert(ElementKind<ShellKind>);

ElementTally ShellKind::internal_forces(Elements& shells, const std::vector<Material>& materials,
                                        const NodeStore& nodes, double dt_s, std::size_t begin, std::size_t end,
                                        CornerLoads<corners>& out) {
  const ElementTally tally = shell_internal_forces(shells, materials, nodes, dt_s, begin, end, out);
  pressure_loads(shells, nodes, begin, end, out);
  return tally;
}

LargestStress ShellKind::largest_stress(const Elements& shells, const std::vector<Material>& materials,
                                        const NodeStore& nodes) {
  LargestStress largest;
  for (std::uint32_t e = 0; e < shells.size(); ++e) {
    const ShellStress s = shell_stress(shells, e, materials);
    for (std::uint32_t k = 0; k < 3; ++k)
      if (s.von_mises[k] > largest.von_mises) {
        largest.von_mises = s.von_mises[k];
        largest.element = e;
        largest.location = k;
      }
  }
  if (shells.size() > 0)
    for (const std::uint32_t v : shells.nodes[largest.element]) largest.centroid += 0.25 * nodes.position[v];
  return largest;
}

double ShellKind::strain_energy(const Elements& shells, const std::vector<Material>& materials,
                                const std::vector<Vec3>& position) {
  double energy = 0.0;
  for (std::size_t e = 0; e < shells.size(); ++e) {
    std::array<Vec3, 4> corner;
    for (int i = 0; i < 4; ++i) corner[i] = position[shells.nodes[e][i]];
    energy += shell_strain_energy(shell_geometry(corner), shells.thickness[e], materials[shells.material[e]],
                                  shells.state[e]);
  }
  return energy;
}

std::array<double, ShellKind::csv_value_count> ShellKind::csv_values(const Elements& shells, std::size_t element,
                                                                     const std::vector<Material>& materials) {
  const ShellStress s = shell_stress(shells, element, materials);
  return {s.membrane[0], s.membrane[1], s.membrane[2], s.bending[0],  s.bending[1],
          s.bending[2],  s.von_mises[0], s.von_mises[1], s.von_mises[2]};
}

ElementStiffness<ShellKind::corners, ShellKind::rotational> ShellKind::stiffness(
    const Elements& shells, std::size_t element, const std::vector<Material>& materials, const NodeStore& nodes) {
  return shell_element_stiffness(shells, element, materials, nodes);
}

ShellState ShellKind::linear_state(const Elements& shells, std::size_t element, const std::vector<Material>& materials,
                                   const NodeStore& nodes, const ElementDisplacement<corners, rotational>& displacement) {
  const auto& n = shells.nodes[element];
  const ShellGeometry g = shell_geometry(
      {nodes.position[n[0]], nodes.position[n[1]], nodes.position[n[2]], nodes.position[n[3]]});
  ShellDofVector local;
  for (int b = 0; b < 8; ++b) local.segment<3>(3 * b) = g.rotation * displacement.segment<3>(3 * b);
  const ShellResultantVector strain = shell_strain_times(g, local);
  const ShellResultantVector resultant =
      shell_material_times(g, shells.thickness[element], materials[shells.material[element]], strain);
  ShellState state;
  for (std::size_t k = 0; k < kShellResultantCount; ++k) state.resultant[k] = resultant[static_cast<Eigen::Index>(k)];
  return state;
}

}  // namespace gfem
