# The libFuzzer targets (clang only; bench/fuzz.sh): the scenario parser and
# the mesh readers.
add_executable(gfem_fuzz_scenario_parser scenario_parser_fuzz.cpp)
target_link_libraries(gfem_fuzz_scenario_parser PRIVATE gfem::scenarios)
target_link_options(gfem_fuzz_scenario_parser PRIVATE -fsanitize=fuzzer)

add_executable(gfem_fuzz_mesh_readers mesh_reader_fuzz.cpp)
target_link_libraries(gfem_fuzz_mesh_readers PRIVATE gfem::scenarios)
target_link_options(gfem_fuzz_mesh_readers PRIVATE -fsanitize=fuzzer)
