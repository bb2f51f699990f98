#pragma once

// The exact-coverage ground truth that every accuracy test and benchmark compares against:
// double precision throughout, independent of the renderer's code paths.

#include <cstdint>
#include <vector>

#include "curve.hpp"
#include "grid_frame.hpp"
#include "shape.hpp"

namespace slughorn::exact {

// Accuracy settings of coverage().
struct CoverageOptions {
	// Largest distance of a flattened chord from its curve, in pixels (area error per pixel is
	// below this).
	double flatness = 1e-7;

	// Where contours cross or overlap, area accumulation cannot apply the fill rule; pixels that
	// an edge passes through are then integrated from `supersample` scanlines per pixel (at least
	// 1), each measured exactly in x from the analytic crossings, with the pixel row cut at every
	// vertex and y extremum height first (so horizontal edges cost nothing; the remaining error is
	// second order in 1 / supersample).
	uint32_t supersample = 64;
};

// Exact area coverage in [0, 1] of each pixel of `frame` (row-major, row 0 at the top) by the
// region that the closed contours of `curves` (em-space) enclose under `rule`, in double
// precision. Non-finite curves and curves that are a single point are ignored. Throws
// std::invalid_argument for a non-positive or non-finite pixelsPerEm or flatness, or a zero
// supersample.
std::vector<double> coverage(const Curves& curves, const GridFrame& frame, FillRule rule = FillRule::NonZero,
	const CoverageOptions& options = {});

// Winding number of the point (x, y) (em-space) with respect to `curves`, from the analytic
// crossings of the ray towards +x with each quadratic (counter-clockwise in y-up counts +1).
// A scanline through a vertex is counted once (half-open rule on y-monotone parts).
int windingNumber(const Curves& curves, double x, double y);

// True when no two curves meet (closer than 1e-9 of the extent) except neighbours at their
// joint, and every region's winding number is 0 or one common +-1: then the coverage of any
// region is |its integral of the winding number| under both fill rules. False when a curve is
// not finite. The same test as !windingOverlaps (shape.hpp).
bool hasSimpleWinding(const Curves& curves);

// Where a curve crosses a horizontal line, and which way: +1 rising, -1 falling.
struct Crossing {
	double x = 0;
	int direction = 0;
};

// Appends the crossings of the horizontal line at height y by `curve` (non-finite: none),
// counted as windingNumber() counts them: the winding number of (x, y) is the sum of the
// directions of the crossings right of x.
void appendCrossings(const Curve& curve, double y, std::vector<Crossing>& out);

// The signed area the curves enclose (Green's theorem, exact for quadratics), positive for
// counter-clockwise contours in y-up space. Non-finite curves are ignored.
double signedArea(const Curves& curves);

} // namespace slughorn::exact
