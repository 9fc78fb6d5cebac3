#include "tasks/run_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <stdexcept>

namespace gfem {

namespace {
std::FILE* open_for_writing(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
  return f;
}
}  // namespace

RunOutput::RunOutput(const std::filesystem::path& dir, std::vector<std::uint32_t> probed_spheres)
    : probed_(std::move(probed_spheres)) {
  std::filesystem::create_directories(dir);
  series_.reset(open_for_writing(dir / "series.csv"));
  fmt::print(series_.get(), "t,kinetic_translational,kinetic_rotational,potential,contact_elastic,contacts\n");
  for (const std::uint32_t id : probed_) {
    probes_.emplace_back(open_for_writing(dir / fmt::format("probe_{}.csv", id)));
    fmt::print(probes_.back().get(), "t,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz\n");
  }
}

RunOutput::~RunOutput() = default;

void RunOutput::write_rows(const Simulation& sim) {
  sim.synchronised(state_);
  const double t = sim.time() - sim.dt();  // the synchronised state is that of step n
  const Energies e = sim.energies(state_);
  fmt::print(series_.get(), "{},{},{},{},{},{}\n", t, e.kinetic_translational, e.kinetic_rotational,
             e.potential, e.contact_elastic, sim.touching_contacts());
  const auto& nodes = sim.model().nodes;
  for (std::size_t k = 0; k < probed_.size(); ++k) {
    const std::uint32_t node = sim.model().spheres.node[probed_[k]];
    const Vec3& x = state_.position[node];
    const Vec3& v = state_.velocity[node];
    const Vec3& w = state_.angular_velocity[node];
    const Vec3& f = nodes.contact_force[node];
    fmt::print(probes_[k].get(), "{},{},{},{},{},{},{},{},{},{},{},{},{}\n", t, x.x(), x.y(), x.z(), v.x(),
               v.y(), v.z(), w.x(), w.y(), w.z(), f.x(), f.y(), f.z());
  }
}

void RunOutput::flush() {
  std::fflush(series_.get());
  for (auto& f : probes_) std::fflush(f.get());
}

}  // namespace gfem
