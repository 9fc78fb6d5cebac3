# The gfem command line program.
add_executable(gfem main.cpp progress.cpp)
target_link_libraries(gfem PRIVATE gfem::scenarios gfem::tasks CLI11::CLI11 fmt::fmt)
