#pragma once
// Helpers shared by the tests: build a scenario from TOML text, run it, and
// read the probe of one sphere.
#include <string>
#include <vector>

#include "scenarios/scenario.hpp"
#include "tasks/run_driver.hpp"
#include "tasks/simulation.hpp"

namespace gfem::test {

inline Scenario scenario_from(const std::string& toml) { return parse_scenario(toml, "test.toml"); }

inline Simulation simulation_from(Scenario s) { return Simulation(std::move(s.model), s.run.dt, s.run.skin); }

// One sphere's synchronised state after every step (time of the state in t).
struct Track {
  std::vector<double> t;
  std::vector<Vec3> x, v, w, f;
};

// Steps until end_time, recording sphere `id` after each step.
inline Track track_sphere(Simulation& sim, std::uint32_t id, double end_time) {
  Track track;
  SynchronisedState state;
  const std::uint64_t steps = steps_to_reach(end_time, sim.dt());
  const std::uint32_t node = sim.model().spheres.node[id];
  for (std::uint64_t n = 0; n < steps; ++n) {
    sim.step();
    sim.synchronised(state);
    track.t.push_back(sim.time() - sim.dt());
    track.x.push_back(state.position[node]);
    track.v.push_back(state.velocity[node]);
    track.w.push_back(state.angular_velocity[node]);
    track.f.push_back(sim.model().nodes.contact_force[node]);
  }
  return track;
}

}  // namespace gfem::test
