# The gfem command line program.
add_executable(gfem main.cpp frame_output.cpp mesh_command.cpp movie.cpp progress.cpp render_command.cpp static_run.cpp modal_run.cpp)
target_link_libraries(gfem PRIVATE gfem::scenarios gfem::tasks CLI11::CLI11 fmt::fmt)
if(GFEM_RENDER)
  # render_command.cpp reads VTK files through headers that name VTK types.
  target_link_libraries(gfem PRIVATE gfem::render VTK::CommonCore VTK::CommonDataModel)
  target_compile_definitions(gfem PRIVATE GFEM_WITH_RENDER)
endif()
