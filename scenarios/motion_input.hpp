#pragma once
// The `motion` table of a [[plane]], a rigid [[shell_mesh]] or a support
// (docs/scenarios.md, "Moving walls"): translate, rotate or vibrate, in a
// window of time.
#include <toml++/toml.h>

#include <optional>
#include <string>
#include <vector>

#include "scenarios/toml_reader.hpp"
#include "solver/model.hpp"

namespace gfem {

// The owner's `motion`, or none; refused at its keys when malformed.
std::optional<WallMotion> read_motion(const toml::table& owner_table, const TableReader& owner,
                                      const std::string& file);

// Drives nodes[k] (node-store indices) of the model by `motion` on the DOFs
// of `dofs`, from where they are now.
void add_moving_nodes(Model& model, const WallMotion& motion, DofMask dofs, std::vector<std::uint32_t> nodes);

}  // namespace gfem
