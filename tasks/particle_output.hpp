#pragma once
// The end-of-run particle table, particles.csv: each sphere's synchronised
// state and its two stresses (solver/elements/particle_stress.hpp), written whole or
// not at all.
#include <cstddef>
#include <filesystem>
#include <vector>

#include "solver/integration/central_difference.hpp"
#include "solver/elements/particle_stress.hpp"
#include "tasks/simulation.hpp"

namespace gfem {

// The stresses of the step just taken, at `state` (sim.synchronised), on
// oneTBB's threads in chunks of about `grain` spheres; the same bits on any
// thread count (each sphere sums alone, in a fixed order).
std::vector<ParticleStress> particle_stresses(const Simulation& sim, const SynchronisedState& state,
                                              std::size_t grain = 256);

// Writes dir/particles.csv, one row per sphere in id order:
//   id,x,y,z,vx,vy,vz,radius, the Love-Weber tensor's symmetric part
//   lw_xx_pa,lw_yy_pa,lw_zz_pa,lw_xy_pa,lw_yz_pa,lw_zx_pa, and eq. 22 row by
//   row eq22_xx_pa,eq22_xy_pa,...,eq22_zz_pa (first index: the section's normal).
// It goes to particles.csv.tmp first, flushed to the disk, then is renamed,
// so a run killed meanwhile leaves the previous file (or none), never half a
// file under the final name. Throws std::runtime_error when it cannot write.
void write_particles_csv(const std::filesystem::path& dir, const Simulation& sim, const SynchronisedState& state);

}  // namespace gfem
