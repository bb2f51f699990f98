#pragma once

// Stroke expansion: centerline sub-paths -> closed outline sub-paths (lines and quadratics).

#include <vector>

#include "slughorn/path.hpp"

namespace slughorn::canvas {

// The outline contours of stroking `centerline` with half-width `halfWidth` (> 0) in the same
// space. Each contour is a closed SubPath flagged `outline`, counter-clockwise (clockwise when
// `cw`). Offset curves are approximated by quadratics within `tolerance` of the exact offset.
std::vector<SubPath> strokeOutline(const SubPath& centerline, double halfWidth, const StrokeStyle& style,
	double tolerance, bool cw);

} // namespace slughorn::canvas
