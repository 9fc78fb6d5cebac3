#include "tasks/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace gfem {

Simulation::Simulation(Model model, double dt_s, double skin_m)
    : model_(std::move(model)),
      update_{dt_s, model_.gravity, model_.mass_damping},
      contacts_(make_contact_state(model_, skin_m)),
      graph_(model_, contacts_, update_) {}

void Simulation::step() {
  graph_.run_step(steps_ == 0);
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
}

std::string Simulation::describe_failure() const {
  constexpr std::size_t kMaxNamed = 8;
  std::vector<std::string> problems;
  for (std::size_t k = 0; k < kStageCount; ++k)
    if (!report().stage_errors[k].empty())
      problems.push_back(fmt::format("stage '{}' failed: {}", stage_name(static_cast<Stage>(k)), report().stage_errors[k]));
  const auto& s = model_.spheres;
  const auto& x = model_.nodes.position;
  for (std::size_t v = 0; v < model_.nodes.size() && problems.size() < kMaxNamed; ++v)
    if (!x[v].allFinite() || !model_.nodes.velocity[v].allFinite() || !model_.nodes.angular_velocity[v].allFinite())
      problems.push_back(fmt::format("node {} has a non-finite state", v));
  // After a stage threw, the pair lists may be half-built: report that alone.
  if (!problems.empty()) {
    std::string text = fmt::format("step {} (counted from 1; from t = {:.9g} s) went wrong:", steps_, time() - dt());
    for (const auto& line : problems) text += "\n  " + line;
    return text;
  }
  // The overlaps were measured at the step's start, as the force stage saw them.
  SynchronisedState at_start;
  synchronise(model_.nodes, update_, at_start);
  const auto& p = contacts_.sphere_pairs;
  for (std::size_t k = 0; k < p.size() && problems.size() < kMaxNamed; ++k) {
    const auto i = p.first[k], j = p.second[k];
    const double overlap = s.radius[i] + s.radius[j] - (at_start.position[s.node[j]] - at_start.position[s.node[i]]).norm();
    if (overlap > 0.5 * std::min(s.radius[i], s.radius[j]))
      problems.push_back(fmt::format("spheres {} and {} overlap by {:.3g} m", i, j, overlap));
  }
  const auto& w = contacts_.plane_pairs;
  for (std::size_t k = 0; k < w.size() && problems.size() < kMaxNamed; ++k) {
    const auto i = w.first[k];
    const double overlap = s.radius[i] - model_.planes[w.second[k]].signed_distance(at_start.position[s.node[i]]);
    if (overlap > 0.5 * s.radius[i])
      problems.push_back(fmt::format("sphere {} overlaps plane {} by {:.3g} m", i, w.second[k], overlap));
  }
  std::string text = fmt::format("step {} (counted from 1; from t = {:.9g} s to {:.9g} s) went wrong:", steps_,
                                 time() - dt(), time());
  for (const auto& line : problems) text += "\n  " + line;
  if (problems.size() == kMaxNamed) text += "\n  (and possibly more)";
  return text;
}

}  // namespace gfem
