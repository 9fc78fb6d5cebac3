# Physics kernels and the model: no threads, nothing else of ours.
# Every .cpp of the folder (one concept per file; new files join by being there).
file(GLOB_RECURSE solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gfem_solver ${solver_sources})
add_library(gfem::solver ALIAS gfem_solver)
target_include_directories(gfem_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gfem_solver PUBLIC Eigen3::Eigen PRIVATE Spectra::Spectra fmt::fmt ${CHOLMOD_LIBRARY})
target_include_directories(gfem_solver PRIVATE ${CHOLMOD_INCLUDE_DIR})
# The kernels never read errno: without it std::sqrt is one instruction,
# which the shell kernel's lanes (solver/lanes.hpp) and the contact law need
# to vectorise and to skip a branch per root.
target_compile_options(gfem_solver PRIVATE -fno-math-errno)
