#pragma once
// The shell quad as an element kind (solver/elements/element_kind.hpp): the
// Belytschko-Lin-Tsay kernels of shell_quad.hpp behind the kind's interface.
#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "solver/elements/element_kind.hpp"
#include "solver/elements/shell_elements.hpp"
#include "solver/elements/shell_quad.hpp"

namespace gfem {

struct ShellKind {
  using Elements = ShellElements;
  using State = ShellState;
  static constexpr std::size_t corners = 4;
  static constexpr bool rotational = true;
  static constexpr std::string_view name = "shell element";
  static constexpr std::string_view plural = "shell elements";
  static constexpr std::string_view step_name = "shell";
  static constexpr std::string_view csv_file = "shells.csv";
  static constexpr std::string_view series_columns = "max_von_mises_pa,max_von_mises_element";
  static constexpr FailureWords failure_words{"area", "m2", "Jacobian",
                                              "(twice its corner triangle's area; it must be positive)"};

  // Bytes of its arrays per element: corners, thickness, material, state, pressure.
  static constexpr double memory_bytes_per_element = sizeof(std::array<std::uint32_t, corners>) + sizeof(double) +
                                                     sizeof(std::uint16_t) + sizeof(State) + sizeof(double);

  static void add_lumped_mass(const Elements& shells, const std::vector<Material>& materials, NodeStore& nodes) {
    add_shell_lumped_mass(shells, materials, nodes);
  }
  // The resultants' update and the internal forces, then each element's
  // follower pressure (Elements::pressure) on the same corners.
  static ElementTally internal_forces(Elements& shells, const std::vector<Material>& materials, const NodeStore& nodes,
                                      double dt_s, std::size_t begin, std::size_t end, CornerLoads<corners>& out);

  // The explicit BLT step is stable up to about 0.9 L_s / c on regular
  // meshes and less on distorted ones (docs/shells.md), so dt may take 0.85.
  static constexpr double stable_step_fraction = 0.85;
  static constexpr std::string_view stable_step_basis = "L_s/c of the smallest shell element";
  static double stable_step(const Elements& shells, std::size_t element, const std::vector<Material>& materials,
                            const NodeStore& nodes) {
    return shell_element_stable_step(shells, element, materials, nodes);
  }

  // The BLT element's linear stiffness (shell_stiffness.hpp), with the
  // static solve's drilling regulariser.
  static ElementStiffness<corners, rotational> stiffness(const Elements& shells, std::size_t element,
                                                         const std::vector<Material>& materials,
                                                         const NodeStore& nodes);

  static void pressure_loads(const Elements& shells, const NodeStore& nodes, std::size_t begin, std::size_t end,
                             CornerLoads<corners>& out) {
    if (!shells.pressure.empty()) add_shell_pressure_loads(shells, nodes, shells.pressure, begin, end, out);
  }
  // The resultants C B T u of a small displacement u (global frame): the
  // stiffness's own operator, so that the state's forces are K u.
  static State linear_state(const Elements& shells, std::size_t element, const std::vector<Material>& materials,
                            const NodeStore& nodes, const ElementDisplacement<corners, rotational>& displacement);

  // The largest von Mises stress over the bottom, middle and top surfaces.
  static constexpr std::array<std::string_view, 3> location_names{"bottom surface", "middle surface",
                                                                             "top surface"};
  static LargestStress largest_stress(const Elements& shells, const std::vector<Material>& materials,
                                      const NodeStore& nodes);

  // 1/2 sigma . W C^-1 sigma per element over its 15 generalised stresses,
  // C on the element's current shape (shell_strain_energy, shell_quad.hpp).
  static constexpr std::string_view strain_energy_column = "shell_strain_energy_j";
  static double strain_energy(const Elements& shells, const std::vector<Material>& materials,
                              const std::vector<Vec3>& position_m);

  // shells.csv after element and centroid: the local-frame resultants and the
  // surface von Mises stresses (tasks/element_output.hpp).
  static constexpr std::size_t csv_value_count = 9;
  static constexpr std::string_view csv_header =
      "nxx,nyy,nxy,mxx,myy,mxy,von_mises_bottom_pa,von_mises_middle_pa,von_mises_top_pa";
  static std::array<double, csv_value_count> csv_values(const Elements& shells, std::size_t element,
                                                        const std::vector<Material>& materials);
};

}  // namespace gfem

namespace gfem {

// The shell arrays of a model (const or not): shell_elements(model).
template <class ModelT>
auto& shell_elements(ModelT& model) {
  return model.elements.template of<ShellKind>();
}

}  // namespace gfem
