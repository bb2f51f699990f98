#pragma once

// slughorn 1.x gradients in this library's model (FORMAT.md, "slughorn 1.x import").

#include <string>
#include <variant>

#include "serial/field.hpp"
#include "slughorn/gradient.hpp"

namespace slughorn::serial::detail {

// Why a well-formed 1.x gradient cannot be imported: the field and the problem.
struct NoEquivalent {
	std::string field;
	std::string problem;
};

// The gradient that paints what the 1.x gradient `entry` (an element of "gradients") paints, or
// why there is none. Throws ReadError for a malformed entry (a missing or non-numeric field).
std::variant<GradientInfo, NoEquivalent> importGradient(const Field& entry);

} // namespace slughorn::serial::detail
