#pragma once

// The basic shapes (rect, circle, ellipse, line, polyline, polygon) as user-space paths, drawn in
// the order and direction SVG 2 defines (which is where dashes start).

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "slughorn/path.hpp"

namespace slughorn::svg {

// What a shape reads: its attributes by name (nothing when absent) and the viewport that
// percentages refer to.
struct ShapeInput {
	std::function<std::optional<std::string_view>(const char* name)> attribute;
	double viewportWidth = 0;
	double viewportHeight = 0;
};

// The path of the basic shape `element` (a name shapePath() knows) into `path`; an error message
// when an attribute is malformed or negative (the shape is then not drawn, or for a point list
// drawn up to the error). Zero sizes draw nothing without an error, as SVG says.
std::optional<std::string> shapePath(std::string_view element, const ShapeInput& input, canvas::Path& path);

// True for the element names shapePath() draws.
bool isBasicShape(std::string_view element);

} // namespace slughorn::svg
