#pragma once
// The words for a failed step: each failure the kernels recorded
// (solver/failure_record.hpp) as a line naming the element, where it was and
// what broke which limit. Made only after a step has failed.
#include <string>
#include <vector>

#include "solver/failure_record.hpp"
#include "solver/model.hpp"
#include "tasks/step_graph.hpp"

namespace gfem {

// One line for a kernel's record (the model gives the corner nodes and radii).
std::string describe_failure_record(const Model& model, const FailureRecord& failure);

// One line for the node whose update came out not finite: what it belongs
// to, where it was at the step's start and which of its inputs was not finite.
std::string describe_non_finite_node(const Model& model, std::size_t node);

// A line per kind of failure of the step (stage errors alone when a stage
// threw, since the rest may be half-built), each naming the lowest element
// of its kind and how many failed with it: the same on any thread count.
std::vector<std::string> failure_lines(const Model& model, const StepReport& report);

}  // namespace gfem
