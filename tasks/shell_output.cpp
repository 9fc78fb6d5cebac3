#include "tasks/shell_output.hpp"

#include <fmt/format.h>

#include "solver/elements/shell_quad.hpp"
#include "tasks/atomic_file.hpp"

namespace gfem {

void write_shells_csv(const std::filesystem::path& dir, const Simulation& sim) {
  const Model& model = sim.model();
  if (model.shells.size() == 0) return;
  write_file_atomically(dir / "shells.csv", [&](std::FILE* f) {
    fmt::print(f, "element,cx,cy,cz,nxx,nyy,nxy,mxx,myy,mxy,von_mises_bottom_pa,von_mises_middle_pa,von_mises_top_pa\n");
    for (std::size_t e = 0; e < model.shells.size(); ++e) {
      Vec3 centroid = Vec3::Zero();
      for (const std::uint32_t v : model.shells.nodes[e]) centroid += 0.25 * model.nodes.position[v];
      const ShellStress s = shell_stress(model.shells, e, model.materials);
      fmt::print(f, "{},{},{},{},{},{},{},{},{},{},{},{},{}\n", e, centroid.x(), centroid.y(), centroid.z(),
                 s.membrane[0], s.membrane[1], s.membrane[2], s.bending[0], s.bending[1], s.bending[2],
                 s.von_mises[0], s.von_mises[1], s.von_mises[2]);
    }
  });
}

}  // namespace gfem
