#pragma once

#include <vector>

#include "scalar.hpp"

namespace slughorn {

// One quadratic Bézier: start (x1, y1), control (x2, y2), end (x3, y3).
// A straight line is a quadratic whose control point lies on the chord.
struct Curve {
	slug_t x1 = 0;
	slug_t y1 = 0;
	slug_t x2 = 0;
	slug_t y2 = 0;
	slug_t x3 = 0;
	slug_t y3 = 0;

	friend bool operator==(const Curve&, const Curve&) = default;
};

using Curves = std::vector<Curve>;
using Contours = std::vector<Curves>;

// Exact extents of the curve itself (not of its control polygon), in double precision.
struct CurveExtent {
	double minX = 0;
	double minY = 0;
	double maxX = 0;
	double maxY = 0;
};

// The exact extent of one curve: endpoints plus the interior extremum on each axis.
CurveExtent exactExtent(const Curve& curve);

// The union of the exact extents of all curves; all zeros for an empty list.
CurveExtent exactExtent(const Curves& curves);

// True when all six coordinates are finite. Inline and without branches: Atlas::restore() checks
// every curve it is given. v - v is 0 for a finite v and NaN for an infinite or NaN one, and a
// sum with a NaN term is NaN, which alone compares unequal to itself.
inline bool isFinite(const Curve& curve) {
	const slug_t zero = (curve.x1 - curve.x1) + (curve.y1 - curve.y1) + (curve.x2 - curve.x2) + (curve.y2 - curve.y2) +
		(curve.x3 - curve.x3) + (curve.y3 - curve.y3);

	return zero == zero;
}

// Splits a curve list into contours: a new contour starts wherever the end of one curve is not
// exactly the start of the next.
Contours splitContours(const Curves& curves);

} // namespace slughorn
