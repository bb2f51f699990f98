#pragma once

// SVG path data (the d attribute): every command, absolute and relative, implicit repeats,
// smooth curves, elliptical arcs.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "slughorn/path.hpp"

namespace slughorn::svg {

// Where and why path data stopped parsing.
struct PathDataError {
	std::size_t offset = 0; // byte offset into the data
	std::string message;
};

// Appends the path data `d` (user space) to `path`. On an error the path keeps every segment
// before it (SVG's rule: render up to the error) and the error is returned.
std::optional<PathDataError> parsePathData(std::string_view d, canvas::Path& path);

} // namespace slughorn::svg
