#pragma once

// stroke-dasharray and stroke-dashoffset: a centerline cut into its dashes (open sub-paths of
// the same lines, quadratics and cubics, cut at arc length), which the Canvas stroker then
// strokes like any centerline.

#include <optional>
#include <string>
#include <vector>

#include "slughorn/path.hpp"

namespace slughorn::svg {

// Most dashes one path may cut into; a pattern that would give more strokes the path solid
// (with a warning) instead of taking unbounded time and memory.
inline constexpr double MAX_DASHES = 100000;

// The dashes of every sub-path of `path` (each sub-path restarts the pattern at `offset`), or
// nothing when the pattern leaves the path solid: an empty or all-zero array, or one that would
// make more than MAX_DASHES (then `problem` says so). An odd-length array repeats once (SVG).
std::optional<canvas::Path> dashPath(const canvas::Path& path, const std::vector<double>& array, double offset,
	std::string& problem);

} // namespace slughorn::svg
