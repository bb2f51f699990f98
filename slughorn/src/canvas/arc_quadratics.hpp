#pragma once

// Circular and elliptical arcs as quadratic Béziers, shared by the path helpers (arc, circle,
// ellipse, arcTo) and the stroker (round caps and joins).

#include <vector>

#include "slughorn/path.hpp"

namespace slughorn::canvas {

// One quadratic piece of an arc: its control point and end (the start is the previous end).
struct ArcPiece {
	PathPoint control;
	PathPoint end;
};

// The point at `angle` on the ellipse (cx, cy, rx, ry).
PathPoint arcPoint(double cx, double cy, double rx, double ry, double angle);

// The arc from `startAngle` sweeping `sweep` radians (signed) in ceil(|sweep| / (2 pi) *
// ARC_SEGMENTS_PER_TURN) equal pieces, each the affine image of the circular quadratic whose
// control point is the intersection of the end tangents. Empty for a zero or non-finite sweep;
// a sweep beyond a full turn is drawn as one turn.
std::vector<ArcPiece> arcQuadratics(double cx, double cy, double rx, double ry, double startAngle, double sweep);

} // namespace slughorn::canvas
