# Scenario files (TOML) and the code that turns one into a model.
# Every .cpp of the folder (one concept per file; new files join by being there).
file(GLOB scenarios_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(gfem_scenarios ${scenarios_sources})
add_library(gfem::scenarios ALIAS gfem_scenarios)
if(GFEM_FUZZ)
  # Header-only toml++ (its default without TOML_HEADER_ONLY=0), so that the
  # fuzzer instruments the TOML parser too; Debian's shared build is not.
  target_link_libraries(gfem_scenarios PUBLIC gfem::solver fmt::fmt ZLIB::ZLIB)
else()
  target_link_libraries(gfem_scenarios PUBLIC gfem::solver tomlplusplus::tomlplusplus fmt::fmt ZLIB::ZLIB)
endif()
# VTK only inside mesh_import.cpp, hence PRIVATE: no target of ours sees its
# headers, and linking gfem_scenarios (static) still pulls its libraries in.
target_link_libraries(gfem_scenarios PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy
                                             VTK::IOGeometry)
# VTK 9.1's vtkSMPTools.h declares constructors with template-ids, which
# C++20 no longer accepts; the one file that includes it is C++17.
set_source_files_properties(vtk_serial.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
# Gmsh's C++ SDK (Debian libgmsh-dev) meshes cylinders and spheres and reads
# .msh files, inside a module of its own (scenarios/gmsh/), which
# gmsh_backend.cpp loads on first use: linked into gfem, Gmsh's 60 libraries
# would add 0.35 s to every start of every gfem process.
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(gfem_gmsh MODULE gmsh/gmsh_module.cpp)
target_include_directories(gfem_gmsh PRIVATE ${PROJECT_SOURCE_DIR} ${GMSH_INCLUDE_DIR})
target_link_libraries(gfem_gmsh PRIVATE ${GMSH_LIBRARY} fmt::fmt Eigen3::Eigen)
add_dependencies(gfem_scenarios gfem_gmsh)
# On gmsh_backend.cpp alone: an absolute path on every file's compile line
# would keep a compiler cache from reusing their objects across clones.
set_property(SOURCE gmsh_backend.cpp APPEND PROPERTY COMPILE_DEFINITIONS GFEM_GMSH_MODULE="$<TARGET_FILE:gfem_gmsh>")
target_link_libraries(gfem_scenarios PRIVATE ${CMAKE_DL_LIBS})
