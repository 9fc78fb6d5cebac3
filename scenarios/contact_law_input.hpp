#pragma once
// The contact law of one [[interaction]] table, read as its law's descriptor
// says (solver/contact/contact_law_table.hpp; docs/scenarios.md).
#include <string>
#include <vector>

#include "scenarios/toml_reader.hpp"
#include "solver/contact/contact_law.hpp"

namespace gfem {

// The law as given (make_contact_law derives the rest); refuses a missing or
// unknown `normal` naming every law, and the keys the law refuses; warns of
// those it does not use.
ContactLaw read_contact_law(const TableReader& t, std::vector<std::string>& warnings);

// Every law's name, quoted, as "a", "b" or "c": what `normal` may be.
std::string normal_law_names();

}  // namespace gfem
