# Catch2 tests: unit, validation against published numbers, determinism.
include(Catch)
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(gfem_tests main.cpp support/paths.cpp ${test_sources})
target_link_libraries(gfem_tests PRIVATE gfem::scenarios gfem::tasks Catch2::Catch2)
if(GFEM_RENDER)
  # tests/render/: the render library's tests, which read its files back
  # with VTK's own readers.
  file(GLOB render_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/test_*.cpp)
  target_sources(gfem_tests PRIVATE ${render_test_sources})
  target_link_libraries(gfem_tests PRIVATE gfem::render VTK::IOXML VTK::CommonDataModel VTK::CommonCore)
endif()
# End-to-end tests run the real program. Its path and the repository's are
# compiled into support/paths.cpp alone (support/paths.hpp says why).
set_property(SOURCE support/paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             GFEM_EXECUTABLE="$<TARGET_FILE:gfem>" GFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(gfem_tests gfem)
catch_discover_tests(gfem_tests)
# GCC 12 warns inside libstdc++'s <regex> as Catch2's main instantiates it
# (a false positive, seen under the sanitizers' -O1); not our code.
set_source_files_properties(main.cpp render/test_frame_output.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
