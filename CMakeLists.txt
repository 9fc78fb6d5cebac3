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
option(GFEM_FUZZ "Build the libFuzzer targets (clang; see bench/fuzz_parser.sh)" OFF)
set(GFEM_SANITIZE "" CACHE STRING
    "Sanitizers to build with: empty, 'address,undefined' or 'thread'")

add_compile_options(-Wall -Wextra -Wpedantic)
if(GFEM_SANITIZE)
  add_compile_options(-fsanitize=${GFEM_SANITIZE} -fno-omit-frame-pointer -g)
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
find_package(TBB REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(ZLIB REQUIRED)
# Mesh import (scenarios/mesh_import.cpp) only. The modules must be named:
# without COMPONENTS, Debian 12's VTK config looks for every module's
# dependencies, Qt5 among them, which libvtk9-dev does not install, and
# reports VTK as not found. With these five it configures without a warning.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOLegacy IOGeometry)

add_subdirectory(solver)
add_subdirectory(tasks)
add_subdirectory(scenarios)
add_subdirectory(app)

if(GFEM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(GFEM_BUILD_TESTS)
  find_package(Catch2 2.13 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
