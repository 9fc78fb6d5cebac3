#include "tasks/element_output.hpp"

#include <fmt/format.h>

#include "tasks/atomic_file.hpp"

namespace gfem {

namespace {
template <class Kind>
void write_element_table(const std::filesystem::path& dir, const Model& model) {
  const auto& arrays = model.elements.of<Kind>();
  if (arrays.size() == 0) return;
  write_file_atomically(dir / Kind::csv_file, [&](std::FILE* f) {
    fmt::print(f, "element,cx,cy,cz,{}\n", Kind::csv_header);
    for (std::size_t e = 0; e < arrays.size(); ++e) {
      Vec3 centroid = Vec3::Zero();
      for (const std::uint32_t v : arrays.nodes[e]) centroid += (1.0 / Kind::corners) * model.nodes.position[v];
      fmt::print(f, "{},{},{},{}", e, centroid.x(), centroid.y(), centroid.z());
      for (const double value : Kind::csv_values(arrays, e, model.materials)) fmt::print(f, ",{}", value);
      fmt::print(f, "\n");
    }
  });
}
}  // namespace

void write_element_tables(const std::filesystem::path& dir, const Simulation& sim) {
  write_element_tables(dir, sim.model());
}

void write_element_tables(const std::filesystem::path& dir, const Model& model) {
  for_each_element_kind([&]<class Kind>() { write_element_table<Kind>(dir, model); });
}

}  // namespace gfem
