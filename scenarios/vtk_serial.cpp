#include "scenarios/vtk_serial.hpp"

#include <vtkSMPTools.h>

#include <stdexcept>

namespace gfem {

void keep_vtk_on_calling_thread() {
  // Once per process (a function-local static is initialised once, thread-safely).
  static const bool sequential = vtkSMPTools::SetBackend("Sequential");
  if (!sequential) throw std::runtime_error("VTK has no sequential SMP backend");
}

}  // namespace gfem
