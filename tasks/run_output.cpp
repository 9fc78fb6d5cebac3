#include "tasks/run_output.hpp"

#include "tasks/shell_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "tasks/particle_output.hpp"

namespace gfem {

namespace {
std::FILE* open_for_writing(const std::filesystem::path& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
  return f;
}
}  // namespace

RunOutput::RunOutput(const std::filesystem::path& dir, std::vector<std::uint32_t> probed_spheres, CensusPlan census,
                     bool has_shells, const std::vector<std::uint64_t>& resume_bytes)
    : probed_(std::move(probed_spheres)),
      census_(std::move(census)),
      census_columns_(!census_.regions.empty() || census_.has_domain),
      shell_columns_(has_shells),
      dir_(dir) {
  std::filesystem::create_directories(dir);
  const bool resuming = resume_bytes.size() == probed_.size() + 1;
  if (!resuming) {  // a fresh run that fails must not leave an older run's tables
    std::error_code ignored;
    std::filesystem::remove(dir / "particles.csv", ignored);
    std::filesystem::remove(dir / "particles.csv.tmp", ignored);
    std::filesystem::remove(dir / "shells.csv", ignored);
    std::filesystem::remove(dir / "shells.csv.tmp", ignored);
  }
  auto open = [&](const std::filesystem::path& path, std::size_t index, const char* header) {
    std::error_code ec;
    if (resuming && std::filesystem::file_size(path, ec) >= resume_bytes[index] && !ec) {
      std::filesystem::resize_file(path, resume_bytes[index]);
      std::FILE* f = std::fopen(path.c_str(), "a");
      if (!f) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
      return File(f);
    }
    File f(open_for_writing(path));
    fmt::print(f.get(), "{}", header);
    return f;
  };
  std::string header = "t,kinetic_translational,kinetic_rotational,potential,contact_elastic,contacts";
  if (census_columns_) {
    for (const Region& r : census_.regions) header += ",in_" + r.name;
    header += ",elsewhere,lost";
  }
  if (shell_columns_) header += ",max_von_mises_pa,max_von_mises_element";
  header += "\n";
  series_ = open(dir / "series.csv", 0, header.c_str());
  for (std::size_t k = 0; k < probed_.size(); ++k)
    probes_.push_back(open(dir / fmt::format("probe_{}.csv", probed_[k]), k + 1, "t,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz\n"));
}

RunOutput::~RunOutput() = default;

void RunOutput::write_rows(const Simulation& sim) {
  sim.synchronised(state_);
  const double t = sim.time() - sim.dt();  // the synchronised state is that of step n
  const Energies e = sim.energies(state_);
  fmt::print(series_.get(), "{},{},{},{},{},{}", t, e.kinetic_translational, e.kinetic_rotational, e.potential,
             e.contact_elastic, sim.touching_contacts());
  if (census_columns_) {
    const Census c = take_census(census_, sim.model(), state_.position);
    for (const std::uint32_t count : c.in_region) fmt::print(series_.get(), ",{}", count);
    fmt::print(series_.get(), ",{},{}", c.elsewhere, c.lost);
  }
  if (shell_columns_) {
    // Resultants of step n, on the geometry of step n: the same instant.
    const LargestShellStress s = largest_shell_stress(sim.model());
    fmt::print(series_.get(), ",{},{}", s.von_mises, s.element);
  }
  fmt::print(series_.get(), "\n");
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
  bool ok = std::fflush(series_.get()) == 0 && !std::ferror(series_.get());
  for (auto& f : probes_) ok = std::fflush(f.get()) == 0 && !std::ferror(f.get()) && ok;
  if (!ok)
    throw std::runtime_error(fmt::format("cannot write series.csv or a probe_*.csv file in {}: {}", dir_.string(),
                                         std::strerror(errno != 0 ? errno : EIO)));
}

void RunOutput::write_particles(const Simulation& sim) {
  sim.synchronised(state_);
  write_particles_csv(dir_, sim, state_);
  write_shells_csv(dir_, sim);
}

std::vector<std::uint64_t> RunOutput::bytes_written() const {
  std::vector<std::uint64_t> bytes{static_cast<std::uint64_t>(std::ftell(series_.get()))};
  for (const auto& f : probes_) bytes.push_back(static_cast<std::uint64_t>(std::ftell(f.get())));
  return bytes;
}

}  // namespace gfem
