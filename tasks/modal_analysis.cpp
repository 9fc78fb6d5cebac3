#include "tasks/modal_analysis.hpp"

#include <chrono>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "tasks/atomic_file.hpp"
#include "tasks/output_folder.hpp"
#include "tasks/output_lock.hpp"

namespace gfem {

namespace {

// A mode counts as mostly rotation above this share of its modal mass: a
// shell bending mode carries (A k^2 / 8) / (1 + A k^2 / 8) of it in the
// lumped rotary inertia (a few % on a mesh that resolves it), a corner
// drilling mode nearly all (docs/shells.md, "Modal analysis").
constexpr double kMostlyRotation = 0.5;

double fraction_of(double part, double whole) { return whole > 0.0 ? part / whole : 0.0; }

void print_table(std::ostream& report, const ModalAnalysis& a, double seconds) {
  const Eigen::Index modes = a.modes.omega_squared.size();
  fmt::print(report, "modal analysis: {} modes of {} unknowns in {:.3f} s ({})\n", modes, a.dofs.count(), seconds,
             a.modes.method);
  fmt::print(report, "{:>5} {:>14} {:>14} {:>22} {:>22} {:>22}\n", "mode", "frequency_hz", "omega_rad_s",
             "effective mass x", "y", "z");
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index k = 0; k < modes; ++k) {
    fmt::print(report, "{:>5} {:>14.6g} {:>14.6g}", k + 1, signed_frequency_hz(a.modes.omega_squared[k]),
               signed_omega_rad_s(a.modes.omega_squared[k]));
    for (int d = 0; d < 3; ++d) {
      const double mass = a.participation(k, d) * a.participation(k, d);
      sum[d] += mass;
      fmt::print(report, " {:>12.5g} kg {:>5.1f} %", mass, 100.0 * fraction_of(mass, a.mobile_mass[d]));
    }
    fmt::print(report, "\n");
  }
  fmt::print(report, "sum of the effective masses: x {:.5g} kg ({:.1f} %), y {:.5g} kg ({:.1f} %), z {:.5g} kg "
             "({:.1f} %) of the mass that moves along each ({:.5g}, {:.5g}, {:.5g} kg; elements' nodes {:.5g} kg)\n",
             sum[0], 100.0 * fraction_of(sum[0], a.mobile_mass[0]), sum[1], 100.0 * fraction_of(sum[1], a.mobile_mass[1]),
             sum[2], 100.0 * fraction_of(sum[2], a.mobile_mass[2]), a.mobile_mass[0], a.mobile_mass[1],
             a.mobile_mass[2], a.element_mass_kg);
  for (Eigen::Index k = 0; k < modes; ++k)
    if (a.rotational_share[k] > kMostlyRotation)
      fmt::print(report, "warning: mode {} has {:.0f} % of its modal mass in rotations: a spurious corner drilling "
                 "mode of the shells, or a mesh too coarse for it (docs/shells.md, \"Modal analysis\")\n",
                 k + 1, 100.0 * a.rotational_share[k]);
}

}  // namespace

std::string modes_csv_text(const ModalAnalysis& a) {
  std::string text =
      "mode,frequency_hz,omega_rad_s,effective_mass_x_kg,effective_mass_y_kg,effective_mass_z_kg,"
      "effective_mass_x_fraction,effective_mass_y_fraction,effective_mass_z_fraction,rotational_share\n";
  for (Eigen::Index k = 0; k < a.modes.omega_squared.size(); ++k) {
    const Eigen::Vector3d mass = a.participation.row(k).cwiseAbs2().transpose();
    text += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", k + 1, signed_frequency_hz(a.modes.omega_squared[k]),
                        signed_omega_rad_s(a.modes.omega_squared[k]), mass[0], mass[1], mass[2],
                        fraction_of(mass[0], a.mobile_mass[0]), fraction_of(mass[1], a.mobile_mass[1]),
                        fraction_of(mass[2], a.mobile_mass[2]), a.rotational_share[k]);
  }
  return text;
}

ModalRunSummary run_modal_analysis(const Model& model, const ModalRequest& request,
                                   const std::filesystem::path& out_dir, std::ostream& report,
                                   const ModeShapeWriter* shapes) {
  const OutputLock lock(out_dir);  // before anything: a second run into the folder stops here
  const auto start = std::chrono::steady_clock::now();
  ModalRunSummary summary{modal_analysis(model, request), 0.0};
  summary.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  FolderPlan plan{out_dir, {kModesCsvName}, {}};
  const auto modes = static_cast<std::size_t>(summary.analysis.modes.omega_squared.size());
  if (shapes) {
    const std::vector<std::string> shape_files = shapes->file_names(model, modes);
    plan.files.insert(plan.files.end(), shape_files.begin(), shape_files.end());
  }
  prepare_fresh_output_folder(plan);
  const std::string csv = modes_csv_text(summary.analysis);
  write_file_atomically(out_dir / kModesCsvName, [&](std::FILE* f) { std::fputs(csv.c_str(), f); });
  if (shapes) shapes->write(out_dir, model, summary.analysis);
  print_table(report, summary.analysis, summary.solve_seconds);
  return summary;
}

}  // namespace gfem
