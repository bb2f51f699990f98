#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

#include <slughorn/exact_coverage.hpp>

using namespace slughorn;

namespace {

struct Vertex {
	double x = 0;
	double y = 0;
};

using Polygon = std::vector<Vertex>;

// A straight curve with its control point at the midpoint (exact for the dyadic coordinates used).
Curve line(double x0, double y0, double x1, double y1) {
	return {cv(x0), cv(y0), cv((x0 + x1) * 0.5), cv((y0 + y1) * 0.5), cv(x1), cv(y1)};
}

// A straight curve with its control point on its start: on the chord whatever the rounding.
Curve lineControlAtStart(double x0, double y0, double x1, double y1) {
	return {cv(x0), cv(y0), cv(x0), cv(y0), cv(x1), cv(y1)};
}

// The closed polygon through the vertices as straight curves.
Curves polygonCurves(const Polygon& polygon) {
	Curves curves;

	for(std::size_t i = 0; i < polygon.size(); i++) {
		const Vertex& a = polygon[i];
		const Vertex& b = polygon[(i + 1) % polygon.size()];

		curves.push_back(line(a.x, a.y, b.x, b.y));
	}

	return curves;
}

// The axis-aligned rectangle [x0, x1] x [y0, y1], counter-clockwise in y-up unless asked otherwise.
Curves rectangle(double x0, double y0, double x1, double y1, bool counterClockwise = true) {
	Polygon polygon{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};

	if(!counterClockwise) std::reverse(polygon.begin(), polygon.end());

	return polygonCurves(polygon);
}

// The same contour traversed backwards.
Curves reversed(const Curves& curves) {
	Curves out;

	for(auto it = curves.rbegin(); it != curves.rend(); ++it) out.push_back({it->x3, it->y3, it->x2, it->y2, it->x1, it->y1});

	return out;
}

// A circle of `segments` quadratic arcs (control points on the tangents), vertices rounded once.
Curves circle(double cx, double cy, double r, int segments, bool counterClockwise = true) {
	const double step = 2.0 * std::numbers::pi / segments;
	const double controlRadius = r / std::cos(step * 0.5);
	std::vector<std::pair<slug_t, slug_t>> vertices;

	for(int i = 0; i < segments; i++)
		vertices.emplace_back(cv(cx + r * std::cos(step * i)), cv(cy + r * std::sin(step * i)));

	Curves curves;

	for(int i = 0; i < segments; i++) {
		const auto [x1, y1] = vertices[static_cast<std::size_t>(i)];
		const auto [x3, y3] = vertices[static_cast<std::size_t>((i + 1) % segments)];
		const double middle = step * (i + 0.5);

		curves.push_back({x1, y1, cv(cx + controlRadius * std::cos(middle)), cv(cy + controlRadius * std::sin(middle)), x3, y3});
	}

	return counterClockwise ? curves : reversed(curves);
}

Curves concat(Curves a, const Curves& b) {
	a.insert(a.end(), b.begin(), b.end());
	return a;
}

// Area of a polygon (shoelace, absolute).
double polygonArea(const Polygon& polygon) {
	double twice = 0;

	for(std::size_t i = 0; i < polygon.size(); i++) {
		const Vertex& a = polygon[i];
		const Vertex& b = polygon[(i + 1) % polygon.size()];

		twice += a.x * b.y - a.y * b.x;
	}

	return std::abs(twice) * 0.5;
}

// Clips a convex polygon to the half-plane where inside(v) >= 0 (Sutherland-Hodgman step).
template<typename Side>
Polygon clipHalfPlane(const Polygon& polygon, Side side) {
	Polygon out;

	for(std::size_t i = 0; i < polygon.size(); i++) {
		const Vertex& a = polygon[i];
		const Vertex& b = polygon[(i + 1) % polygon.size()];
		const double sa = side(a);
		const double sb = side(b);

		if(sa >= 0) out.push_back(a);
		if((sa >= 0) != (sb >= 0)) {
			const double t = sa / (sa - sb);
			out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
		}
	}

	return out;
}

// Area of a convex polygon inside the box [x0, x1] x [y0, y1].
double clippedArea(const Polygon& polygon, double x0, double y0, double x1, double y1) {
	Polygon p = clipHalfPlane(polygon, [&](const Vertex& v) { return v.x - x0; });
	p = clipHalfPlane(p, [&](const Vertex& v) { return x1 - v.x; });
	p = clipHalfPlane(p, [&](const Vertex& v) { return v.y - y0; });
	p = clipHalfPlane(p, [&](const Vertex& v) { return y1 - v.y; });

	return p.size() < 3 ? 0.0 : polygonArea(p);
}

// Expected per-pixel coverage of disjoint convex polygons (em-space): each polygon mapped to pixel
// space in double and clipped against every pixel square.
std::vector<double> expectedCoverage(const std::vector<Polygon>& polygons, const GridFrame& frame) {
	std::vector<double> expected(static_cast<std::size_t>(frame.width) * frame.height, 0.0);

	for(const Polygon& polygon : polygons) {
		Polygon pixels;

		for(const Vertex& v : polygon)
			pixels.push_back({(v.x - frame.left) * frame.pixelsPerEm, (frame.top - v.y) * frame.pixelsPerEm});

		for(uint32_t row = 0; row < frame.height; row++)
			for(uint32_t col = 0; col < frame.width; col++)
				expected[row * frame.width + col] += clippedArea(pixels, col, row, col + 1.0, row + 1.0);
	}

	return expected;
}

// Length of [a0, a1] inside [b0, b1].
double overlap(double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); }

// Expected per-pixel coverage of the axis-aligned rectangle [x0, x1] x [y0, y1] (em-space).
std::vector<double> expectedRectangle(double x0, double y0, double x1, double y1, const GridFrame& frame) {
	std::vector<double> expected(static_cast<std::size_t>(frame.width) * frame.height);
	const double s = frame.pixelsPerEm;

	for(uint32_t row = 0; row < frame.height; row++)
		for(uint32_t col = 0; col < frame.width; col++) {
			const double px0 = frame.left + col / s;
			const double py1 = frame.top - row / s;

			expected[row * frame.width + col] =
				overlap(x0, x1, px0, px0 + 1 / s) * overlap(y0, y1, py1 - 1 / s, py1) * s * s;
		}

	return expected;
}

// The vertices (curve starts) as the curves store them: expected values must come from the stored
// floats, never from a double -> float -> double expression, which g++ -O2 may fold away.
Polygon verticesOf(const Curves& curves) {
	Polygon vertices;

	for(const Curve& c : curves) vertices.push_back({c.x1, c.y1});

	return vertices;
}

// Expected per-pixel coverage of a rectangle() from the corners its curves store.
std::vector<double> expectedRectangle(const Curves& rect, const GridFrame& frame) {
	const Polygon v = verticesOf(rect);
	const auto [minX, maxX] = std::minmax({v[0].x, v[1].x, v[2].x, v[3].x});
	const auto [minY, maxY] = std::minmax({v[0].y, v[1].y, v[2].y, v[3].y});

	return expectedRectangle(minX, minY, maxX, maxY, frame);
}

// Largest per-pixel difference.
double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
	EXPECT_EQ(a.size(), b.size());

	double worst = 0;

	for(std::size_t i = 0; i < std::min(a.size(), b.size()); i++) worst = std::max(worst, std::abs(a[i] - b[i]));

	return worst;
}

double sum(const std::vector<double>& values) { return std::accumulate(values.begin(), values.end(), 0.0); }

// Tolerance of per-pixel comparisons on the area-accumulation path (straight edges: chords are exact).
constexpr double EXACT = 1e-9;

// The regular star polygon {5/2} (one edge horizontal): its self-crossing five-edge path, and the
// filled parts as convex disjoint pieces: five tip triangles and the inner pentagon (winding 2).
struct Pentagram {
	Curves selfCrossing;
	std::vector<Polygon> tips;
	Polygon pentagon;
};

Pentagram pentagram(double cx, double cy, double r) {
	const auto corner = [&](int i) {
		const double angle = std::numbers::pi / 2 + (i % 5) * 2 * std::numbers::pi / 5;
		return Vertex{cx + r * std::cos(angle), cy + r * std::sin(angle)};
	};

	Pentagram star;

	for(int k = 0; k < 5; k++) star.selfCrossing.push_back(line(corner(2 * k).x, corner(2 * k).y, corner(2 * k + 2).x, corner(2 * k + 2).y));

	// Corner j as stored: curve k starts at corner 2k mod 5, so corner j starts curve 3j mod 5.
	const Polygon starts = verticesOf(star.selfCrossing);
	const auto outer = [&](int j) { return starts[static_cast<std::size_t>((3 * (j % 5)) % 5)]; };

	// Inner vertex k: where edge (k, k+2) crosses edge (k+1, k+4).
	const auto inner = [&](int k) {
		const Vertex a = outer(k), b = outer(k + 2), c = outer(k + 1), d = outer(k + 4);
		const double denominator = (b.x - a.x) * (d.y - c.y) - (b.y - a.y) * (d.x - c.x);
		const double t = ((c.x - a.x) * (d.y - c.y) - (c.y - a.y) * (d.x - c.x)) / denominator;
		return Vertex{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
	};

	for(int k = 0; k < 5; k++) {
		star.tips.push_back({outer(k + 1), inner(k + 1), inner(k)});
		star.pentagon.push_back(inner(k));
	}

	return star;
}

} // namespace

TEST(ExactCoverage, EmptyCurvesGiveZeros) {
	const GridFrame frame{0, 1, 8, 8, 8};
	const std::vector<double> c = exact::coverage({}, frame);

	ASSERT_EQ(c.size(), 64u);
	EXPECT_EQ(sum(c), 0.0);
	EXPECT_EQ(exact::windingNumber({}, 0.5, 0.5), 0);
	EXPECT_EQ(exact::signedArea({}), 0.0);
}

TEST(ExactCoverage, InvalidArgumentsThrow) {
	const Curves square = rectangle(0, 0, 1, 1);

	EXPECT_THROW(exact::coverage(square, {0, 1, 0, 4, 4}), std::invalid_argument);
	EXPECT_THROW(exact::coverage(square, {0, 1, std::nan(""), 4, 4}), std::invalid_argument);
	EXPECT_THROW(exact::coverage(square, {0, 1, 4, 4, 4}, FillRule::NonZero, {0.0, 64}), std::invalid_argument);
	EXPECT_THROW(exact::coverage(square, {0, 1, 4, 4, 4}, FillRule::NonZero, {1e-7, 0}), std::invalid_argument);
}

TEST(ExactCoverage, AxisAlignedRectangleWithFractionalEdges) {
	const GridFrame frame{-0.25, 1.5, 10, 20, 20};
	const Curves curves = rectangle(0.0371, 0.0917, 1.2553, 1.4129);
	const std::vector<double> c = exact::coverage(curves, frame);

	EXPECT_LT(maxDifference(c, expectedRectangle(curves, frame)), EXACT);
	EXPECT_NEAR(sum(c), exact::signedArea(curves) * 100.0, 1e-9);
}

TEST(ExactCoverage, EdgesOnPixelBoundariesGiveExactZerosAndOnes) {
	const GridFrame frame{0, 1, 8, 8, 8};
	const std::vector<double> c = exact::coverage(rectangle(0.25, 0.125, 0.75, 0.5), frame);

	for(uint32_t row = 0; row < 8; row++)
		for(uint32_t col = 0; col < 8; col++) {
			const bool inside = col >= 2 && col < 6 && row >= 4 && row < 7;

			EXPECT_NEAR(c[row * 8 + col], inside ? 1.0 : 0.0, 1e-15) << row << "," << col;
		}
}

TEST(ExactCoverage, RotatedRectangleMatchesPolygonClip) {
	// u = (3, 1) / 16 and v = (-1, 3) / 16 are perpendicular; every coordinate is dyadic.
	const Polygon polygon{{0.3125, 0.0625}, {0.5, 0.125}, {0.4375, 0.3125}, {0.25, 0.25}};
	const GridFrame frame{0.2, 0.33, 64, 24, 20};
	const std::vector<double> c = exact::coverage(polygonCurves(polygon), frame);

	EXPECT_LT(maxDifference(c, expectedCoverage({polygon}, frame)), EXACT);
	EXPECT_NEAR(sum(c), polygonArea(polygon) * 64 * 64, 1e-9);
}

TEST(ExactCoverage, TriangleWithVerticesOnPixelCentresMatchesPolygonClip) {
	const GridFrame frame{0, 1, 16, 16, 16};
	// Pixel centres are at (k + 0.5) / 16.
	const Polygon polygon{{1.5 / 16, 2.5 / 16}, {14.5 / 16, 5.5 / 16}, {6.5 / 16, 13.5 / 16}};
	const std::vector<double> c = exact::coverage(polygonCurves(polygon), frame);

	EXPECT_LT(maxDifference(c, expectedCoverage({polygon}, frame)), EXACT);
}

TEST(ExactCoverage, ClockwiseAndCounterClockwiseAgree) {
	const GridFrame frame{-0.1, 1.1, 40, 48, 48};
	const Curves ccw = circle(0.5, 0.5, 0.45, 12);
	const Curves cw = reversed(ccw);

	EXPECT_GT(exact::signedArea(ccw), 0.0);
	EXPECT_LT(exact::signedArea(cw), 0.0);

	const std::vector<double> a = exact::coverage(ccw, frame);
	const std::vector<double> b = exact::coverage(cw, frame);

	EXPECT_LT(maxDifference(a, b), 1e-12);
	EXPECT_GT(sum(a), 100.0);
}

TEST(ExactCoverage, CircleAreaMatchesSplineAreaAndPi) {
	const double ppem = 100;
	const GridFrame frame{-1.05, 1.05, ppem, 210, 210};
	const Curves curves = circle(0, 0, 1, 256);
	const std::vector<double> c = exact::coverage(curves, frame);

	EXPECT_NEAR(sum(c) / (ppem * ppem), exact::signedArea(curves), 1e-6);
	EXPECT_NEAR(sum(c) / (ppem * ppem), std::numbers::pi, 1e-6);
	EXPECT_NEAR(exact::signedArea(curves), std::numbers::pi, 1e-6);

	// Pixels wholly inside or outside the circle (with margin for the spline) are exactly 1 or 0.
	for(uint32_t row = 0; row < frame.height; row++)
		for(uint32_t col = 0; col < frame.width; col++) {
			const double x = frame.left + (col + 0.5) / ppem;
			const double y = frame.top - (row + 0.5) / ppem;
			const double distance = std::hypot(x, y);
			const double value = c[row * frame.width + col];

			if(distance < 1 - 0.75 / ppem) {
				EXPECT_NEAR(value, 1.0, 1e-12);
			}
			if(distance > 1 + 0.75 / ppem) {
				EXPECT_NEAR(value, 0.0, 1e-12);
			}
		}
}

TEST(ExactCoverage, CoarseCircleMatchesItsSplineArea) {
	// Eight arcs: far from a circle, but the spline area is still exact.
	const double ppem = 37.5;
	const GridFrame frame{-1.1, 1.1, ppem, 83, 83};
	const Curves curves = circle(0.013, -0.021, 1, 8);
	const double area = exact::signedArea(curves);

	EXPECT_GT(std::abs(area - std::numbers::pi), 1e-3);
	EXPECT_NEAR(sum(exact::coverage(curves, frame)) / (ppem * ppem), area, 1e-6);
}

TEST(ExactCoverage, RingAreaIsAnnulus) {
	const double ppem = 60;
	const GridFrame frame{-1.1, 1.1, ppem, 132, 132};
	const Curves ring = concat(circle(0, 0, 1, 256), circle(0, 0, 0.5, 256, false));
	const double annulus = std::numbers::pi * (1.0 - 0.25);

	EXPECT_NEAR(exact::signedArea(ring), annulus, 1e-6);

	for(FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
		const std::vector<double> c = exact::coverage(ring, frame, rule);

		EXPECT_NEAR(sum(c) / (ppem * ppem), annulus, 1e-6);
		EXPECT_NEAR(c[66 * 132 + 66], 0.0, 1e-12); // the hole's centre
		EXPECT_NEAR(c[66 * 132 + 20], 1.0, 1e-12); // inside the band
	}
}

TEST(ExactCoverage, FrameFarFromOriginLosesNothing) {
	// Near 1e4 a float has 2^-10 spacing: these coordinates are exact.
	const double offset = 10000;
	const double x0 = 0.015625, y0 = 0.046875, x1 = 0.703125, y1 = 0.859375;
	const GridFrame near{-0.0131, 0.9377, 48, 40, 40};
	const GridFrame far{offset + near.left, offset + near.top, 48, 40, 40};

	const std::vector<double> atOrigin = exact::coverage(rectangle(x0, y0, x1, y1), near);
	const std::vector<double> distant = exact::coverage(rectangle(offset + x0, offset + y0, offset + x1, offset + y1), far);

	EXPECT_LT(maxDifference(atOrigin, expectedRectangle(x0, y0, x1, y1, near)), EXACT);
	EXPECT_LT(maxDifference(distant, atOrigin), 1e-9);

	// A circle there: the spline area (from the rounded float curves) is still recovered.
	const Curves far_circle = circle(offset, offset, 1, 64);
	const GridFrame circleFrame{offset - 1.1, offset + 1.1, 40, 88, 88};

	EXPECT_NEAR(sum(exact::coverage(far_circle, circleFrame)) / 1600.0, exact::signedArea(far_circle), 1e-6);
	EXPECT_NEAR(exact::signedArea(far_circle), std::numbers::pi, 1e-2);
}

TEST(ExactCoverage, TinyAndHugeScalesMatchUnitScale) {
	for(double scale : {1e-5, 1e5}) {
		SCOPED_TRACE(scale);

		const GridFrame frame{-0.05 * scale, 1.05 * scale, 32 / scale, 34, 34};

		// Axis-aligned edges stay exact whatever the rounding of the midpoint control.
		const Curves rect = rectangle(0.1173 * scale, 0.0419 * scale, 0.8861 * scale, 0.9517 * scale);

		EXPECT_LT(maxDifference(exact::coverage(rect, frame), expectedRectangle(rect, frame)), EXACT);

		// A triangle of lines with the control on the start point (on the chord after rounding).
		const Polygon corners{{0.05 * scale, 0.1 * scale}, {0.97 * scale, 0.33 * scale}, {0.41 * scale, 0.99 * scale}};
		Curves triangle;

		for(std::size_t i = 0; i < 3; i++)
			triangle.push_back(lineControlAtStart(corners[i].x, corners[i].y, corners[(i + 1) % 3].x, corners[(i + 1) % 3].y));

		EXPECT_LT(maxDifference(exact::coverage(triangle, frame), expectedCoverage({verticesOf(triangle)}, frame)), EXACT);

		// A circle: summed coverage is the spline area in pixels.
		const Curves round = circle(0.5 * scale, 0.5 * scale, 0.45 * scale, 64);
		const double pixelArea = exact::signedArea(round) * frame.pixelsPerEm * frame.pixelsPerEm;

		EXPECT_NEAR(sum(exact::coverage(round, frame)), pixelArea, 1e-6 * pixelArea);
		EXPECT_NEAR(pixelArea, std::numbers::pi * 0.45 * 0.45 * 32 * 32, 1e-3 * pixelArea);
	}
}

TEST(ExactCoverage, ShapesPartlyOutsideTheFrameAreClipped) {
	const GridFrame frame{0, 1, 16, 16, 16};

	// Crosses the left, right, top and bottom edges of the frame in turn.
	for(const auto& [x0, y0, x1, y1] : std::vector<std::tuple<double, double, double, double>>{
			{-3.0, 0.2, 0.61, 0.7}, {0.33, 0.1, 5.0, 0.4}, {0.1, 0.55, 0.9, 7.5}, {0.2, -2.5, 0.45, 0.3}, {-9.0, -9.0, 9.0, 9.0}}) {
		SCOPED_TRACE(x0);

		const Curves rect = rectangle(x0, y0, x1, y1);

		EXPECT_LT(maxDifference(exact::coverage(rect, frame), expectedRectangle(rect, frame)), EXACT);
	}

	// Entirely left, right, above and below: nothing.
	for(const Curves& outside : {rectangle(-2, 0, -1, 1), rectangle(1.5, 0, 2, 1), rectangle(0, 1.5, 1, 2), rectangle(0, -2, 1, -0.5)}) {
		EXPECT_EQ(sum(exact::coverage(outside, frame)), 0.0);
	}
}

TEST(ExactCoverage, CurvesMuchLargerThanTheFrameAreExact) {
	// A huge circle (radius 1e5 em) whose boundary crosses a 32x32 frame at 64 px/em: the flattening
	// only refines where the curve reaches the frame.
	const GridFrame frame{-0.25, 0.25, 64, 32, 32};
	const Curves huge = circle(-1e5 + 0.1, 0, 1e5, 8);
	const std::vector<double> c = exact::coverage(huge, frame);

	// Each column's coverage is the column's overlap with the disc (nearly a vertical edge at
	// x = 0.1 where the arc there is its circle's 8-arc spline): check the fully in and out columns.
	for(uint32_t row = 0; row < 32; row++) {
		EXPECT_NEAR(c[row * 32 + 0], 1.0, 1e-12);
		EXPECT_NEAR(c[row * 32 + 31], 0.0, 1e-12);
	}

	EXPECT_GT(sum(c), 32.0 * 10);
	EXPECT_LT(sum(c), 32.0 * 32);
}

TEST(ExactCoverage, OverlappingSquaresNonZeroIsUnionEvenOddExcludesIntersection) {
	// Arbitrary edge positions: the supersampled path cuts each pixel row at the horizontal edges
	// and measures along x exactly, so axis-aligned shapes come out exact there too.
	const GridFrame frame{0, 1, 16, 16, 16};
	const Curves a = rectangle(0.2031, 0.2677, 0.6553, 0.8111);
	const Curves b = rectangle(0.4217, 0.3713, 0.8179, 0.9437);
	const Polygon va = verticesOf(a);
	const Polygon vb = verticesOf(b);

	const std::vector<double> first = expectedRectangle(a, frame);
	const std::vector<double> second = expectedRectangle(b, frame);
	const std::vector<double> both = expectedRectangle(vb[0].x, vb[0].y, va[2].x, va[2].y, frame);
	std::vector<double> unionArea(first.size());
	std::vector<double> symmetric(first.size());

	for(std::size_t i = 0; i < first.size(); i++) {
		unionArea[i] = first[i] + second[i] - both[i];
		symmetric[i] = first[i] + second[i] - 2 * both[i];
	}

	EXPECT_LT(maxDifference(exact::coverage(concat(a, b), frame, FillRule::NonZero), unionArea), EXACT);
	EXPECT_LT(maxDifference(exact::coverage(concat(a, b), frame, FillRule::EvenOdd), symmetric), EXACT);
}

TEST(ExactCoverage, NestedSameOrientationContours) {
	const GridFrame frame{0, 1, 16, 16, 16};
	const Curves nested = concat(rectangle(0.125, 0.125, 0.875, 0.875), rectangle(0.375, 0.375, 0.625, 0.625));
	const std::vector<double> outer = expectedRectangle(0.125, 0.125, 0.875, 0.875, frame);
	const std::vector<double> inner = expectedRectangle(0.375, 0.375, 0.625, 0.625, frame);
	std::vector<double> hole(outer.size());

	for(std::size_t i = 0; i < outer.size(); i++) hole[i] = outer[i] - inner[i];

	EXPECT_EQ(exact::windingNumber(nested, 0.5, 0.5), 2);
	EXPECT_LT(maxDifference(exact::coverage(nested, frame, FillRule::NonZero), outer), EXACT);
	EXPECT_LT(maxDifference(exact::coverage(nested, frame, FillRule::EvenOdd), hole), EXACT);
}

TEST(ExactCoverage, OppositeContoursSharingAPixelAddUp) {
	// Two separate squares of opposite orientation with a gap inside pixel column 7: area
	// accumulation alone would cancel their parts of that pixel.
	const GridFrame frame{0, 1, 16, 16, 16};
	const Curves pair = concat(rectangle(0.125, 0.25, 7.25 / 16, 0.75), rectangle(7.75 / 16, 0.25, 0.875, 0.75, false));
	std::vector<double> expected = expectedRectangle(0.125, 0.25, 7.25 / 16, 0.75, frame);
	const std::vector<double> right = expectedRectangle(7.75 / 16, 0.25, 0.875, 0.75, frame);

	for(std::size_t i = 0; i < expected.size(); i++) expected[i] += right[i];

	const std::vector<double> c = exact::coverage(pair, frame);

	EXPECT_NEAR(c[8 * 16 + 7], 0.5, EXACT);
	EXPECT_LT(maxDifference(c, expected), EXACT);
}

TEST(ExactCoverage, BowTieCoversBothLobes) {
	// Slanted edges: only where an edge crosses a pixel's side or another edge does the covered
	// length bend between two scanlines (an error of order 1 / supersample^2).
	const double ppem = 16;
	const GridFrame frame{0, 1, ppem, 16, 16};
	const double x0 = 1.5 / ppem, x1 = 14.25 / ppem, y0 = 2.0 / ppem, y1 = 13.5 / ppem;
	const double xm = (x0 + x1) / 2, ym = (y0 + y1) / 2;
	const Curves bowTie = polygonCurves({{x0, y0}, {x1, y1}, {x1, y0}, {x0, y1}});
	const std::vector<Polygon> lobes{{{x0, y0}, {xm, ym}, {x0, y1}}, {{x1, y0}, {x1, y1}, {xm, ym}}};
	const std::vector<double> expected = expectedCoverage(lobes, frame);

	EXPECT_EQ(exact::windingNumber(bowTie, x0 + 0.05, ym), -exact::windingNumber(bowTie, x1 - 0.05, ym));
	EXPECT_EQ(std::abs(exact::windingNumber(bowTie, x0 + 0.05, ym)), 1);
	EXPECT_NEAR(exact::signedArea(bowTie), 0.0, 1e-12);

	for(FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
		EXPECT_LT(maxDifference(exact::coverage(bowTie, frame, rule), expected), 1e-4);
	}
}

TEST(ExactCoverage, PentagramNonZeroFillsTheCentreEvenOddDoesNot) {
	const double ppem = 24;
	const GridFrame frame{-1.05, 1.05, ppem, 51, 51};
	const Pentagram star = pentagram(0, 0, 1);
	std::vector<Polygon> filled = star.tips;

	filled.push_back(star.pentagon);

	EXPECT_EQ(std::abs(exact::windingNumber(star.selfCrossing, 0, 0)), 2);

	const std::vector<double> nonZero = exact::coverage(star.selfCrossing, frame, FillRule::NonZero);
	const std::vector<double> evenOdd = exact::coverage(star.selfCrossing, frame, FillRule::EvenOdd);
	const std::vector<double> expectedNonZero = expectedCoverage(filled, frame);
	const std::vector<double> expectedEvenOdd = expectedCoverage(star.tips, frame);

	// Exact along each scanline; the horizontal edge is a cut between scanlines; only where the
	// covered length bends between two scanlines (edges crossing pixel sides or each other) is
	// there an error, of order 1 / supersample^2.
	EXPECT_LT(maxDifference(nonZero, expectedNonZero), 5e-4);
	EXPECT_LT(maxDifference(evenOdd, expectedEvenOdd), 5e-4);
	EXPECT_NEAR(sum(nonZero), sum(expectedNonZero), 1e-3);
	EXPECT_NEAR(sum(evenOdd), sum(expectedEvenOdd), 1e-3);
	EXPECT_NEAR(nonZero[25 * 51 + 25], 1.0, 1e-12);
	EXPECT_NEAR(evenOdd[25 * 51 + 25], 0.0, 1e-12);
}

TEST(ExactCoverage, DegenerateCurvesChangeNothing) {
	const GridFrame frame{0, 1, 16, 16, 16};
	const double x0 = 0.1875, y0 = 0.25, x1 = 0.8125, y1 = 0.6875;
	const std::vector<double> expected = expectedRectangle(x0, y0, x1, y1, frame);
	const Curves square = rectangle(x0, y0, x1, y1);

	// Zero-length curves at a vertex and at the contour's start.
	Curves withPoints = square;
	withPoints.insert(withPoints.begin() + 2, Curve{cv(x1), cv(y1), cv(x1), cv(y1), cv(x1), cv(y1)});
	withPoints.insert(withPoints.begin(), Curve{cv(x0), cv(y0), cv(x0), cv(y0), cv(x0), cv(y0)});

	// The bottom edge with its control at a quarter (still straight) and the top edge folding
	// past its end (the control beyond the segment: it overshoots and comes back).
	Curves collinear = square;
	collinear[0] = {cv(x0), cv(y0), cv(x0 + (x1 - x0) * 0.25), cv(y0), cv(x1), cv(y0)};
	collinear[2] = {cv(x1), cv(y1), cv(x0 - 0.125), cv(y1), cv(x0), cv(y1)};

	// A zero-area hairpin spike out of the right edge's midpoint and back.
	const double ym = (y0 + y1) / 2;
	Curves hairpin{line(x0, y0, x1, y0), line(x1, y0, x1, ym), line(x1, ym, 0.9375, 0.9375), line(0.9375, 0.9375, x1, ym),
		line(x1, ym, x1, y1), line(x1, y1, x0, y1), line(x0, y1, x0, y0)};

	// A lone quadratic that leaves a point and returns to it along the same parabola.
	Curves withClosedFold = square;
	withClosedFold.push_back({cv(0.0625), cv(0.0625), cv(0.5), cv(0.9375), cv(0.0625), cv(0.0625)});

	for(const Curves& curves : {withPoints, collinear, hairpin, withClosedFold}) {
		EXPECT_NEAR(exact::signedArea(curves), (x1 - x0) * (y1 - y0), 1e-12);
		EXPECT_LT(maxDifference(exact::coverage(curves, frame), expected), EXACT);
	}
}

TEST(ExactCoverage, SimpleAndSupersampledPathsAgree) {
	// The same ring alone (area accumulation) and beside two overlapping squares that force the
	// supersampled path for the whole shape.
	const double ppem = 20;
	const GridFrame frame{-1.1, 1.1, ppem, 64, 44};
	const Curves ring = concat(circle(0, 0, 1, 32), circle(0, 0, 0.6, 32, false));
	const Curves squares = concat(rectangle(1.25, -0.5, 1.75, 0.5), rectangle(1.5, -0.25, 1.95, 0.75));

	const std::vector<double> alone = exact::coverage(ring, frame);
	const std::vector<double> mixed = exact::coverage(concat(ring, squares), frame);
	const std::vector<double> squaresOnly = exact::coverage(squares, frame);
	std::vector<double> ringPart(mixed.size());

	for(std::size_t i = 0; i < mixed.size(); i++) ringPart[i] = mixed[i] - squaresOnly[i];

	EXPECT_LT(maxDifference(ringPart, alone), 2e-3);
	EXPECT_NEAR(sum(ringPart), sum(alone), 1e-2);
}

TEST(ExactCoverage, WindingNumberOfSimpleCases) {
	const Curves ccw = rectangle(0, 0, 1, 1);
	const Curves cw = rectangle(0, 0, 1, 1, false);

	EXPECT_EQ(exact::windingNumber(ccw, 0.5, 0.5), 1);
	EXPECT_EQ(exact::windingNumber(cw, 0.5, 0.5), -1);
	EXPECT_EQ(exact::windingNumber(ccw, 1.5, 0.5), 0);
	EXPECT_EQ(exact::windingNumber(ccw, -0.5, 0.5), 0);
	EXPECT_EQ(exact::windingNumber(ccw, 0.5, 1.5), 0);

	// The ray through a diamond's side vertices counts each passage once.
	const Curves diamond = polygonCurves({{1, 0}, {0, 1}, {-1, 0}, {0, -1}});

	EXPECT_EQ(exact::windingNumber(diamond, -0.5, 0), 1);
	EXPECT_EQ(exact::windingNumber(diamond, 0.5, 0), 1);
	EXPECT_EQ(exact::windingNumber(diamond, -2, 0), 0);
	EXPECT_EQ(exact::windingNumber(diamond, -2, 1), 0);
	EXPECT_EQ(exact::windingNumber(diamond, 0, 0.99), 1);

	// A circle of arcs: the ray through the topmost point (an arc's y extremum) and inside points.
	const Curves round = circle(0, 0, 1, 7);

	EXPECT_EQ(exact::windingNumber(round, 0, 0), 1);
	EXPECT_EQ(exact::windingNumber(round, 0.9, 0.0), 1);
	EXPECT_EQ(exact::windingNumber(round, -0.99, 0.0), 1);
	EXPECT_EQ(exact::windingNumber(round, 1.01, 0.0), 0);
	EXPECT_EQ(exact::windingNumber(round, 0.0, 1.5), 0);
	EXPECT_EQ(exact::windingNumber(reversed(round), 0.2, -0.3), -1);
}

TEST(ExactCoverage, SignedAreaOfSimpleShapes) {
	EXPECT_DOUBLE_EQ(exact::signedArea(rectangle(0, 0, 1, 1)), 1.0);
	EXPECT_DOUBLE_EQ(exact::signedArea(rectangle(0, 0, 1, 1, false)), -1.0);
	EXPECT_DOUBLE_EQ(exact::signedArea(rectangle(10000, 10000, 10001, 10001)), 1.0);

	// A parabolic segment over (0,0)-(2,0) with control (1,2): 2/3 of the triangle (area 2),
	// traversed clockwise.
	const Curves segment{{0, 0, 1, 2, 2, 0}, line(2, 0, 0, 0)};

	EXPECT_DOUBLE_EQ(exact::signedArea(segment), -4.0 / 3.0);
	EXPECT_DOUBLE_EQ(exact::signedArea(reversed(segment)), 4.0 / 3.0);
}
