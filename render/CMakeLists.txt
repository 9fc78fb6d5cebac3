# Off-screen frames (OSMesa + VTK), VTK XML files for ParaView, run plots.
# Every .cpp of the folder (one concept per file).
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gfem_render ${render_sources})
add_library(gfem::render ALIAS gfem_render)
target_link_libraries(gfem_render PUBLIC gfem::scenarios gfem::tasks fmt::fmt)
# OSMesa ahead of VTK, so that OpenGL names resolve to Mesa's.
target_link_libraries(gfem_render PRIVATE OSMesa::OSMesa ${GFEM_RENDER_VTK_MODULES})
vtk_module_autoinit(TARGETS gfem_render MODULES ${GFEM_RENDER_VTK_MODULES})
# render/osmesa_context.cpp defines the GLX functions GLEW asks for; every
# program that links gfem::render must export them so that GLEW (loaded by
# VTK) binds to them and not to libGLX's.
target_link_options(gfem_render INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB,--export-dynamic-symbol=glXGetProcAddress"
  "LINKER:--export-dynamic-symbol=glXGetCurrentDisplay,--export-dynamic-symbol=glXQueryVersion"
  "LINKER:--export-dynamic-symbol=glXGetClientString")
