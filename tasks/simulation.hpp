#pragma once
// A model in motion: owns the model, its contact state and the step graph,
// and counts steps and time.
#include <cstdint>
#include <span>
#include <string>

#include "solver/integration/central_difference.hpp"
#include "solver/contact/contact_state.hpp"
#include "solver/integration/energy.hpp"
#include "solver/model.hpp"
#include "tasks/step_graph.hpp"

namespace gfem {

class LastGoodState;

class Simulation {
 public:
  Simulation(Model model, double dt_s, double skin_m);

  void step();

  double dt() const { return update_.dt; }
  double time() const { return static_cast<double>(steps_) * update_.dt; }
  std::uint64_t steps() const { return steps_; }
  const Model& model() const { return model_; }
  Model& model() { return model_; }
  const ContactState& contacts() const { return contacts_; }
  const StepReport& report() const { return graph_.report(); }
  const StepGraph& graph() const { return graph_; }
  const UpdateParameters& update_parameters() const { return update_; }

  // Contacts touching after the last step's force stage.
  std::uint32_t touching_contacts() const {
    return report().sphere_contacts.touching + report().plane_contacts.touching + report().facet_contacts.touching +
           report().node_contacts.touching;
  }
  // State of the step just taken (see synchronise) and its energies.
  void synchronised(SynchronisedState& out) const { synchronise(model_.nodes, update_, out); }
  Energies energies(const SynchronisedState& state) const {
    return compute_energies(model_, state, contacts_.sphere_pairs, contacts_.plane_pairs,
                            contacts_.facet_contacts.pairs, contacts_.node_contacts.pairs);
  }

  // Continues from a saved state (tasks/checkpoint.hpp): the step counter,
  // node state and pair lists with their history; the Verlet lists are
  // rebuilt on the next step, carrying the history by key.
  void restore_state(std::uint64_t steps, const std::vector<Vec3>& position, const std::vector<Vec3>& velocity,
                     const std::vector<Vec3>& angular_velocity, PairList sphere_pairs, PairList plane_pairs,
                     FacetContactList facet_contacts);

  // The solids' node-to-surface contacts with history (keys, ids, history
  // only), after restore_state: the next step's rebuild carries them by key.
  void restore_node_contacts(const PairList& pairs);

  // Renumbers the sphere storage (solver/renumbering.hpp: the sphere at
  // position order[k] goes to position k), ids kept, in the model and the
  // contact state alike; the next step rebuilds the lists and finds every
  // contact's history again by key.
  void renumber_spheres(std::span<const std::uint32_t> order);

  // After a failed step: which step, and which elements went wrong.
  std::string describe_failure() const;

 private:
  friend class LastGoodState;  // copies the state and puts it back (tasks/last_good_state.hpp)
  Model model_;
  UpdateParameters update_;
  ContactState contacts_;
  StepGraph graph_;
  std::uint64_t steps_ = 0;
};

}  // namespace gfem
