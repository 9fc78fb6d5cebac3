#pragma once
// What every finite-element kind gives the step, the checks and the outputs
// (docs/architecture.md, "Element kinds"): its arrays, lumped mass, internal
// forces over an index range written to private corner loads, stable step,
// stress output, checkpoint state and the words its failures are told in.
// The kinds are listed once, in solver/elements/element_kinds.hpp; the step
// graph, the gather, the run report, the checkpoint and the outputs loop
// over that list, so that a new kind is its own files plus one line there.
// Spheres are not on the list: a sphere has no internal forces and no
// corners, and detection, contact and the particle outputs own it.
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "solver/failure_record.hpp"
#include "solver/material.hpp"
#include "solver/node_store.hpp"
#include "solver/vec3.hpp"

namespace gfem {

// What went wrong in one kind's elements in a step (kernels return one per
// index range; ranges are summed in any order, the first failure by order).
struct ElementTally {
  std::uint32_t inverted = 0;    // elements skipped for an inverted or degenerate shape
  std::uint32_t non_finite = 0;  // elements whose loads came out not finite (set to zero)
  FailureRecord first_failure;   // the lowest element of those, when any
  ElementTally& operator+=(const ElementTally& o) {
    inverted += o.inverted;
    non_finite += o.non_finite;
    keep_first(first_failure, o.first_failure);
    return *this;
  }
  std::uint32_t failed() const { return inverted + non_finite; }
};

// Each element's private loads on its corners (MFEM's element vectors): the
// kernels write them, the gather sums them per node through a fixed map, so
// that no two threads add into one node (docs/architecture.md rule 1).
// Kinds without rotational DOFs leave `moment` empty.
template <std::size_t Corners>
struct CornerLoads {
  std::vector<std::array<Vec3, Corners>> force;   // N
  std::vector<std::array<Vec3, Corners>> moment;  // N m
  void resize(std::size_t elements, bool with_moments = true) {
    force.resize(elements);
    moment.resize(with_moments ? elements : 0);
  }
};

// The largest von Mises stress of one kind's elements.
struct LargestStress {
  double von_mises = 0.0;        // Pa
  std::uint32_t element = 0;
  std::uint32_t location = 0;    // the kind's own point of the element (Kind::location_names)
  Vec3 centroid = Vec3::Zero();  // m, of that element
};

// The words a kind's failures are told in (tasks/failure_report.cpp):
// "<name> 3 (nodes ...) is inverted or degenerate: <size_name> 0.1 <size_unit>,
// corner 2 (node 17) has a <corner_measure> of -0.01 <size_unit> <corner_note>".
struct FailureWords {
  std::string_view size_name;       // "area"
  std::string_view size_unit;       // "m2"
  std::string_view corner_measure;  // "Jacobian"
  std::string_view corner_note;     // why it must be positive
};

// One element's small-displacement stiffness (global frame; DOF 6 a + k with
// rotations, 3 a + d without), for the static and modal analyses.
template <std::size_t Corners, bool Rotational>
using ElementStiffness = Eigen::Matrix<double, Corners*(Rotational ? 6 : 3), Corners*(Rotational ? 6 : 3)>;
// One element's corner displacements in the same DOF order (m; rad where rotational).
template <std::size_t Corners, bool Rotational>
using ElementDisplacement = Eigen::Matrix<double, Corners*(Rotational ? 6 : 3), 1>;

template <class K>
concept ElementKind =
    requires(typename K::Elements& arrays, const typename K::Elements& read, const std::vector<Material>& materials,
             NodeStore& nodes, const NodeStore& read_nodes, CornerLoads<K::corners>& loads, double dt_s,
             std::size_t element, const ElementDisplacement<K::corners, K::rotational>& displacement) {
      { K::name } -> std::convertible_to<std::string_view>;         // "shell element": one, in messages
      { K::plural } -> std::convertible_to<std::string_view>;       // "shell elements"
      { K::step_name } -> std::convertible_to<std::string_view>;    // "shell": keys of gfem check, "shell_step_s"
      { K::csv_file } -> std::convertible_to<std::string_view>;     // the per-element stresses at the end of a run
      { K::series_columns } -> std::convertible_to<std::string_view>;  // series.csv: largest stress, its element
      { K::failure_words } -> std::convertible_to<FailureWords>;
      { K::rotational } -> std::convertible_to<bool>;  // its corners carry moments (and rotary inertia)
      requires std::is_trivially_copyable_v<typename K::State> && sizeof(typename K::State) % sizeof(double) == 0;
      { read.size() } -> std::same_as<std::size_t>;
      { read.nodes[element] } -> std::convertible_to<const std::array<std::uint32_t, K::corners>&>;
      { read.state[element] } -> std::convertible_to<const typename K::State&>;
      K::add_lumped_mass(read, materials, nodes);
      // Updates the state of elements [b, e) and writes their corner loads
      // (sized by the caller: loads.force to size(), moment too if rotational).
      { K::internal_forces(arrays, materials, read_nodes, dt_s, element, element, loads) } -> std::same_as<ElementTally>;
      { K::stable_step(read, element, materials, read_nodes) } -> std::same_as<double>;  // s, of one element
      // On the nodes' present positions (solver/structure/stiffness_assembly.hpp).
      { K::stiffness(read, element, materials, read_nodes) } -> std::same_as<ElementStiffness<K::corners, K::rotational>>;
      // Adds the elements' own surface loads (follower pressures) on the
      // nodes' present positions to loads.force, for elements [b, e): the
      // explicit step after internal_forces, the static analysis's F.
      K::pressure_loads(read, read_nodes, element, element, loads);
      // The state of a linear (small-displacement) solution: the element's
      // own operator on its corner displacements from the nodes' present
      // positions, as the explicit kernel would hold it after a slow load.
      { K::linear_state(read, element, materials, read_nodes, displacement) } -> std::same_as<typename K::State>;
      { K::stable_step_fraction } -> std::convertible_to<double>;  // of the smallest element's step that dt may take
      { K::stable_step_basis } -> std::convertible_to<std::string_view>;
      { K::largest_stress(read, materials, read_nodes) } -> std::same_as<LargestStress>;
      { K::location_names[0] } -> std::convertible_to<std::string_view>;
      // J, the elastic strain energy of all its elements with their corners
      // at `position` (by node), summed in element order (the same bits on
      // any thread count); its series.csv column.
      { K::strain_energy(read, materials, read_nodes.position) } -> std::same_as<double>;
      { K::strain_energy_column } -> std::convertible_to<std::string_view>;
      { K::csv_header } -> std::convertible_to<std::string_view>;
      { K::csv_values(read, element, materials) } -> std::same_as<std::array<double, K::csv_value_count>>;
      { K::memory_bytes_per_element } -> std::convertible_to<double>;  // of its arrays (gfem check's estimate)
    };

}  // namespace gfem
