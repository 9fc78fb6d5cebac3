#include "app/modal_run.hpp"

#include <fmt/format.h>

#include <iostream>
#include <stdexcept>

#include "tasks/modal_analysis.hpp"
#include "tasks/output_lock.hpp"

#ifdef GFEM_WITH_RENDER
#include "render/mode_shape_files.hpp"
#endif

namespace gfem {

namespace {
constexpr int kExitBadInput = 2, kExitRunFailed = 3;
}

int run_modal(const std::string& file, const Scenario& s, const std::filesystem::path& dir) {
#ifdef GFEM_WITH_RENDER
  const render::VtkModeShapes vtk_shapes;
  const ModeShapeWriter* shapes = &vtk_shapes;
#else
  const ModeShapeWriter* shapes = nullptr;
#endif
  try {
    const ModalRunSummary summary =
        run_modal_analysis(s.model, ModalRequest{s.analysis.modes, s.analysis.shift_hz}, dir, std::cout, shapes);
    fmt::print("analysis: modal\nmodes: {}\nsolve_s: {:.3f}\noutput: {}\n", summary.analysis.modes.omega_squared.size(),
               summary.solve_seconds, dir.string());
    return 0;
  } catch (const ModalSolveError& e) {
    fmt::print(stderr, "{}: error: modal analysis failed: {}\n", file, e.what());
    return kExitRunFailed;
  } catch (const std::invalid_argument& e) {  // a degenerate element: the mesh is wrong
    fmt::print(stderr, "{}: error: modal analysis: {}\n", file, e.what());
    return kExitBadInput;
  } catch (const OutputLockError&) {
    throw;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "{}: error: modal analysis failed: {}\n", file, e.what());
    return kExitRunFailed;
  }
}

}  // namespace gfem
