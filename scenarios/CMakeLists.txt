# Scenario files (TOML) and the code that turns one into a model.
add_library(gfem_scenarios
  scenario_checks.cpp
  scenario_parser.cpp
  sphere_lattice.cpp
  toml_reader.cpp
)
add_library(gfem::scenarios ALIAS gfem_scenarios)
target_link_libraries(gfem_scenarios PUBLIC gfem::solver tomlplusplus::tomlplusplus fmt::fmt)
