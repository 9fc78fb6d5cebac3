#include "tasks/simulation.hpp"

#include <fmt/format.h>

#include "solver/renumbering.hpp"
#include "tasks/failure_report.hpp"

namespace gfem {

Simulation::Simulation(Model model, double dt_s, double skin_m)
    : model_(std::move(model)),
      update_{dt_s, model_.gravity, model_.mass_damping},
      contacts_(make_contact_state(model_, skin_m)),
      graph_(model_, contacts_, update_) {
  start_moving_walls(model_.motions, model_.nodes, model_.planes);
}

void Simulation::step() {
  graph_.run_step(steps_);
  ++steps_;
}

void Simulation::restore_state(std::uint64_t steps, const std::vector<Vec3>& position,
                               const std::vector<Vec3>& velocity, const std::vector<Vec3>& angular_velocity,
                               PairList sphere_pairs, PairList plane_pairs, FacetContactList facet_contacts) {
  steps_ = steps;
  model_.nodes.position = position;
  model_.nodes.velocity = velocity;
  model_.nodes.angular_velocity = angular_velocity;
  sphere_pairs.record.assign(sphere_pairs.size(), ForceRecord{});
  plane_pairs.record.assign(plane_pairs.size(), ForceRecord{});
  contacts_.sphere_pairs = std::move(sphere_pairs);
  contacts_.plane_pairs = std::move(plane_pairs);
  facet_contacts.pairs.record.assign(facet_contacts.size(), ForceRecord{});
  contacts_.facet_contacts = std::move(facet_contacts);
  contacts_.rebuild_due = true;
  // The moving walls' nodes came with the state; the planes are placed by
  // the step count, as the step that ended at it placed them.
  if (steps > 0)
    place_moving_walls(model_.motions, static_cast<double>(steps - 1) * dt(), static_cast<double>(steps) * dt(),
                       model_.nodes, model_.planes);
  else
    start_moving_walls(model_.motions, model_.nodes, model_.planes);
}

void Simulation::restore_node_contacts(const PairList& pairs) {
  NodeContactList list;
  list.pairs = pairs;
  list.pairs.record.assign(pairs.size(), ForceRecord{});
  list.pairs.engaged.assign(pairs.size(), 1);
  list.weight.assign(pairs.size(), {});
  contacts_.node_contacts = std::move(list);
  contacts_.node_incidence = NodeContactIncidence{};
  contacts_.rebuild_due = true;
}

void Simulation::renumber_spheres(std::span<const std::uint32_t> order) {
  permute_spheres(model_, order);
  permute_spheres(contacts_, model_, order);
}

std::string Simulation::describe_failure() const {
  std::string text = fmt::format("step {} (counted from 1; from t = {:.9g} s to {:.9g} s) went wrong:", steps_,
                                 time() - dt(), time());
  for (const auto& line : failure_lines(model_, report())) text += "\n  " + line;
  return text;
}

}  // namespace gfem
