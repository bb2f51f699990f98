#pragma once

// SVG's endpoint-parameterized elliptical arc (path data A/a) as quadratic pieces: converted to
// center form (SVG 1.1 appendix F.6.5, radii scaled up as F.6.6 says when too small) and drawn
// by the Canvas arc code, so its error bound is the Canvas's (ARC_SEGMENTS_PER_TURN).

#include "slughorn/path.hpp"

namespace slughorn::svg {

// Appends the arc from (x0, y0) (the current point) to (x, y) to `path`; rotation in degrees.
// Coincident end points draw nothing; a zero radius draws a line.
void appendEllipticalArc(canvas::Path& path, double x0, double y0, double rx, double ry, double rotation,
	bool largeArc, bool sweep, double x, double y);

} // namespace slughorn::svg
