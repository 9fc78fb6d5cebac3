cmake_minimum_required(VERSION 3.25)
project(gfem VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GFEM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(GFEM_RENDER "Build PNG frames (OSMesa + VTK) and VTK XML output (render/)" ON)
option(GFEM_FUZZ "Build the libFuzzer targets (clang; see bench/fuzz.sh)" OFF)
set(GFEM_SANITIZE "" CACHE STRING
    "Sanitizers to build with: empty, 'address,undefined' or 'thread'")

add_compile_options(-Wall -Wextra -Wpedantic)
# A switch over an enum without a case for every enumerator (and no default)
# is an error: adding a contact law, say, stops the build at every place
# that must handle it (solver/contact/contact_law_table.hpp).
add_compile_options(-Werror=switch)
if(GFEM_SANITIZE)
  # -O1 and line tables only (-g1, enough for the reports' file:line): with
  # -O2 -g a test file took 2.2 times as long to compile under ASan + UBSan
  # (139 s against 64 s of CPU for tests/test_tet_kernel.cpp), and compiling
  # was most of CI's time. These come after the build type's flags and win.
  add_compile_options(-fsanitize=${GFEM_SANITIZE} -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=${GFEM_SANITIZE})
  if(GFEM_SANITIZE MATCHES "undefined")
    # oneTBB's flow graph destroys each task, then frees it through its static
    # type (_flow_graph_impl.h, destruct_and_deallocate), which the vptr check
    # reports; runtime suppressions do not reach it. gfem itself has no
    # polymorphic downcasts, so the check is off.
    add_compile_options(-fno-sanitize=vptr)
    add_link_options(-fno-sanitize=vptr)
  endif()
endif()

if(GFEM_FUZZ)
  # Every library of ours, and toml++ compiled header-only into them, carries
  # the fuzzer's coverage instrumentation and the sanitizers.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Header-only eigensolvers on Eigen (Debian libspectra-dev): the modal analysis.
find_package(Spectra 1.0 REQUIRED)
find_package(TBB REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(ZLIB REQUIRED)
# CHOLMOD (SuiteSparse, Debian libsuitesparse-dev) for the static analysis's
# sparse Cholesky; Debian ships no CMake package for it.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
# Mesh import (scenarios/mesh_import.cpp) only. The modules must be named:
# without COMPONENTS, Debian 12's VTK config looks for every module's
# dependencies, Qt5 among them, which libvtk9-dev does not install, and
# reports VTK as not found. With these five it configures without a warning.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOLegacy IOGeometry)
if(GFEM_RENDER)
  # Debian's VTK::mpi target links MPI::MPI_C, which must exist first.
  find_package(MPI COMPONENTS C)
  set(GFEM_RENDER_VTK_MODULES VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::CommonExecutionModel
      VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation VTK::IOImage
      VTK::IOXML VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContext2D VTK::RenderingContextOpenGL2
      VTK::InteractionStyle)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonSystem CommonExecutionModel
               RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation IOImage IOXML ChartsCore
               ViewsContext2D RenderingContext2D RenderingContextOpenGL2 InteractionStyle)
  find_library(GFEM_OSMESA_LIBRARY OSMesa)
  find_path(GFEM_OSMESA_INCLUDE GL/osmesa.h)
  if(NOT GFEM_OSMESA_LIBRARY OR NOT GFEM_OSMESA_INCLUDE)
    message(FATAL_ERROR "GFEM_RENDER needs OSMesa (Debian: libosmesa6-dev; tools/gfem.sh installs it), "
                        "or configure with -DGFEM_RENDER=OFF")
  endif()
  add_library(OSMesa::OSMesa UNKNOWN IMPORTED)
  set_target_properties(OSMesa::OSMesa PROPERTIES IMPORTED_LOCATION ${GFEM_OSMESA_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${GFEM_OSMESA_INCLUDE})
endif()

add_subdirectory(solver)
add_subdirectory(tasks)
add_subdirectory(scenarios)
if(GFEM_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(app)

if(GFEM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(GFEM_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
