#include "tasks/particle_output.hpp"

#include "tasks/atomic_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <system_error>

#include "tasks/parallel.hpp"

namespace gfem {

std::vector<ParticleStress> particle_stresses(const Simulation& sim, const SynchronisedState& state,
                                              std::size_t grain) {
  const std::size_t n = sim.model().spheres.size();
  std::vector<ParticleStress> stress(n);
  parallel_over(n, grain, [&](std::size_t begin, std::size_t end) {
    compute_particle_stress(sim.model(), sim.contacts(), state.position, begin, end,
                            std::span(stress).subspan(begin, end - begin));
  });
  return stress;
}

namespace {

// Spheres per chunk of the table: the stresses are computed a chunk at a
// time, so that writing the table of a large model takes no memory per
// sphere beyond what the model holds (issue 5's memory goal).
constexpr std::size_t kRowsPerChunk = 16384;

void write_rows(std::FILE* f, const Simulation& sim, const SynchronisedState& state) {
  fmt::print(f,
             "id,x,y,z,vx,vy,vz,radius,lw_xx_pa,lw_yy_pa,lw_zz_pa,lw_xy_pa,lw_yz_pa,lw_zx_pa,"
             "eq22_xx_pa,eq22_xy_pa,eq22_xz_pa,eq22_yx_pa,eq22_yy_pa,eq22_yz_pa,eq22_zx_pa,eq22_zy_pa,eq22_zz_pa\n");
  const SphereElements& spheres = sim.model().spheres;
  std::vector<ParticleStress> stress(std::min(kRowsPerChunk, spheres.size()));
  for (std::size_t first = 0; first < spheres.size(); first += kRowsPerChunk) {
    const std::size_t last = std::min(first + kRowsPerChunk, spheres.size());
    parallel_over(last - first, 256, [&](std::size_t begin, std::size_t end) {
      compute_particle_stress(sim.model(), sim.contacts(), state.position, first + begin, first + end,
                              std::span(stress).subspan(begin, end - begin));
    });
    for (std::size_t s = first; s < last; ++s) {
      const Vec3& x = state.position[spheres.node[s]];
      const Vec3& v = state.velocity[spheres.node[s]];
      const ParticleStress& p = stress[s - first];
      // Off static equilibrium the Love-Weber tensor is not quite symmetric;
      // the table keeps its symmetric part, the stress a continuum would see.
      const Mat3 lw = 0.5 * (p.love_weber + p.love_weber.transpose());
      const Mat3& c = p.cross_section;
      fmt::print(f, "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", spheres.id[s], x.x(), x.y(),
                 x.z(), v.x(), v.y(), v.z(), spheres.radius[s], lw(0, 0), lw(1, 1), lw(2, 2), lw(0, 1), lw(1, 2), lw(2, 0),
                 c(0, 0), c(0, 1), c(0, 2), c(1, 0), c(1, 1), c(1, 2), c(2, 0), c(2, 1), c(2, 2));
    }
  }
}

}  // namespace

void write_particles_csv(const std::filesystem::path& dir, const Simulation& sim, const SynchronisedState& state) {
  write_file_atomically(dir / "particles.csv", [&](std::FILE* f) { write_rows(f, sim, state); });
}

}  // namespace gfem
