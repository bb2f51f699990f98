// The Canvas API contract (user guide section 7): the nine core patterns as written, shape helpers
// and their areas, the transform stack, commits, composites, gradients, splits, bad input.

#include <gtest/gtest.h>

#include "expect_error.hpp"

#include <cmath>
#include <iostream>
#include <numbers>

#include <slughorn/canvas.hpp>
#include <slughorn/exact_coverage.hpp>

#include "canvas_geometry.hpp"

using namespace slughorn;
using namespace slughorn::literals;
using slughorn::canvas::Canvas;
using slughorn::canvas::Path;

namespace {

constexpr Color RED{1, 0, 0, 1};
constexpr Color GREEN{0, 1, 0, 1};
constexpr Color BLUE{0, 0, 1, 1};
constexpr Color WHITE{1, 1, 1, 1};
constexpr Color DARK{0.1f, 0.1f, 0.1f, 1};
constexpr Color HAND_COLOR{0.8f, 0.2f, 0.2f, 1};

constexpr slug_t CX = 0.5_cv;
constexpr slug_t CY = 0.5_cv;
constexpr slug_t TICK_INNER = 0.35_cv;
constexpr slug_t TICK_OUTER = 0.45_cv;
constexpr slug_t TICK_WIDTH = 0.02_cv;
constexpr slug_t HAND_LENGTH = 0.3_cv;
constexpr slug_t HAND_WIDTH = 0.03_cv;

// Pixels per em of the area measurements.
constexpr double AREA_PPEM = 512;

// Area of a shape registered under `key` (builds the atlas).
double builtArea(Atlas& atlas, const Key& key) {
	if(!atlas.is_built()) atlas.build();

	return test::coveredArea(atlas, key, AREA_PPEM);
}

// Signed area of a shape's stored curves (exact; equal to its filled area when nothing overlaps).
double curveArea(const Atlas& atlas, const Key& key) {
	return exact::signedArea(atlas.getShape(key)->curves);
}

// An offset within STROKE_TOLERANCE * width on both sides moves a stroke's area by at most
// twice that, relative.
constexpr double STROKE_AREA_BOUND = 2 * double(canvas::STROKE_TOLERANCE);

double relativeError(double value, double expected) {
	return std::fabs(value - expected) / std::fabs(expected);
}

// Length of a path's segments by fine chords (independent of Path::arcLength).
double chordLength(const Path& path) {
	double length = 0;

	for(const auto& sub : path.subPaths()) {
		for(const auto& s : sub.segments) {
			test::Point2 previous = test::evaluate(s, 0);

			for(int i = 1; i <= 4096; i++) {
				const test::Point2 p = test::evaluate(s, i / 4096.0);

				length += std::hypot(p.x - previous.x, p.y - previous.y);
				previous = p;
			}
		}
	}

	return length;
}

using slughorn::test::expectThrowsWith;

} // namespace

// --- 7.3 core patterns ---------------------------------------------------------------------------

TEST(CanvasPatterns, SingleLayerFillAutoKey) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas.beginPath()
		.moveTo(0.5_cv, 0.9_cv)
		.lineTo(0.9_cv, 0.1_cv)
		.lineTo(0.1_cv, 0.1_cv)
		.closePath()
		.fill(RED)
	;

	canvas.finalize("my_triangle");

	const CompositeShape* composite = atlas.getComposite("my_triangle");

	ASSERT_NE(composite, nullptr);
	ASSERT_EQ(composite->size(), 1u);
	EXPECT_EQ((*composite)[0].key, Key("shape_0"));
	EXPECT_EQ((*composite)[0].color, RED);
	EXPECT_NEAR((*composite)[0].transform.x, 0.1, 1e-7);
	EXPECT_NEAR((*composite)[0].transform.y, 0.1, 1e-7);
	EXPECT_LT(relativeError(builtArea(atlas, "shape_0"), 0.32), 1e-4);
}

TEST(CanvasPatterns, NamedShape) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas.circle(0.5_cv, 0.5_cv, 0.4_cv).fill(BLUE, 1_cv, "circle_shape");
	canvas.finalize("circle_composite");

	ASSERT_NE(atlas.getShape("circle_shape"), nullptr);
	EXPECT_EQ(atlas.getComposite("circle_composite")->layer("circle_shape").color, BLUE);
	EXPECT_LT(relativeError(builtArea(atlas, "circle_shape"), std::numbers::pi * 0.16), 2e-4);
}

TEST(CanvasPatterns, MultiLayerComposite) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas.rect(0.05_cv, 0.05_cv, 0.9_cv, 0.9_cv).fill(RED);
	canvas.circle(0.5_cv, 0.5_cv, 0.35_cv).fill(BLUE);
	canvas.roundedRect(0.25_cv, 0.25_cv, 0.5_cv, 0.5_cv, 0.08_cv).fill(GREEN);
	canvas.finalize("layered_icon");

	const CompositeShape& icon = *atlas.getComposite("layered_icon");

	ASSERT_EQ(icon.size(), 3u);
	EXPECT_EQ(icon[0].color, RED);
	EXPECT_EQ(icon[1].color, BLUE);
	EXPECT_EQ(icon[2].color, GREEN);

	// Each helper replaced the path: every shape has exactly its own area.
	const double r = 0.08;

	EXPECT_LT(relativeError(builtArea(atlas, icon[0].key), 0.81), 1e-4);
	EXPECT_LT(relativeError(builtArea(atlas, icon[1].key), std::numbers::pi * 0.35 * 0.35), 2e-4);
	EXPECT_LT(relativeError(builtArea(atlas, icon[2].key), 0.25 - (4 - std::numbers::pi) * r * r), 2e-4);
}

TEST(CanvasPatterns, GeometryOnlyShape) {
	Atlas atlas;
	Canvas canvas(atlas);

	const bool defined = canvas
		.roundedRect(0.1_cv, 0.1_cv, 0.8_cv, 0.8_cv, 0.15_cv)
		// No Layer; the shape lives in the Atlas with no color attached.
		.defineShape("rrect_geom")
	;

	EXPECT_TRUE(defined);
	ASSERT_NE(atlas.getShape("rrect_geom"), nullptr);
	EXPECT_TRUE(canvas.finalize().empty());
	// A second definition under the same key keeps the first.
	EXPECT_FALSE(canvas.circle(0.5_cv, 0.5_cv, 0.1_cv).defineShape("rrect_geom"));
	EXPECT_LT(relativeError(builtArea(atlas, "rrect_geom"), 0.64 - (4 - std::numbers::pi) * 0.15 * 0.15), 2e-4);
}

TEST(CanvasPatterns, StrokeAsCommitVerb) {
	Atlas atlas;
	Canvas canvas(atlas);

	const Layer layer = canvas
		.beginPath()
		.moveTo(0.1_cv, 0.5_cv)
		.quadTo(0.25_cv, 0.05_cv, 0.5_cv, 0.5_cv)
		.quadTo(0.75_cv, 0.95_cv, 0.9_cv, 0.5_cv)
		.stroke(0.06_cv, WHITE)
	;

	canvas.finalize("scurve_stroke");

	Path centerline;

	centerline.moveTo(0.1_cv, 0.5_cv).quadTo(0.25_cv, 0.05_cv, 0.5_cv, 0.5_cv).quadTo(0.75_cv, 0.95_cv, 0.9_cv, 0.5_cv);

	// Butt caps, no self-overlap: the stroke's area is its length times its width.
	const double expected = chordLength(centerline) * 0.06;
	const double area = curveArea(atlas, layer.key);

	std::cout << "[canvas] S-curve stroke area " << area << ", length * width " << expected << ", relative error "
			  << relativeError(area, expected) << "\n";
	EXPECT_LT(relativeError(area, expected), STROKE_AREA_BOUND);
	EXPECT_EQ(atlas.getComposite("scurve_stroke")->size(), 1u);
}

TEST(CanvasPatterns, StrokePathThenDefineShape) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas
		.beginPath()
		.moveTo(0.2_cv, 0.85_cv)
		.quadTo(0.1_cv, 0.5_cv, 0.5_cv, 0.5_cv)
	;

	const Path centerline = canvas.path();

	EXPECT_TRUE(canvas.strokePath(0.08_cv));
	EXPECT_TRUE(canvas.defineShape("scurve_geom"));
	EXPECT_TRUE(canvas.finalize().empty());
	EXPECT_LT(relativeError(curveArea(atlas, "scurve_geom"), chordLength(centerline) * 0.08), STROKE_AREA_BOUND);
}

TEST(CanvasPatterns, TransformStackBakedTicks) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas.beginPath();

	for(int i = 0; i < 12; i++) {
		canvas
			.save()
			.translate(CX, CY)
			.rotate(cv(i) * 2_cv * M_PI / 12_cv)
			.moveTo(0_cv, TICK_INNER)
			.lineTo(0_cv, TICK_OUTER)
		;

		canvas.strokePath(TICK_WIDTH); // returns bool – chain ends here
		canvas.restore();
	}

	const Layer ticks = canvas.fill(DARK, 1_cv, "clock_ticks", Origin(Origin::Type::Centered));

	canvas.finalize("clock_ticks_composite");

	// One atlas entry of 12 separate tick rectangles, pivoted at the ring's center.
	EXPECT_EQ(atlas.getShapeContours("clock_ticks").size(), 12u);
	EXPECT_NEAR(ticks.transform.x, CX, 1e-6);
	EXPECT_NEAR(ticks.transform.y, CY, 1e-6);
	EXPECT_EQ(canvas.path().getTransform(), Matrix::identity());
	EXPECT_LT(relativeError(curveArea(atlas, "clock_ticks"), 12 * 0.1 * 0.02), 1e-5);
}

TEST(CanvasPatterns, ExplicitPivotOrigin) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas.moveTo(CX, CY).lineTo(CX, CY + HAND_LENGTH);

	const Layer hand = canvas.stroke(
		HAND_WIDTH, HAND_COLOR, 1_cv,
		"clock_hand",
		Origin(CX, CY) // pivot = stroke base, stored in Layer::transform.x/y
	);

	canvas.finalize("clock_hand_composite");

	EXPECT_EQ(hand.transform.x, CX);
	EXPECT_EQ(hand.transform.y, CY);
	EXPECT_EQ(hand.color, HAND_COLOR);

	// The curves are stored relative to the pivot: the base's center is the local origin.
	const Shape& shape = *atlas.getShape("clock_hand");

	EXPECT_NEAR(shape.bearingX, -0.5 * HAND_WIDTH, 1e-7);
	EXPECT_NEAR(shape.bearingY, HAND_LENGTH, 1e-7);
	EXPECT_LT(relativeError(curveArea(atlas, "clock_hand"), HAND_LENGTH * HAND_WIDTH), 1e-5);
}

TEST(CanvasPatterns, StandalonePathArcLengthSampling) {
	Atlas atlas;
	Canvas canvas(atlas);
	slughorn::canvas::Path p;

	p
		.moveTo(0_cv, 0_cv)
		.lineTo(0.3_cv, 0_cv)
		.quadTo(0.5_cv, 1_cv, 0.7_cv, 0_cv)
		.lineTo(1_cv, 0_cv)
	;

	double previousX = -1;

	for(size_t i = 0; i <= 10; i++) {
		auto s = p.sample(cv(i) / 10_cv);

		std::cout << s.x << ", " << s.y << ", angle=" << s.angle << "\n";

		// The path never moves left, and ends flat on the x axis.
		EXPECT_GE(s.x, previousX);
		previousX = s.x;
	}

	EXPECT_EQ(p.sample(0).x, 0);
	EXPECT_EQ(p.sample(0).angle, 0);
	EXPECT_FLOAT_EQ(p.sample(1).x, 1);

	const auto before = p.subPaths().front().segments.size();

	// Commit via explicit-path overload — p is unchanged.
	canvas.stroke(p, 0.06_cv, WHITE);
	canvas.finalize("sample_path");

	EXPECT_EQ(p.subPaths().size(), 1u);
	EXPECT_EQ(p.subPaths().front().segments.size(), before);
	EXPECT_FALSE(p.subPaths().front().outline);
	EXPECT_EQ(atlas.getComposite("sample_path")->size(), 1u);
}

// --- Path commands and helpers -------------------------------------------------------------------

TEST(CanvasPath, ChainedTriangleFromTheGuide) {
	auto path = Path{}
		.moveTo(0.1_cv, 0.1_cv)
		.lineTo(0.9_cv, 0.1_cv)
		.lineTo(0.5_cv, 0.9_cv)
		.closePath()
		;

	const Curves curves = path.toCurves();

	ASSERT_EQ(curves.size(), 3u);
	EXPECT_EQ(curves.back().x3, curves.front().x1);
	EXPECT_EQ(curves.back().y3, curves.front().y1);
	EXPECT_NEAR(exact::signedArea(curves), 0.32, 1e-6);
}

TEST(CanvasPath, HelpersAreaAndOrientation) {
	Path p;

	// Counter-clockwise (positive) areas; the helpers' arcs err by at most 7.7e-5 of the radius.
	EXPECT_NEAR(exact::signedArea(p.rect(0, 0, 2, 3).toCurves()), 6.0, 1e-6);
	EXPECT_LT(relativeError(exact::signedArea(p.circle(1, 2, 0.5_cv).toCurves()), std::numbers::pi * 0.25), 1e-4);
	EXPECT_LT(relativeError(exact::signedArea(p.ellipse(0, 0, 2, 0.5_cv).toCurves()), std::numbers::pi), 1e-4);
	EXPECT_LT(relativeError(exact::signedArea(p.roundedRect(0, 0, 1, 1, 0.5_cv).toCurves()), std::numbers::pi * 0.25), 1e-4);
	// A radius beyond half the side is clamped.
	EXPECT_LT(relativeError(exact::signedArea(p.roundedRect(0, 0, 1, 1, 5).toCurves()), std::numbers::pi * 0.25), 1e-4);
	// Negative extents are normalized.
	EXPECT_GT(exact::signedArea(p.roundedRect(1, 1, -1, -1, 0.1_cv).toCurves()), 0);
	EXPECT_EQ(p.circle(0, 0, 1).subPaths().front().segments.size(), canvas::ARC_SEGMENTS_PER_TURN);
}

TEST(CanvasPath, AreasFromRenderedCoverage) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas.circle(0.5_cv, 0.5_cv, 0.4_cv).defineShape("circle");
	canvas.ellipse(0.5_cv, 0.5_cv, 0.45_cv, 0.2_cv).defineShape("ellipse");
	canvas.roundedRect(0.1_cv, 0.2_cv, 0.8_cv, 0.6_cv, 0.1_cv).defineShape("rounded");
	canvas.circle(0.5_cv, 0.5_cv, 0.3_cv);
	canvas.strokePath(0.1_cv);
	canvas.defineShape("annulus");
	atlas.build();

	const struct {
		const char* key;
		double analytic;
	} cases[] = {
		{"circle", std::numbers::pi * 0.16},
		{"ellipse", std::numbers::pi * 0.45 * 0.2},
		{"rounded", 0.48 - (4 - std::numbers::pi) * 0.01},
		{"annulus", std::numbers::pi * (0.35 * 0.35 - 0.25 * 0.25)},
	};

	for(const auto& c : cases) {
		const double area = test::coveredArea(atlas, c.key, AREA_PPEM);
		const double error = relativeError(area, c.analytic);

		std::cout << "[canvas] area " << c.key << ": rendered " << area << ", analytic " << c.analytic
				  << ", relative error " << error << "\n";
		EXPECT_LT(error, 2e-4) << c.key;
	}
}

TEST(CanvasPath, ArcAppendsAndFollowsDirection) {
	Path p;

	// A pie slice: center, line out, quarter arc counter-clockwise, back.
	p.moveTo(0, 0).arc(0, 0, 1, 0, 0.5 * std::numbers::pi, true).closePath();
	EXPECT_LT(relativeError(exact::signedArea(p.toCurves()), 0.25 * std::numbers::pi), 1e-4);

	// Clockwise (ccw = false) from 0 to pi/2 is the other three quarters, wound clockwise.
	p.clear().moveTo(0, 0).arc(0, 0, 1, 0, 0.5 * std::numbers::pi).closePath();
	EXPECT_LT(relativeError(exact::signedArea(p.toCurves()), -0.75 * std::numbers::pi), 1e-4);

	// Sweeps of 2 pi or more are full circles; arc() without a current point starts at the arc.
	p.clear().arc(0, 0, 1, 0, 7, true);
	EXPECT_EQ(p.subPaths().size(), 1u);
	EXPECT_LT(relativeError(exact::signedArea(p.toCurves()), std::numbers::pi), 1e-4);

	// Angles far from 0 (the canvas fuzzer's 1e22): the sweep is the exact remainder of a turn, so
	// the arc has the pieces of at most one turn, not 1e22 / (2 pi) turns' worth.
	p.clear().moveTo(0, 0).arc(0, 0, 1, 0, -1e22).closePath();
	EXPECT_LE(p.toCurves().size(), 40u);
	p.clear().moveTo(0, 0).arc(0, 0, 1, 1e22, 0).closePath();
	EXPECT_LE(p.toCurves().size(), 40u);
}

TEST(CanvasPath, ArcToRoundsACorner) {
	Path p;

	p.moveTo(0, 0).arcTo(1, 0, 1, 1, 0.25_cv).lineTo(1, 1);

	// Tangent points (0.75, 0) and (1, 0.25), center (0.75, 0.25).
	const auto& segments = p.subPaths().front().segments;

	ASSERT_GE(segments.size(), 3u);
	EXPECT_NEAR(segments.front().end().x, 0.75, 1e-12);
	EXPECT_NEAR(segments.front().end().y, 0, 1e-12);

	const auto& arcEnd = segments[segments.size() - 2].end();

	EXPECT_NEAR(arcEnd.x, 1, 1e-12);
	EXPECT_NEAR(arcEnd.y, 0.25, 1e-12);

	for(std::size_t i = 1; i + 1 < segments.size(); i++) {
		const test::Point2 m = test::evaluate(segments[i], 0.5);

		EXPECT_NEAR(std::hypot(m.x - 0.75, m.y - 0.25), 0.25, 0.25 * 7.7e-5);
	}

	// Collinear points: a plain line.
	p.clear().moveTo(0, 0).arcTo(1, 0, 2, 0, 0.5_cv);
	EXPECT_EQ(p.subPaths().front().segments.size(), 1u);
}

TEST(CanvasPath, CubicsKeepExactAndConvertWithinRelativeTolerance) {
	Path p;

	p.moveTo(0, 0).bezierTo(0, 1, 1, 1, 1, 0).closePath();

	EXPECT_EQ(p.subPaths().front().segments.front().kind, canvas::PathSegment::Kind::Cubic);

	const Curves curves = p.toCurves();

	// Every stored point of the quadratics is within the tolerance of the cubic.
	const auto& cubic = p.subPaths().front().segments.front();

	for(std::size_t i = 0; i + 1 < curves.size(); i++) {
		for(int k = 0; k <= 16; k++) {
			const test::Point2 q = test::evaluate(curves[i], k / 16.0);

			EXPECT_LE(test::distanceTo(cubic, q), double(canvas::CUBIC_RELATIVE_TOLERANCE) * 1.0 + 1e-7);
		}
	}

	// The same cubic scaled by 1e4 has the same number of quadratics.
	Path big;

	big.scale(1e4_cv, 1e4_cv).moveTo(0, 0).bezierTo(0, 1, 1, 1, 1, 0).closePath();
	EXPECT_EQ(big.toCurves().size(), curves.size());
}

TEST(CanvasPath, FillClosesOpenSubPathsWithoutConnectingThem) {
	Path p;

	// Two open triangles: each closes onto itself, never onto the other.
	p.moveTo(0, 0).lineTo(1, 0).lineTo(0, 1);
	p.moveTo(2, 0).lineTo(3, 0).lineTo(2, 1);

	const Curves curves = p.toCurves();

	EXPECT_EQ(splitContours(curves).size(), 2u);
	EXPECT_NEAR(exact::signedArea(curves), 1.0, 1e-6);

	// Mixed segments at awkward commit scales: every contour is closed exactly (same floats).
	Path mixed;

	mixed.moveTo(0.1_cv, 0.1_cv).bezierTo(0.3_cv, 0.9_cv, 0.6_cv, -0.2_cv, 0.9_cv, 0.4_cv).arcTo(0.9_cv, 0.9_cv, 0.4_cv, 0.9_cv, 0.2_cv);
	mixed.quadTo(0.2_cv, 0.8_cv, 0.15_cv, 0.5_cv);
	mixed.addPath(Path{}.roundedRect(1, 0, 0.5_cv, 0.3_cv, 0.1_cv));

	for(slug_t scale : {0.0137_cv, 3.7_cv, 1e4_cv}) {
		const Contours contours = splitContours(mixed.toCurves(scale));

		ASSERT_EQ(contours.size(), 2u) << scale;

		for(const Curves& contour : contours) {
			EXPECT_EQ(contour.back().x3, contour.front().x1) << scale;
			EXPECT_EQ(contour.back().y3, contour.front().y1) << scale;
		}
	}
}

TEST(CanvasPath, TransformStack) {
	Path p;

	p.translate(1, 2).save().scale(2, 2).rotate(0.5 * std::numbers::pi);

	Matrix m = p.getTransform();

	EXPECT_NEAR(m.xx, 0, 1e-7);
	EXPECT_NEAR(m.yx, 2, 1e-7);
	EXPECT_NEAR(m.xy, -2, 1e-7);
	EXPECT_NEAR(m.x0, 1, 1e-7);

	// Geometry is baked with the CTM of its command; later CTM changes do not move it.
	p.moveTo(1, 0);
	p.restore();
	p.lineTo(1, 0);

	const auto& s = p.subPaths().front();

	EXPECT_NEAR(s.start.x, 1, 1e-12);
	EXPECT_NEAR(s.start.y, 4, 1e-12);
	EXPECT_NEAR(s.segments.front().end().x, 2, 1e-12);
	EXPECT_NEAR(s.segments.front().end().y, 2, 1e-12);

	// clear() keeps the CTM; restore() without save() is a no-op; setTransform and reset.
	p.clear();
	EXPECT_EQ(p.getTransform(), Matrix::translation(1, 2));
	p.restore().restore();
	EXPECT_EQ(p.getTransform(), Matrix::translation(1, 2));
	p.setTransform(Matrix::scaling(3, 4));
	EXPECT_EQ(p.getTransform(), Matrix::scaling(3, 4));
	p.resetTransform();
	EXPECT_EQ(p.getTransform(), Matrix::identity());

	// save()/restore() also keep the stroke style (HTML Canvas state).
	p.setLineCap(canvas::LineCap::Round).save().setLineCap(canvas::LineCap::Square).setMiterLimit(2).restore();
	EXPECT_EQ(p.strokeStyle().cap, canvas::LineCap::Round);
	EXPECT_EQ(p.strokeStyle().miterLimit, 10);
}

TEST(CanvasPath, AddPathAppendsWithoutConsuming) {
	Atlas atlas;
	Canvas canvas(atlas);
	slughorn::canvas::Path body, detail;

	body.circle(0.5_cv, 0.5_cv, 0.4_cv);
	detail.rect(0.3_cv, 0.3_cv, 0.4_cv, 0.4_cv);

	// one commit covers both sub-paths
	body.addPath(detail);

	const Layer layer = canvas.fill(body, RED);

	EXPECT_EQ(detail.subPaths().size(), 1u);
	EXPECT_EQ(body.subPaths().size(), 2u);
	EXPECT_EQ(atlas.getShapeContours(layer.key).size(), 2u);
}

TEST(CanvasPath, EvenOddFillMakesHoles) {
	Atlas atlas;
	Canvas canvas(atlas);
	Path ring;
	Path inner;

	ring.circle(0.5_cv, 0.5_cv, 0.4_cv);
	inner.circle(0.5_cv, 0.5_cv, 0.2_cv);
	ring.addPath(inner);

	const Layer nonzero = canvas.fill(ring, RED);
	const Layer evenodd = canvas.setFillRule(FillRule::EvenOdd).fill(ring, RED);

	EXPECT_EQ(atlas.getShape(evenodd.key)->fillRule, FillRule::EvenOdd);
	atlas.build();
	EXPECT_LT(relativeError(test::coveredArea(atlas, nonzero.key, AREA_PPEM), std::numbers::pi * 0.16), 2e-4);
	EXPECT_LT(relativeError(test::coveredArea(atlas, evenodd.key, AREA_PPEM), std::numbers::pi * 0.12), 2e-4);
}

// --- Canvas commits and composites ----------------------------------------------------------------

TEST(CanvasCommit, ExplicitPathIsReadNotConsumed) {
	Atlas atlas;
	Canvas canvas(atlas, KeyIterator("icon"));
	Path star;

	star.moveTo(0, 0).lineTo(1, 0).lineTo(0.5_cv, 1).closePath();

	const Layer a = canvas.fill(star, RED);
	const Layer b = canvas.fill(star, BLUE, 1_cv, "blue_star");

	EXPECT_EQ(a.key, Key("icon_0"));
	EXPECT_EQ(b.key, Key("blue_star"));
	EXPECT_EQ(atlas.getShape("icon_0")->curves, atlas.getShape("blue_star")->curves);
	EXPECT_TRUE(canvas.path().empty());

	const CompositeShape cs = canvas.finalize();

	EXPECT_EQ(cs.size(), 2u);
	EXPECT_EQ(cs.layer("blue_star").color, BLUE);
	EXPECT_EQ(atlas.getComposite("anything"), nullptr);
}

TEST(CanvasCommit, AutoKeysSkipTakenNames) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas.rect(0, 0, 1, 1).defineShape("shape_0");

	EXPECT_EQ(canvas.fill(RED).key, Key("shape_1"));
}

TEST(CanvasCommit, ScaleConvertsToEmSpace) {
	Atlas atlas;
	Canvas canvas(atlas);

	// Authored in pixel units, stored at 1/100.
	const Layer layer = canvas.rect(100, 200, 50, 50).fill(RED, 0.01_cv);
	const Shape& shape = *atlas.getShape(layer.key);

	EXPECT_NEAR(layer.transform.x, 1.0, 1e-6);
	EXPECT_NEAR(layer.transform.y, 2.0, 1e-6);
	EXPECT_NEAR(shape.width, 0.5, 1e-6);
	EXPECT_EQ(layer.scale, 1);
}

TEST(CanvasCommit, CompositeLifecycle) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas.rect(0, 0, 1, 1).fill(RED);
	canvas.setAdvance(0.6_cv);
	// The path keeps its geometry after a commit.
	EXPECT_FALSE(canvas.path().empty());

	const CompositeShape first = canvas.finalize("first");

	EXPECT_EQ(first.advance, 0.6_cv);
	EXPECT_EQ(atlas.getComposite("first")->advance, 0.6_cv);
	// finalize() reset the accumulator and the path.
	EXPECT_TRUE(canvas.path().empty());
	EXPECT_TRUE(canvas.finalize().empty());

	canvas.rect(0, 0, 1, 1).fill(RED);
	canvas.beginComposite();
	EXPECT_TRUE(canvas.finalize().empty());

	// A taken composite key is an error that keeps the composite in progress.
	canvas.rect(0, 0, 1, 1).fill(RED);
	expectThrowsWith([&] { canvas.finalize("first"); }, "composite 'first' is already in the atlas");
	EXPECT_EQ(canvas.finalize().size(), 1u);
}

TEST(CanvasCommit, SplitsAndStrategy) {
	Atlas atlas;
	Canvas canvas(atlas);

	canvas.setSplits({0.5_cv}, {0.25_cv, 0.75_cv});
	canvas.rect(0, 0, 1, 1).defineShape("explicit");
	canvas.clearSplits();
	canvas.rect(0, 0, 1, 1).defineShape("automatic");
	canvas.setSplitStrategy([](const Curves& curves) { return Atlas::computeUniformSplits(curves, 4, 2); });
	canvas.rect(0, 0, 1, 1).defineShape("strategy");

	EXPECT_EQ(atlas.getShape("explicit")->splitsX, std::vector<slug_t>{0.5_cv});
	EXPECT_EQ(atlas.getShape("explicit")->splitsY, (std::vector<slug_t>{0.25_cv, 0.75_cv}));
	EXPECT_TRUE(atlas.getShape("automatic")->splitsX.empty());
	EXPECT_EQ(atlas.getShape("strategy")->splitsX.size(), 3u);
	EXPECT_EQ(atlas.getShape("strategy")->splitsY.size(), 1u);
}

// --- Gradients ----------------------------------------------------------------------------------

namespace {

// The gradient parameter an em-space point gets (GradientInfo's definitions).
double gradientT(const GradientInfo& g, double x, double y) {
	slug_t qx = 0;
	slug_t qy = 0;

	g.transform.apply(cv(x), cv(y), qx, qy);

	switch(g.type) {
	case GradientInfo::Type::Linear: return qx;
	case GradientInfo::Type::Radial:
	case GradientInfo::Type::AffineRadial: return (std::hypot(qx, qy) - g.innerRadius) / (1 - g.innerRadius);
	case GradientInfo::Type::Sweep: break;
	}

	double angle = std::atan2(double(qy), double(qx));

	if(angle < 0) angle += 2 * std::numbers::pi;

	return angle * std::sqrt(std::fabs(double(g.transform.determinant()))) / (2 * std::numbers::pi);
}

const std::vector<GradientStop> STOPS = {{0_cv, RED}, {1_cv, BLUE}};

} // namespace

TEST(CanvasGradient, LinearRadialSweepInAuthoringSpace) {
	Atlas atlas;
	Canvas canvas(atlas);

	const auto linear = canvas.createLinearGradient(0.1_cv, 0.5_cv, 0.9_cv, 0.5_cv, STOPS);
	const auto radial = canvas.createRadialGradient(0.5_cv, 0.5_cv, 0.1_cv, 0.4_cv, STOPS);
	const auto sweep = canvas.createSweepGradient(0.5_cv, 0.5_cv, -std::numbers::pi, std::numbers::pi, STOPS);

	EXPECT_EQ(linear.id, 1u);
	EXPECT_EQ(atlas.gradients().size(), 3u);
	EXPECT_NEAR(gradientT(linear.info, 0.1, 0.3), 0, 1e-6);
	EXPECT_NEAR(gradientT(linear.info, 0.9, 0.7), 1, 1e-6);
	EXPECT_NEAR(gradientT(radial.info, 0.6, 0.5), 0, 1e-6);
	EXPECT_NEAR(gradientT(radial.info, 0.5, 0.9), 1, 1e-6);
	EXPECT_EQ(radial.info.type, GradientInfo::Type::Radial);
	EXPECT_NEAR(gradientT(sweep.info, 1.0, 0.5), 0.5, 1e-6);
	EXPECT_NEAR(gradientT(sweep.info, 0.5, 1.0), 0.75, 1e-6);

	// The circle's curves are shifted to its box corner (0.1, 0.1): the layer's gradient is the
	// same gradient in that shifted em space.
	const Layer layer = canvas.circle(0.5_cv, 0.5_cv, 0.4_cv).fillGradient(radial, 1_cv, "named_gradient");
	const GradientInfo& shifted = atlas.gradients()[layer.gradientId - 1];

	EXPECT_EQ(layer.key, Key("named_gradient"));
	EXPECT_FLOAT_EQ(layer.transform.x, 0.1f);
	EXPECT_NEAR(gradientT(shifted, 0.6 - 0.1, 0.5 - 0.1), 0, 1e-6);
	EXPECT_NEAR(gradientT(shifted, 0.5 - 0.1, 0.9 - 0.1), 1, 1e-6);

	const Layer stroked = canvas.beginPath().moveTo(0, 0).lineTo(1, 1).strokeGradient(0.1_cv, linear);
	const GradientInfo& strokeGradient = atlas.gradients()[stroked.gradientId - 1];

	EXPECT_NEAR(gradientT(strokeGradient, 0.1 - stroked.transform.x, 0.5 - stroked.transform.y), 0, 1e-6);
	EXPECT_NEAR(gradientT(strokeGradient, 0.9 - stroked.transform.x, 0.2 - stroked.transform.y), 1, 1e-6);

	// A shape whose box starts at the origin, committed at scale 1, reuses the registered gradient.
	EXPECT_EQ(canvas.beginPath().rect(0, 0, 1, 1).fillGradient(linear).gradientId, linear.id);
}

TEST(CanvasGradient, FollowsTheCtmAndTheCommitScale) {
	Atlas atlas;
	Canvas canvas(atlas);

	// SVG-style authoring: 100 units tall, y down.
	canvas.translate(0, 100).scale(1, -1);

	const auto linear = canvas.createLinearGradient(0, 0, 0, 100, STOPS);
	const auto sweep = canvas.createSweepGradient(50, 50, 0, 0.5 * std::numbers::pi, STOPS);

	// User (0, 0) is baked (0, 100).
	EXPECT_NEAR(gradientT(linear.info, 0, 100), 0, 1e-6);
	EXPECT_NEAR(gradientT(linear.info, 0, 0), 1, 1e-6);
	// User angle pi/4 (down-right on screen) is baked angle -pi/4: half of the quarter sweep.
	EXPECT_NEAR(gradientT(sweep.info, 60, 40), 0.5, 1e-5);

	// A commit at scale 0.01 gets a rescaled copy in em-space.
	const Layer layer = canvas.rect(0, 0, 100, 100).fillGradient(linear, 0.01_cv);
	const GradientInfo& scaled = atlas.gradients()[layer.gradientId - 1];

	EXPECT_NE(layer.gradientId, linear.id);
	EXPECT_NEAR(gradientT(scaled, 0, 1), 0, 1e-6);
	EXPECT_NEAR(gradientT(scaled, 0, 0), 1, 1e-6);

	// Non-uniform CTMs make radials affine and sweeps impossible.
	canvas.resetTransform().scale(2, 1);
	EXPECT_EQ(canvas.createRadialGradient(0, 0, 0, 1, STOPS).info.type, GradientInfo::Type::AffineRadial);
	expectThrowsWith([&] { canvas.createSweepGradient(0, 0, 0, 1, STOPS); }, "not a similarity");
}

TEST(CanvasGradient, BadGradientsAreRejected) {
	Atlas atlas;
	Canvas canvas(atlas);

	expectThrowsWith([&] { canvas.createLinearGradient(1, 1, 1, 1, STOPS); }, "Canvas::createLinearGradient");
	expectThrowsWith([&] { canvas.createRadialGradient(0, 0, 2, 1, STOPS); }, "0 <= r0 < r1");
	expectThrowsWith([&] { canvas.createSweepGradient(0, 0, 0, 0, STOPS); }, "Canvas::createSweepGradient");
	expectThrowsWith([&] { canvas.createLinearGradient(0, 0, 1, 1, {}); }, "no stops");
}

// --- Bad input -----------------------------------------------------------------------------------

TEST(CanvasBadInput, ClearErrorsOrDocumentedNoOps) {
	Atlas atlas;
	Canvas canvas(atlas);
	Path p;
	const slug_t nan = std::numeric_limits<slug_t>::quiet_NaN();
	const slug_t inf = std::numeric_limits<slug_t>::infinity();

	expectThrowsWith([&] { p.moveTo(nan, 0); }, "Path::moveTo: non-finite argument");
	expectThrowsWith([&] { p.lineTo(0, inf); }, "Path::lineTo: non-finite argument");
	expectThrowsWith([&] { p.quadTo(0, 0, nan, 0); }, "Path::quadTo");
	expectThrowsWith([&] { p.bezierTo(0, 0, 0, 0, 0, nan); }, "Path::bezierTo");
	expectThrowsWith([&] { p.rotate(std::nan("")); }, "Path::rotate");
	expectThrowsWith([&] { p.circle(0, 0, -1); }, "negative radius");
	expectThrowsWith([&] { p.roundedRect(0, 0, 1, 1, -1); }, "negative corner radius");
	expectThrowsWith([&] { p.setMiterLimit(0); }, "must be finite and > 0");
	EXPECT_TRUE(p.empty());

	p.moveTo(0, 0).lineTo(1, 0);
	expectThrowsWith([&] { p.strokePath(-1); }, "Path::strokePath: the width -1");
	expectThrowsWith([&] { p.strokePath(nan); }, "Path::strokePath: the width");
	expectThrowsWith([&] { p.sample(std::nan("")); }, "t is NaN");
	expectThrowsWith([&] { Path{}.sample(0.5); }, "the path has no points");
	expectThrowsWith([&] { Path{}.scale(0, 1).moveTo(0, 0).lineTo(1, 1).strokePath(1); }, "singular");

	// Zero-length paths: sampling gives the point, butt-capped strokes draw nothing.
	Path dot;

	dot.moveTo(0.5_cv, 0.5_cv).lineTo(0.5_cv, 0.5_cv);
	EXPECT_EQ(dot.arcLength(), 0);
	EXPECT_EQ(dot.sample(0.7).x, 0.5_cv);
	EXPECT_FALSE(Path(dot).strokePath(0.1_cv));

	// Commits of nothing, taken keys, bad scales, after build.
	expectThrowsWith([&] { canvas.fill(RED); }, "Canvas::fill: the path has no geometry");
	expectThrowsWith([&] { canvas.stroke(dot, 0.1_cv, RED); }, "Canvas::stroke: the path has no geometry");
	canvas.rect(0, 0, 1, 1).fill(RED, 1_cv, "taken");
	expectThrowsWith([&] { canvas.fill(RED, 1_cv, "taken"); }, "shape 'taken' is already in the atlas");
	expectThrowsWith([&] { canvas.fill(RED, -1_cv); }, "the scale -1");
	expectThrowsWith([&] { canvas.setAdvance(nan); }, "non-finite advance");
	// After build(), commits add shapes for the next one.
	atlas.build();
	canvas.rect(0, 0, 1, 1).fill(RED, 1_cv, "late");
	EXPECT_TRUE(atlas.hasPendingChanges());
	atlas.build();
	EXPECT_NE(atlas.getShape("late"), nullptr);
}
