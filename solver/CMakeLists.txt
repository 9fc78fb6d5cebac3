# Physics kernels and the model: no threads, nothing else of ours.
# Every .cpp of the folder (one concept per file; new files join by being there).
file(GLOB solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gfem_solver ${solver_sources})
add_library(gfem::solver ALIAS gfem_solver)
target_include_directories(gfem_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gfem_solver PUBLIC Eigen3::Eigen)
