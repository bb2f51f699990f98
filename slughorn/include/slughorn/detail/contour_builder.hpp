#pragma once

#include <cstddef>

#include "cubic_to_quadratic.hpp"
#include "../curve.hpp"

namespace slughorn {

// Path commands in em-space (double) -> closed contours of quadratics, for every backend that
// walks an outline (FreeType, Cairo). Each value is rounded to slug_t once; a point's float is
// recomputed from the same double wherever it is used, so consecutive curves chain exactly.
// Lines become quadratics with the control point at the midpoint, cubics go through
// appendCubicAsQuadratics(), zero-length segments are dropped, and every contour is closed with
// a line when it does not end where it started.
class ContourBuilder {
public:
	// Closes the open contour and starts a new one at (x, y).
	void moveTo(double x, double y);

	// Draw commands; without an open contour, the first point given starts one.
	void lineTo(double x, double y);
	void quadTo(double cx, double cy, double x, double y);
	void cubicTo(double c1x, double c1y, double c2x, double c2y, double x, double y,
		double tolerance = DEFAULT_CUBIC_TOLERANCE);

	// Makes room for `curves` curves in total (one allocation for a whole outline).
	void reserve(std::size_t curves) { _curves.reserve(curves); }

	// Closes the open contour (a line back to its start when needed).
	void close();

	// Closes the open contour and hands over all curves; the builder is empty afterwards.
	Curves finish();

private:
	bool atCurrent(double x, double y) const;
	void startIfClosed(double x, double y);

	Curves _curves;
	double _x = 0;
	double _y = 0;
	double _startX = 0;
	double _startY = 0;
	bool _open = false;
};

} // namespace slughorn
