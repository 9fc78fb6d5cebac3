# The libFuzzer target for the scenario parser (clang only; bench/fuzz_parser.sh).
add_executable(gfem_fuzz_scenario_parser scenario_parser_fuzz.cpp)
target_link_libraries(gfem_fuzz_scenario_parser PRIVATE gfem::scenarios)
target_link_options(gfem_fuzz_scenario_parser PRIVATE -fsanitize=fuzzer)
