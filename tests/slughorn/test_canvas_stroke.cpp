// Stroke expansion against exact geometry: the filled outline (nonzero winding of the stored
// curves) against the exact stroke region for every cap and join, the outline's distance from the
// exact offset curves, winding, sub-path separation, and curve counts across scales.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>

#include <slughorn/canvas.hpp>
#include <slughorn/exact_coverage.hpp>

#include "canvas_geometry.hpp"

using namespace slughorn;
using namespace slughorn::literals;
using slughorn::canvas::LineCap;
using slughorn::canvas::LineJoin;
using slughorn::canvas::Path;
using slughorn::test::Point2;

namespace {

const char* name(LineCap cap) {
	return cap == LineCap::Butt ? "butt" : cap == LineCap::Square ? "square" : "round";
}

const char* name(LineJoin join) {
	return join == LineJoin::Miter ? "miter" : join == LineJoin::Bevel ? "bevel" : "round";
}

Point2 sub(Point2 a, Point2 b) { return {a.x - b.x, a.y - b.y}; }
double dot(Point2 a, Point2 b) { return a.x * b.x + a.y * b.y; }
double cross(Point2 a, Point2 b) { return a.x * b.y - a.y * b.x; }
double norm(Point2 a) { return std::hypot(a.x, a.y); }

double relativeError(double value, double expected) {
	return std::fabs(value - expected) / std::fabs(expected);
}

// Inside a convex polygon given counter-clockwise or clockwise.
bool insideConvex(const std::vector<Point2>& polygon, Point2 p) {
	int sign = 0;

	for(std::size_t i = 0; i < polygon.size(); i++) {
		const Point2 a = polygon[i];
		const Point2 b = polygon[(i + 1) % polygon.size()];
		const double c = cross(sub(b, a), sub(p, a));

		if(c == 0) continue;

		const int s = c > 0 ? 1 : -1;

		if(sign != 0 && s != sign) return false;

		sign = s;
	}

	return true;
}

// The exact stroke region of a polyline, built from its definition (HTML Canvas): a rectangle per
// segment, caps at the ends of an open line, the join's region at every corner.
struct PolylineStroke {
	std::vector<Point2> points;
	bool closed = false;
	double halfWidth = 0;
	LineCap cap = LineCap::Butt;
	LineJoin join = LineJoin::Miter;
	double miterLimit = 10;

	bool contains(Point2 p, double h) const {
		const std::size_t n = points.size();
		const std::size_t segments = closed ? n : n - 1;

		for(std::size_t i = 0; i < segments; i++) {
			const Point2 a = points[i];
			const Point2 b = points[(i + 1) % n];
			const double length = norm(sub(b, a));
			const Point2 d = {(b.x - a.x) / length, (b.y - a.y) / length};
			const double along = dot(sub(p, a), d);
			const double across = std::fabs(cross(d, sub(p, a)));
			const bool square = !closed && cap == LineCap::Square;
			const double before = square && i == 0 ? h : 0;
			const double after = square && i + 1 == segments ? h : 0;

			if(across <= h && along >= -before && along <= length + after) return true;
		}

		if(!closed && cap == LineCap::Round)
			if(norm(sub(p, points.front())) <= h || norm(sub(p, points.back())) <= h) return true;

		const std::size_t first = closed ? 0 : 1;
		const std::size_t last = closed ? n : n - 1;

		for(std::size_t i = first; i < last; i++) {
			const Point2 v = points[i];
			const Point2 a = points[(i + n - 1) % n];
			const Point2 b = points[(i + 1) % n];

			if(join == LineJoin::Round) {
				if(norm(sub(p, v)) <= h) return true;
				continue;
			}

			const Point2 in = {(v.x - a.x) / norm(sub(v, a)), (v.y - a.y) / norm(sub(v, a))};
			const Point2 out = {(b.x - v.x) / norm(sub(b, v)), (b.y - v.y) / norm(sub(b, v))};
			const double side = cross(in, out) > 0 ? -1 : 1; // outer side: right of a left turn
			const Point2 na = {-in.y * side * h, in.x * side * h};
			const Point2 nb = {-out.y * side * h, out.x * side * h};
			const Point2 pa = {v.x + na.x, v.y + na.y};
			const Point2 pb = {v.x + nb.x, v.y + nb.y};
			const double turn = std::atan2(std::fabs(cross(in, out)), dot(in, out));
			const double ratio = 1 / std::cos(0.5 * turn);

			if(join == LineJoin::Miter && ratio <= miterLimit) {
				const Point2 bisector = {na.x + nb.x, na.y + nb.y};
				const double length = norm(bisector);
				const Point2 tip = {v.x + bisector.x / length * h * ratio, v.y + bisector.y / length * h * ratio};

				if(insideConvex({v, pa, tip, pb}, p)) return true;
			}

			else if(insideConvex({v, pa, pb}, p)) return true;
		}

		return false;
	}
};

struct Box {
	double x0, y0, x1, y1;
};

Box boxOf(const Curves& curves, double margin) {
	const CurveExtent e = exactExtent(curves);

	return {e.minX - margin, e.minY - margin, e.maxX + margin, e.maxY + margin};
}

// Compares the outline's filled region with an exact region on a grid of points. `classify(p)`
// says whether p is inside, or nothing when p is too close to the region's boundary to tell.
// Returns the number of disagreeing points.
template<typename Classify>
int regionMismatches(const Curves& outline, Classify classify, double margin, int grid, int& tested) {
	const Box box = boxOf(outline, margin);
	int mismatches = 0;

	tested = 0;

	for(int i = 0; i < grid; i++) {
		for(int j = 0; j < grid; j++) {
			const Point2 p = {box.x0 + (box.x1 - box.x0) * (i + 0.5) / grid, box.y0 + (box.y1 - box.y0) * (j + 0.37) / grid};
			const std::optional<bool> inside = classify(p);

			if(!inside) continue;

			tested++;

			if((exact::windingNumber(outline, p.x, p.y) != 0) != *inside) mismatches++;
		}
	}

	return mismatches;
}

// The classifier of a polyline stroke: points within `band` of its boundary
// (contains(p, h - band) != contains(p, h + band)) are left out.
auto polylineClassifier(const PolylineStroke& stroke, double band) {
	return [&stroke, band](Point2 p) -> std::optional<bool> {
		const bool inner = stroke.contains(p, stroke.halfWidth - band);

		if(inner != stroke.contains(p, stroke.halfWidth + band)) return std::nullopt;

		return inner;
	};
}

Path polylinePath(const std::vector<Point2>& points, bool closed) {
	Path p;

	p.moveTo(cv(points[0].x), cv(points[0].y));

	for(std::size_t i = 1; i < points.size(); i++) p.lineTo(cv(points[i].x), cv(points[i].y));

	if(closed) p.closePath();

	return p;
}

// Points rounded to slug_t, as the path stores them.
std::vector<Point2> rounded(std::vector<Point2> points) {
	for(Point2& p : points) p = {double(cv(p.x)), double(cv(p.y))};

	return points;
}

constexpr std::array<LineCap, 3> CAPS = {LineCap::Butt, LineCap::Square, LineCap::Round};
constexpr std::array<LineJoin, 3> JOINS = {LineJoin::Miter, LineJoin::Bevel, LineJoin::Round};

} // namespace

TEST(CanvasStroke, PolylineRegionForEveryCapAndJoin) {
	// Sharp (about 20 degrees), right-angled and obtuse corners; one beyond the default miter limit.
	const std::vector<Point2> zigzag = rounded({{0, 0}, {1, 0}, {0.1, 0.35}, {0.6, 0.9}, {1.2, 0.9}, {1.5, 0.4}});
	const double width = 0.12;

	for(LineCap cap : CAPS) {
		for(LineJoin join : JOINS) {
			Path path = polylinePath(zigzag, false);

			path.setLineCap(cap).setLineJoin(join);
			ASSERT_TRUE(path.strokePath(cv(width)));

			const Curves outline = path.toCurves();
			const PolylineStroke exact{zigzag, false, 0.5 * width, cap, join, 10};
			int tested = 0;
			const int mismatches = regionMismatches(outline, polylineClassifier(exact, 1e-3 * width), 2e-3 * width, 160, tested);

			EXPECT_EQ(mismatches, 0) << name(cap) << "/" << name(join) << " of " << tested << " points";
			EXPECT_GT(tested, 20000);
		}
	}
}

TEST(CanvasStroke, ClosedPolygonHasJoinsAndNoCaps) {
	const std::vector<Point2> triangle = rounded({{0, 0}, {1, 0}, {0.3, 0.8}});
	const double width = 0.1;

	for(LineJoin join : JOINS) {
		Path path = polylinePath(triangle, true);

		path.setLineCap(LineCap::Square).setLineJoin(join);
		path.strokePath(cv(width));

		// Two contours (outer, inner), each closed onto itself.
		ASSERT_EQ(path.subPaths().size(), 2u);
		EXPECT_TRUE(path.subPaths()[0].outline);

		const Curves outline = path.toCurves();
		const PolylineStroke exact{triangle, true, 0.5 * width, LineCap::Butt, join, 10};
		int tested = 0;

		EXPECT_EQ(regionMismatches(outline, polylineClassifier(exact, 1e-3 * width), 2e-3 * width, 160, tested), 0)
			<< name(join);
	}
}

TEST(CanvasStroke, MiterLimitSwitchesToBevel) {
	// A 60-degree corner: miter ratio 1 / sin(30 degrees) = 2.
	const std::vector<Point2> corner = rounded({{0, 0}, {1, 0}, {0.5, 0.8660254}});

	for(double limit : {1.9, 2.1}) {
		Path path = polylinePath(corner, false);

		path.setMiterLimit(cv(limit));
		path.strokePath(0.2_cv);

		const Curves outline = path.toCurves();
		const PolylineStroke exact{corner, false, 0.1, LineCap::Butt, LineJoin::Miter, limit};
		int tested = 0;

		EXPECT_EQ(regionMismatches(outline, polylineClassifier(exact, 1e-4), 2e-4, 160, tested), 0) << "limit " << limit;

		// The miter tip, 0.2 from the corner along the bisector, is filled only under the larger limit.
		const bool tip = exact::windingNumber(outline, 1 + 0.17320508 * 0.95, -0.1 * 0.95) != 0;

		EXPECT_EQ(tip, limit > 2) << "limit " << limit;
	}
}

TEST(CanvasStroke, RoundStrokeOfCurvesIsTheDistanceRegion) {
	// Round caps and joins: the region is every point within half the width of the centerline,
	// including a tight turn whose curvature radius is below half the width.
	Path curves;

	curves.moveTo(0.1_cv, 0.5_cv).quadTo(0.25_cv, 0.05_cv, 0.5_cv, 0.5_cv).quadTo(0.75_cv, 0.95_cv, 0.9_cv, 0.5_cv);
	curves.moveTo(0.2_cv, 0.1_cv).quadTo(0.5_cv, 0.9_cv, 0.8_cv, 0.1_cv);
	curves.moveTo(0.1_cv, 0.9_cv).bezierTo(0.9_cv, 1.2_cv, 0.1_cv, 0.2_cv, 0.9_cv, 0.8_cv);
	// Curvature radius 0.05 at the apex, and a closed circle of radius 0.06: at width 0.2 both
	// offsets run backwards, and the circle's stroke covers its whole inside.
	curves.moveTo(1.2_cv, 0.1_cv).quadTo(1.5_cv, 1.9_cv, 1.8_cv, 0.1_cv);
	curves.addPath(Path{}.circle(0.5_cv, 1.3_cv, 0.06_cv));

	for(double width : {0.05, 0.2}) {
		Path stroked = curves;

		stroked.setLineCap(LineCap::Round).setLineJoin(LineJoin::Round);
		stroked.strokePath(cv(width));

		const Curves outline = stroked.toCurves();
		const double h = 0.5 * width;
		const double band = 4e-3 * width;
		const auto classify = [&](Point2 p) -> std::optional<bool> {
			const double d = test::distanceToPath(curves, p, 64);

			if(std::fabs(d - h) <= band) return std::nullopt;

			return d < h;
		};
		int tested = 0;

		EXPECT_EQ(regionMismatches(outline, classify, 2 * band, 120, tested), 0) << "width " << width;
		EXPECT_EQ(exact::windingNumber(outline, 0.5, 1.3) != 0, width > 0.12) << "width " << width;
	}
}

TEST(CanvasStroke, ButtAndSquareCapsOnTightCurvesAreTheSweptNormals) {
	// A stroke of a curve is the set of points on its normals within half the width (butt caps;
	// square caps extend the end normals' sweep by half the width along the end tangents). The
	// curve turns back with a curvature radius of 0.05 at its apex, below the half-width 0.1.
	Path centerline;

	centerline.moveTo(0.2_cv, 0.1_cv).quadTo(0.5_cv, 1.9_cv, 0.8_cv, 0.1_cv);

	const canvas::PathSegment segment = centerline.subPaths()[0].segments[0];
	const double h = 0.1;
	const double band = 4e-4;
	const auto tangentAt = [&](double t) {
		const Point2 a = test::evaluate(segment, std::max(0.0, t - 1e-7));
		const Point2 b = test::evaluate(segment, std::min(1.0, t + 1e-7));
		const double l = norm(sub(b, a));

		return Point2{(b.x - a.x) / l, (b.y - a.y) / l};
	};

	for(LineCap cap : {LineCap::Butt, LineCap::Square}) {
		Path stroked = centerline;

		stroked.setLineCap(cap).setLineJoin(LineJoin::Miter);
		stroked.strokePath(0.2_cv);

		const double extend = cap == LineCap::Square ? h : 0;
		const auto classify = [&](Point2 p) -> std::optional<bool> {
			// Where the curve's tangent is perpendicular to p - B(t): the normals through p.
			const auto foot = [&](double t) { return dot(sub(p, test::evaluate(segment, t)), tangentAt(t)); };
			bool inside = false;
			bool near = false;
			constexpr int SAMPLES = 400;
			double previous = foot(0);

			for(int i = 1; i <= SAMPLES; i++) {
				const double t = double(i) / SAMPLES;
				const double value = foot(t);

				if((previous > 0) != (value > 0)) {
					double lo = double(i - 1) / SAMPLES, hi = t;

					for(int k = 0; k < 50; k++) {
						const double mid = 0.5 * (lo + hi);

						((foot(mid) > 0) == (previous > 0) ? lo : hi) = mid;
					}

					const double d = norm(sub(p, test::evaluate(segment, 0.5 * (lo + hi))));

					inside = inside || d < h - band;
					near = near || std::fabs(d - h) <= band;
				}

				previous = value;
			}

			// The caps: the end normals' sweep, `extend` beyond the ends.
			for(const double t : {0.0, 1.0}) {
				const Point2 e = test::evaluate(segment, t);
				const Point2 d = tangentAt(t);
				const double along = dot(sub(p, e), d) * (t == 0 ? -1 : 1);
				const double across = std::fabs(cross(d, sub(p, e)));

				if(along >= -band && along <= extend + band && across <= h + band) {
					if(along > band && along < extend - band && across < h - band) inside = true;
					else near = true;
				}
			}

			if(near && !inside) return std::nullopt;

			return inside;
		};
		int tested = 0;

		EXPECT_EQ(regionMismatches(stroked.toCurves(), classify, 2 * band, 90, tested), 0) << name(cap);
		EXPECT_GT(tested, 6000);
	}
}

TEST(CanvasStroke, OutlineStaysWithinToleranceOfTheExactOffset) {
	// Smooth centerlines whose curvature radius exceeds half the width: with round caps the whole
	// outline lies on the offset curves or the cap arcs, all at exactly half the width.
	struct Case {
		const char* name;
		Path path;
		double width;
		double bound; // in widths
	};

	std::vector<Case> cases;

	{
		Path p;

		p.moveTo(0.1_cv, 0.5_cv).quadTo(0.25_cv, 0.05_cv, 0.5_cv, 0.5_cv).quadTo(0.75_cv, 0.95_cv, 0.9_cv, 0.5_cv);
		cases.push_back({"quadratic S-curve", p, 0.06, double(canvas::STROKE_TOLERANCE)});
	}
	{
		Path p;

		p.circle(0.5_cv, 0.5_cv, 0.3_cv);
		cases.push_back({"circle", p, 0.1, double(canvas::STROKE_TOLERANCE)});
	}
	{
		Path p;

		p.moveTo(0, 0).bezierTo(0.3_cv, 0.6_cv, 0.7_cv, -0.6_cv, 1, 0);
		cases.push_back({"cubic S-curve", p, 0.05, double(canvas::STROKE_TOLERANCE)});
	}

	for(Case& c : cases) {
		Path stroked = c.path;

		stroked.setLineCap(LineCap::Round);
		stroked.strokePath(cv(c.width));

		const double h = 0.5 * c.width;
		double outward = 0;

		// Every outline point is at half the width from the centerline.
		for(const canvas::SubPath& sub : stroked.subPaths()) {
			for(const canvas::PathSegment& s : sub.segments) {
				for(int k = 0; k <= 32; k++) {
					const double d = test::distanceToPath(c.path, test::evaluate(s, k / 32.0));

					outward = std::max(outward, std::fabs(d - h));
				}
			}
		}

		// Every point of the exact offset curves is on the outline.
		double inward = 0;
		const Curves outline = stroked.toCurves();

		for(const canvas::SubPath& centerline : c.path.subPaths()) {
			for(const canvas::PathSegment& s : centerline.segments) {
				for(int k = 0; k <= 200; k++) {
					const double t = k / 200.0;
					const Point2 a = test::evaluate(s, std::max(0.0, t - 1e-7));
					const Point2 b = test::evaluate(s, std::min(1.0, t + 1e-7));
					const Point2 m = test::evaluate(s, t);
					const double l = norm(sub(b, a));
					const Point2 n = {-(b.y - a.y) / l * h, (b.x - a.x) / l * h};

					for(double side : {-1.0, 1.0}) {
						const Point2 q = {m.x + side * n.x, m.y + side * n.y};

						inward = std::max(inward, test::distanceToCurves(outline, q));
					}
				}
			}
		}

		std::cout << "[canvas] stroke offset error, " << c.name << ": outline->offset " << outward / c.width
				  << " widths, offset->outline " << inward / c.width << " widths (bound " << c.bound << "), "
				  << outline.size() << " curves\n";
		EXPECT_LE(outward, c.bound * c.width) << c.name;
		EXPECT_LE(inward, c.bound * c.width) << c.name;
	}
}

TEST(CanvasStroke, WindingAndSubPathSeparation) {
	Path lines;

	// Two separate segments, stroked: two rectangles, nothing in between.
	lines.moveTo(0, 0).lineTo(1, 0).moveTo(0, 1).lineTo(1, 1);
	lines.strokePath(0.2_cv);

	Curves outline = lines.toCurves();

	EXPECT_EQ(splitContours(outline).size(), 2u);
	EXPECT_NEAR(exact::signedArea(outline), 0.4, 1e-6);
	EXPECT_EQ(exact::windingNumber(outline, 0.5, 0.5), 0);

	// cw = true winds clockwise: a punch-out of a counter-clockwise fill.
	Path ring;

	ring.circle(0, 0, 1);
	ring.strokePath(0.2_cv, true);
	EXPECT_LT(relativeError(-exact::signedArea(ring.toCurves()), std::numbers::pi * (1.1 * 1.1 - 0.9 * 0.9)), 1e-4);

	Path punched;

	punched.circle(0, 0, 1.5_cv);
	punched.addPath(ring);
	EXPECT_EQ(exact::windingNumber(punched.toCurves(), 1.0, 0.0), 0);
	EXPECT_EQ(exact::windingNumber(punched.toCurves(), 0.5, 0.0), 1);

	// Earlier outlines are not stroked again.
	Path twice;

	twice.moveTo(0, 0).lineTo(1, 0);
	twice.strokePath(0.1_cv);
	twice.moveTo(0, 1).lineTo(1, 1);
	twice.strokePath(0.1_cv);
	EXPECT_NEAR(exact::signedArea(twice.toCurves()), 0.2, 1e-6);
}

TEST(CanvasStroke, ZeroLengthSubPathsDrawTheirCap) {
	for(LineCap cap : CAPS) {
		Path p;

		p.setLineCap(cap).moveTo(0.5_cv, 0.5_cv).lineTo(0.5_cv, 0.5_cv);

		const bool drew = p.strokePath(0.2_cv);
		const double area = exact::signedArea(p.toCurves());

		if(cap == LineCap::Butt) {
			EXPECT_FALSE(drew);
			EXPECT_TRUE(p.empty());
		} else if(cap == LineCap::Square) {
			EXPECT_NEAR(area, 0.04, 1e-7);
		} else {
			// A disk of 20 quadratic arcs (radial error below 7.7e-5 of the radius).
			EXPECT_LT(relativeError(area, std::numbers::pi * 0.01), 1e-4);
		}
	}

	// A lone moveTo draws nothing.
	Path lone;

	lone.setLineCap(LineCap::Round).moveTo(0, 0);
	EXPECT_FALSE(lone.strokePath(1));
}

TEST(CanvasStroke, CurveCountDoesNotDependOnScale) {
	const auto count = [](double scale, int which) {
		Path p;

		p.scale(cv(scale), cv(scale));

		if(which == 0) p.circle(0.5_cv, 0.5_cv, 0.4_cv);
		if(which == 1) p.roundedRect(0.1_cv, 0.1_cv, 0.8_cv, 0.8_cv, 0.15_cv);
		if(which == 2) p.moveTo(0.1_cv, 0.5_cv).quadTo(0.25_cv, 0.05_cv, 0.5_cv, 0.5_cv).quadTo(0.75_cv, 0.95_cv, 0.9_cv, 0.5_cv);
		if(which == 3) p.moveTo(0, 0).bezierTo(0.3_cv, 0.6_cv, 0.7_cv, -0.6_cv, 1, 0);

		p.setLineJoin(LineJoin::Round).setLineCap(LineCap::Round);
		p.strokePath(0.06_cv); // in CTM units: scales with the geometry

		return p.toCurves().size();
	};

	const char* names[] = {"circle", "rounded rect", "S-curve", "cubic"};

	for(int which = 0; which < 4; which++) {
		const std::size_t reference = count(1, which);

		std::cout << "[canvas] stroked " << names[which] << ": " << reference << " curves at every scale\n";
		EXPECT_LT(reference, 200u) << names[which];

		for(double scale : {1e-3, 1e-2, 0.1, 10.0, 100.0, 1e3, 1e4}) EXPECT_EQ(count(scale, which), reference) << names[which] << " at " << scale;
	}
}

// A stroke far thinner than the float resolution of its coordinates (the canvas fuzzer's input:
// width 6.5e-27 around a circle of radius 1.5) cannot be approximated within a tolerance relative
// to its width; its offsets are placed to that resolution instead of bisected 12 levels deep
// (4096 pieces per curve and side, half a second per stroke under ASan).
TEST(CanvasStroke, WidthBelowTheCoordinatesResolutionKeepsTheCurveCount) {
	const auto count = [](slug_t width) {
		Path p;

		p.circle(1, 0.0625_cv, 1.5_cv);
		p.setLineJoin(LineJoin::Round).setLineCap(LineCap::Square);
		p.strokePath(width);

		return p.toCurves().size();
	};
	const std::size_t reference = count(0.06_cv);

	EXPECT_LE(count(6.5e-27_cv), reference);
	EXPECT_LE(count(1e-12_cv), reference);
}

TEST(CanvasStroke, CtmScalesTheWidth) {
	Path p;

	p.scale(10, 10).moveTo(0, 0).lineTo(1, 0);
	p.strokePath(0.1_cv);

	// 10 long, 1 wide after the CTM.
	EXPECT_NEAR(exact::signedArea(p.toCurves()), 10.0, 1e-5);
}
