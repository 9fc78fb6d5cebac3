#pragma once
// Lookups shared by the readers of the scenario's tables.
#include <toml++/toml.h>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "scenarios/toml_reader.hpp"

namespace gfem {

// The array of tables under `key` in `parent`, or none; [key] written as a
// single table is refused, since users mean [[key]].
const toml::array* array_of_tables(const toml::table& parent, std::string_view key, const std::string& file);

// The index of the material named by t[key]; refused, listing the known ones, if none.
std::uint16_t material_named(const TableReader& t, std::string_view key,
                             const std::map<std::string, std::uint16_t>& material_index);

}  // namespace gfem
