#include "solver/integration/energy.hpp"

namespace gfem {

double kinetic_energy(const NodeStore& n, const SynchronisedState& state) {
  double translational = 0.0, rotational = 0.0;
  for (std::size_t v = 0; v < n.size(); ++v) {
    translational += 0.5 * n.mass[v] * state.velocity[v].squaredNorm();
    rotational += 0.5 * n.rotary_inertia[v] * state.angular_velocity[v].squaredNorm();
  }
  return translational + rotational;
}

Energies compute_energies(const Model& model, const SynchronisedState& state,
                          const PairList& sphere_pairs, const PairList& plane_pairs,
                          const PairList& facet_pairs, const PairList& node_pairs) {
  Energies e;
  const NodeStore& n = model.nodes;
  for (std::size_t v = 0; v < n.size(); ++v) {
    e.kinetic_translational += 0.5 * n.mass[v] * state.velocity[v].squaredNorm();
    e.kinetic_rotational += 0.5 * n.rotary_inertia[v] * state.angular_velocity[v].squaredNorm();
    e.potential -= n.mass[v] * model.gravity.dot(state.position[v]);
  }
  for (const auto* pairs : {&sphere_pairs, &plane_pairs, &facet_pairs, &node_pairs})
    for (const ForceRecord& r : pairs->record)
      if (r.touching) e.contact_elastic += r.elastic_energy;
  // The elements' state is that of step n, on the geometry x(n) of the
  // synchronised state (the node store holds x(n+1) by now).
  for_each_element_kind([&]<class Kind>() {
    e.strain[kind_index<Kind>] = Kind::strain_energy(model.elements.of<Kind>(), model.materials, state.position);
  });
  return e;
}

}  // namespace gfem
