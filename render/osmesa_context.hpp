#pragma once
// An OpenGL 3.2+ core context in CPU memory (Mesa's OSMesa, llvmpipe), for
// VTK to draw into on a machine with no display and no GPU.
//
// Debian's VTK 9.1 is built for X only. It loads OpenGL through GLEW, and
// GLEW asks GLX for entry points and for a display, a version and an
// extension string. This library defines those GLX functions itself: entry
// points are answered by OSMesaGetProcAddress, the display, version and
// extension string by harmless stand-ins, so GLEW initialises and VTK draws
// without an X server. The program must export the definitions
// (gfem::render's link options do), so that GLEW binds to them rather than
// to libGLX's.
#include <cstdint>
#include <vector>

namespace gfem::render {

class OsmesaContext {
 public:
  // Throws std::runtime_error when Mesa cannot make the context.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes the context current on the calling thread (VTK draws on one thread).
  void make_current();
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void* context_ = nullptr;  // OSMesaContext
  int width_, height_;
  std::vector<std::uint8_t> pixels_;  // RGBA, the default framebuffer
};

}  // namespace gfem::render
