#pragma once

#include <cstddef>

#include "../curve.hpp"
#include "../scalar.hpp"

// Cubic Bézier -> quadratic Béziers with a proven error bound, for every backend whose input has
// cubics (CFF fonts, Cairo paths, the Canvas API): the shaders only evaluate quadratics.
namespace slughorn {

// Default tolerance in em units: far below a pixel at any practical text size.
inline constexpr slug_t DEFAULT_CUBIC_TOLERANCE = 1.0f / 4096;

// Most quadratics one cubic becomes. The bound needs more only when the tolerance is below about
// 1e-6 of the cubic's size (or below float resolution); then the cap wins and the error may
// exceed the tolerance.
inline constexpr std::size_t MAX_CUBIC_PIECES = 64;

// Appends quadratics approximating the cubic (x0, y0) .. (x3, y3) with a guaranteed maximum
// distance (both ways, stored float values included) <= tolerance. Returns the number of curves
// appended (at least 1).
//
// The cubic is split uniformly in t into n pieces; each piece [c0, c1, c2, c3] becomes the
// quadratic with control point (3 (c1 + c2) - c0 - c3) / 4, whose parametric error is at most
// sqrt(3) / 36 * |c3 - 3 c2 + 3 c1 - c0|, and that third difference shrinks by 1 / n^3, so
// n = ceil(cbrt(sqrt(3) / 36 * |d3| / tolerance)). A cubic lying on its chord within the
// tolerance (a line written as a cubic) becomes one straight quadratic.
//
// Consecutive pieces share endpoints exactly; the first start and last end are the cubic's
// endpoints rounded once to slug_t. All math is in double, each stored value rounded once.
std::size_t appendCubicAsQuadratics(Curves& out, double x0, double y0, double x1, double y1, double x2,
	double y2, double x3, double y3, double tolerance = DEFAULT_CUBIC_TOLERANCE);

} // namespace slughorn
