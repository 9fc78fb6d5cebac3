#pragma once
// VTK's own parallel loops (vtkSMPTools; oneTBB in Debian's build) would run
// on the oneTBB workers of the step graph, competing with the physics that a
// frame must never slow down (docs/architecture.md rule 7), and oneTBB waits
// entered from VTK's uninstrumented code are races to ThreadSanitizer. gfem
// keeps VTK's work on the thread that calls it: every entry point that
// drives VTK (the mesh readers here, render/'s writers and renderers) calls
// this first.
// Idempotent and cheap after the first call.
namespace gfem {

void keep_vtk_on_calling_thread();

}  // namespace gfem
