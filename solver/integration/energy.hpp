#pragma once
// Energies of the system for the series output and conservation checks.
#include <array>
#include <numeric>

#include "solver/integration/central_difference.hpp"
#include "solver/model.hpp"
#include "solver/contact/facet_contacts.hpp"
#include "solver/contact/pair_list.hpp"

namespace gfem {

struct Energies {
  double kinetic_translational = 0.0;  // J, sum 1/2 m v^2
  double kinetic_rotational = 0.0;     // J, sum 1/2 I w^2
  double potential = 0.0;              // J, gravity: -sum m g . x
  double contact_elastic = 0.0;        // J, energy stored in contact springs (sphere, plane, facet and node contacts)
  // J, per element kind (kind_index): the elastic strain energy of its
  // elements (Kind::strain_energy).
  std::array<double, kElementKindCount> strain{};
  double strain_total() const { return std::accumulate(strain.begin(), strain.end(), 0.0); }
  // What an undamped model under gravity alone keeps: kinetic, gravity's
  // potential and the elastic energy of contacts and elements. Point loads,
  // pressures and damping do work it leaves out.
  double total() const {
    return kinetic_translational + kinetic_rotational + potential + contact_elastic + strain_total();
  }
};

// sum 1/2 m v^2 + sum 1/2 I w^2 (J) of the synchronised state: the same
// bits as Energies' kinetic_translational + kinetic_rotational.
double kinetic_energy(const NodeStore& nodes, const SynchronisedState& state);

// Sums in node order and pair order: the same bits on any thread count.
// The state is the synchronised one of step n, whose force records the pairs
// hold (central_difference.hpp).
Energies compute_energies(const Model& model, const SynchronisedState& state,
                          const PairList& sphere_pairs, const PairList& plane_pairs,
                          const PairList& facet_pairs, const PairList& node_pairs);

}  // namespace gfem
