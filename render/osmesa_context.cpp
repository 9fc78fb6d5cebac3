#include "render/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <cstring>
#include <stdexcept>
#include <string>

// The GLX functions GLEW asks for (see the header). Exported from the
// program by the link options of gfem::render.
extern "C" {
using GlxFunction = void (*)();

void* glXGetCurrentDisplay() {
  static int stand_in_display;  // never dereferenced: GLEW only checks for null
  return &stand_in_display;
}
int glXQueryVersion(void*, int* major, int* minor) {
  if (major) *major = 1;
  if (minor) *minor = 4;
  return 1;
}
const char* glXGetClientString(void*, int) { return ""; }

GlxFunction glXGetProcAddressARB(const unsigned char* name) {
  const char* n = reinterpret_cast<const char*>(name);
  if (std::strcmp(n, "glXGetCurrentDisplay") == 0) return reinterpret_cast<GlxFunction>(&glXGetCurrentDisplay);
  if (std::strcmp(n, "glXQueryVersion") == 0) return reinterpret_cast<GlxFunction>(&glXQueryVersion);
  if (std::strcmp(n, "glXGetClientString") == 0) return reinterpret_cast<GlxFunction>(&glXGetClientString);
  if (std::strncmp(n, "glX", 3) == 0) return nullptr;  // no other GLX: VTK never opens an X window here
  return reinterpret_cast<GlxFunction>(OSMesaGetProcAddress(n));
}
GlxFunction glXGetProcAddress(const unsigned char* name) { return glXGetProcAddressARB(name); }
}

namespace gfem::render {

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width), height_(height), pixels_(static_cast<std::size_t>(width) * height * 4) {
  if (width <= 0 || height <= 0) throw std::runtime_error("frame size must be positive");
  const int attributes[] = {OSMESA_FORMAT,         OSMESA_RGBA,         OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE,        OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 2,            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_) throw std::runtime_error("OSMesa could not create an OpenGL 3.2 core context");
}

OsmesaContext::~OsmesaContext() { OSMesaDestroyContext(static_cast<OSMesaContext>(context_)); }

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), pixels_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesa could not make its context current");
}

}  // namespace gfem::render
