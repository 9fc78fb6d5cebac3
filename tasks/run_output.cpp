#include "tasks/run_output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "tasks/particle_output.hpp"
#include "tasks/element_output.hpp"
#include "tasks/node_output.hpp"

namespace gfem {

std::vector<std::string> RunOutput::row_file_names(const std::vector<std::uint32_t>& probed_spheres) {
  std::vector<std::string> names{"series.csv"};
  for (const std::uint32_t id : probed_spheres) names.push_back(fmt::format("probe_{}.csv", id));
  return names;
}

std::vector<std::string> RunOutput::file_names(const std::vector<std::uint32_t>& probed_spheres,
                                               const ElementCounts& elements) {
  std::vector<std::string> names = row_file_names(probed_spheres);
  names.push_back("particles.csv");
  bool any_elements = false;
  for_each_element_kind([&]<class Kind>() {
    if (elements[kind_index<Kind>] > 0) names.emplace_back(Kind::csv_file);
    any_elements = any_elements || elements[kind_index<Kind>] > 0;
  });
  if (any_elements) names.emplace_back(kNodeTableName);
  return names;
}

RunOutput::RunOutput(const std::filesystem::path& dir, std::vector<std::uint32_t> probed_spheres, CensusPlan census,
                     const ElementCounts& elements, const std::vector<std::uint64_t>& resume_bytes)
    : probed_(std::move(probed_spheres)),
      census_(std::move(census)),
      census_columns_(!census_.regions.empty() || census_.has_domain),
      elements_(elements),
      dir_(dir) {
  std::filesystem::create_directories(dir);
  const bool resuming = resume_bytes.size() == probed_.size() + 1;
  const std::vector<std::string> names = row_file_names(probed_);
  auto open = [&](std::size_t index, const std::string& header) {
    return std::make_unique<RowFile>(dir / names[index], header, resuming ? &resume_bytes[index] : nullptr);
  };
  std::string header = "t,kinetic_translational,kinetic_rotational,potential,contact_elastic,contacts";
  if (census_columns_) {
    for (const Region& r : census_.regions) header += ",in_" + r.name;
    header += ",elsewhere,lost";
  }
  for_each_element_kind([&]<class Kind>() {
    if (elements_[kind_index<Kind>] > 0) (header += ',') += Kind::series_columns;
  });
  header += "\n";
  series_ = open(0, header);
  for (std::size_t k = 0; k < probed_.size(); ++k) probes_.push_back(open(k + 1, "t,x,y,z,vx,vy,vz,wx,wy,wz,fx,fy,fz\n"));
}

RunOutput::~RunOutput() = default;

void RunOutput::write_rows(const Simulation& sim) {
  sim.synchronised(state_);
  const double t = sim.time() - sim.dt();  // the synchronised state is that of step n
  const Energies e = sim.energies(state_);
  std::string& row = series_->row();
  fmt::format_to(std::back_inserter(row), "{},{},{},{},{},{}", t, e.kinetic_translational, e.kinetic_rotational, e.potential,
             e.contact_elastic, sim.touching_contacts());
  if (census_columns_) {
    const Census c = take_census(census_, sim.model(), state_.position);
    for (const std::uint32_t count : c.in_region) fmt::format_to(std::back_inserter(row), ",{}", count);
    fmt::format_to(std::back_inserter(row), ",{},{}", c.elsewhere, c.lost);
  }
  if (std::any_of(elements_.begin(), elements_.end(), [](std::size_t n) { return n > 0; })) {
    // The elements' stress of step n, on the geometry of step n: the same instant.
    const auto largest = largest_element_stress(sim.model());
    for (std::size_t k = 0; k < kElementKindCount; ++k)
      if (elements_[k] > 0) fmt::format_to(std::back_inserter(row), ",{},{}", largest[k].von_mises, largest[k].element);
  }
  row += '\n';
  series_->end_row();
  const auto& nodes = sim.model().nodes;
  for (std::size_t k = 0; k < probed_.size(); ++k) {
    const std::uint32_t node = sim.model().spheres.node[probed_[k]];
    const Vec3& x = state_.position[node];
    const Vec3& v = state_.velocity[node];
    const Vec3& w = state_.angular_velocity[node];
    const Vec3& f = nodes.contact_force[node];
    fmt::format_to(std::back_inserter(probes_[k]->row()), "{},{},{},{},{},{},{},{},{},{},{},{},{}\n", t, x.x(), x.y(),
                   x.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z(), f.x(), f.y(), f.z());
    probes_[k]->end_row();
  }
}

void RunOutput::flush() {
  series_->flush();
  for (auto& f : probes_) f->flush();
}

void RunOutput::write_particles(const Simulation& sim) {
  sim.synchronised(state_);
  write_particles_csv(dir_, sim, state_);
  write_element_tables(dir_, sim);
  if (reference_positions_.size() == sim.model().nodes.size())
    write_node_table(dir_, sim.model(), dynamic_node_results(sim.model(), state_.position, reference_positions_));
}

std::vector<std::uint64_t> RunOutput::bytes_written() const {
  std::vector<std::uint64_t> bytes{series_->bytes_written()};
  for (const auto& f : probes_) bytes.push_back(f->bytes_written());
  return bytes;
}

}  // namespace gfem
