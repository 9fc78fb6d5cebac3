# Physics kernels and the model: no threads, nothing else of ours.
add_library(gfem_solver
  cell_grid.cpp
  central_difference.cpp
  contact_forces.cpp
  contact_law.cpp
  energy.cpp
  node_incidence.cpp
  pair_detection.cpp
  pair_list.cpp
  restitution.cpp
  state_hash.cpp
)
add_library(gfem::solver ALIAS gfem_solver)
target_include_directories(gfem_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(gfem_solver PUBLIC Eigen3::Eigen)
