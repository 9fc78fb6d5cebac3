# Scenario files (TOML) and the code that turns one into a model.
add_library(gfem_scenarios
  scenario_checks.cpp
  scenario_parser.cpp
  sphere_lattice.cpp
  toml_guard.cpp
  toml_reader.cpp
)
add_library(gfem::scenarios ALIAS gfem_scenarios)
if(GFEM_FUZZ)
  # Header-only toml++ (its default without TOML_HEADER_ONLY=0), so that the
  # fuzzer instruments the TOML parser too; Debian's shared build is not.
  target_link_libraries(gfem_scenarios PUBLIC gfem::solver fmt::fmt ZLIB::ZLIB)
else()
  target_link_libraries(gfem_scenarios PUBLIC gfem::solver tomlplusplus::tomlplusplus fmt::fmt ZLIB::ZLIB)
endif()
