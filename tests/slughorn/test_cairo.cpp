#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <cairo.h>

#include <slughorn/cairo.hpp>
#include <slughorn/detail/cubic_to_quadratic.hpp>
#include <slughorn/exact_coverage.hpp>
#include <slughorn/render.hpp>

#include "coverage_check.hpp"
#include "test_shapes.hpp"

using namespace slughorn;
using namespace slughorn::literals;

namespace {

// Cairo units -> em: the paths below are drawn in a 100-unit space.
const slug_t SCALE = 1_cv / 100_cv;

// Pixels per em of the coverage checks.
constexpr double PIXELS_PER_EM = 64;

// Cairo's own arc flattening tolerance for the tests (user units): its cubic approximation of a
// circle is then 1e-5 em from the true circle, so the comparison measures slughorn alone.
constexpr double ARC_TOLERANCE = 1e-3;

// Segments of the reference circles and cubics (their own error is below 1e-6 em).
constexpr int REFERENCE_SEGMENTS = 1024;

// A context on a 1 x 1 surface: paths do not need pixels.
class Context {
public:
	Context():
		_surface(cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1)),
		_cr(cairo_create(_surface)) {
		cairo_set_tolerance(_cr, ARC_TOLERANCE);
	}

	~Context() {
		cairo_destroy(_cr);
		cairo_surface_destroy(_surface);
	}

	Context(const Context&) = delete;
	Context& operator=(const Context&) = delete;

	cairo_t* get() const { return _cr; }

private:
	cairo_surface_t* _surface;
	cairo_t* _cr;
};

// A frame around the em box [0, w] x [0, h] with a margin, at PIXELS_PER_EM, its left and top
// edges off the pixel grid so that every edge pixel is partially covered.
GridFrame frameAround(double w, double h) {
	const double margin = 3.3 / PIXELS_PER_EM;
	const auto pixels = [&](double extent) { return uint32_t(std::ceil((extent + 2 * margin) * PIXELS_PER_EM)); };

	return {-margin, h + margin, PIXELS_PER_EM, pixels(w), pixels(h)};
}

// Builds the atlas, renders `key` through the bands, and compares with the exact coverage of
// `truth` (the true geometry in the shape's stored coordinates): within `bounds`, which allow for
// edges placed within DEFAULT_CUBIC_TOLERANCE em (1/64 px here) of the truth.
test::ErrorStats renderAgainstExact(Atlas& atlas, const Key& key, const Curves& truth, const test::ErrorBounds& bounds,
	FillRule rule = FillRule::NonZero) {
	atlas.build();

	const Shape* shape = atlas.getShape(key);
	const GridFrame frame = frameAround(double(shape->bearingX) + double(shape->width), double(shape->bearingY));
	const test::ErrorStats stats =
		test::compare(render::decode(atlas, key).renderFrame(frame), exact::coverage(truth, frame, rule));

	test::report(key.str().c_str(), stats);
	test::expectWithin(stats, bounds, key.str());

	return stats;
}

// A circle of radius r around (cx, cy) in em, shifted by -(dx, dy).
Curves trueCircle(double cx, double cy, double r, const Transform& shift, bool clockwise = false) {
	return test::circle(cx - double(shift.x), cy - double(shift.y), r, REFERENCE_SEGMENTS, clockwise);
}

// The point at t of a cubic (double precision).
double cubicAt(double p0, double p1, double p2, double p3, double t) {
	const double s = 1 - t;

	return s * s * s * p0 + 3 * s * s * t * p1 + 3 * s * t * t * p2 + t * t * t * p3;
}

// The contour "cubic p0..p3, then a line back to p0", in em and shifted by -shift, flattened finely.
Curves trueCubicContour(const double (&x)[4], const double (&y)[4], double scale, const Transform& shift) {
	std::vector<double> points;

	for(int i = 0; i <= REFERENCE_SEGMENTS; i++) {
		const double t = double(i) / REFERENCE_SEGMENTS;

		points.push_back(cubicAt(x[0], x[1], x[2], x[3], t) * scale - double(shift.x));
		points.push_back(cubicAt(y[0], y[1], y[2], y[3], t) * scale - double(shift.y));
	}

	return test::polygon(points);
}

std::string errorOf(const std::function<void()>& call) {
	try {
		call();
	} catch(const std::exception& error) {
		return error.what();
	}

	return "no exception";
}

} // namespace

TEST(Cairo, RectangleMatchesExactCoverage) {
	const Context cr;
	Atlas atlas;

	cairo_rectangle(cr.get(), 10, 20, 50, 30);

	const Transform t = cairo::loadShape(cr.get(), atlas, "rect", SCALE);
	const double s = SCALE;
	const Shape* shape = atlas.getShape("rect");

	ASSERT_NE(shape, nullptr);
	EXPECT_EQ(t.x, cv(10 * s));
	EXPECT_EQ(t.y, cv(20 * s));
	EXPECT_EQ(shape->originX, t.x);
	EXPECT_EQ(shape->originY, t.y);
	EXPECT_EQ(shape->curves.size(), 4u);
	EXPECT_EQ(shape->bearingX, 0);
	EXPECT_NEAR(shape->width, 0.5, 1e-6);
	EXPECT_NEAR(shape->height, 0.3, 1e-6);

	renderAgainstExact(atlas, "rect",
		test::rectangle(10 * s - t.x, 20 * s - t.y, 60 * s - t.x, 50 * s - t.y), {0.00077, 0.0128});
}

TEST(Cairo, ArcCircleMatchesExactCoverage) {
	const Context cr;
	Atlas atlas;

	cairo_arc(cr.get(), 50, 50, 40, 0, 2 * std::numbers::pi);
	cairo_close_path(cr.get());

	const Transform t = cairo::loadShape(cr.get(), atlas, "circle", SCALE);
	const double s = SCALE;

	EXPECT_NEAR(t.x, 0.1, 1e-4);
	EXPECT_NEAR(t.y, 0.1, 1e-4);
	renderAgainstExact(atlas, "circle", trueCircle(50 * s, 50 * s, 40 * s, t), {0.0014, 0.0084});
}

TEST(Cairo, RingOfOppositeArcsMatchesExactCoverage) {
	const Context cr;
	Atlas atlas;

	cairo_arc(cr.get(), 50, 50, 45, 0, 2 * std::numbers::pi);
	cairo_close_path(cr.get());
	cairo_new_sub_path(cr.get());
	cairo_arc_negative(cr.get(), 50, 50, 25, 2 * std::numbers::pi, 0);
	cairo_close_path(cr.get());

	const Transform t = cairo::loadShape(cr.get(), atlas, "ring", SCALE);
	const double s = SCALE;

	EXPECT_EQ(atlas.getShapeContours("ring").size(), 2u);
	renderAgainstExact(atlas, "ring",
		test::joined(trueCircle(50 * s, 50 * s, 45 * s, t), trueCircle(50 * s, 50 * s, 25 * s, t, true)), {0.0026, 0.0127});
}

TEST(Cairo, CubicsMatchExactCoverage) {
	// A dome and an S whose chord crosses it (two lobes of opposite winding), and the bounds of
	// each.
	const std::vector<std::pair<std::vector<double>, std::vector<double>>> cubics = {
		{{10, 10, 90, 90}, {80, 5, 5, 80}},
		{{10, 95, 5, 90}, {10, 10, 90, 90}},
	};
	const test::ErrorBounds bounds[] = {{0.00134, 0.0094}, {0.00148, 0.0084}};
	int n = 0;

	for(const auto& [xs, ys] : cubics) {
		const Context cr;
		Atlas atlas;
		const test::ErrorBounds& bound = bounds[n];
		const std::string key = "cubic" + std::to_string(n++);
		const double x[4] = {xs[0], xs[1], xs[2], xs[3]};
		const double y[4] = {ys[0], ys[1], ys[2], ys[3]};

		cairo_move_to(cr.get(), x[0], y[0]);
		cairo_curve_to(cr.get(), x[1], y[1], x[2], y[2], x[3], y[3]);
		cairo_close_path(cr.get());

		const Transform t = cairo::loadShape(cr.get(), atlas, key, SCALE);

		renderAgainstExact(atlas, key, trueCubicContour(x, y, SCALE, t), bound);
	}
}

TEST(Cairo, CubicsGoThroughTheSharedConverter) {
	const Context cr;

	cairo_move_to(cr.get(), 0, 0);
	cairo_curve_to(cr.get(), 0, 100, 100, 100, 100, 0);

	// Unshifted (autoMetrics false): the curves are the converter's output plus the closing line.
	const auto [info, transform] = cairo::decomposePath(cr.get(), SCALE, false);
	const double s = SCALE;
	Curves expected;

	appendCubicAsQuadratics(expected, 0, 0, 0, 100 * s, 100 * s, 100 * s, 100 * s, 0);
	// A bounded-error conversion, not a blind midpoint split.
	EXPECT_GT(expected.size(), 2u);
	expected.push_back(test::line(100 * s, 0, 0, 0));

	EXPECT_EQ(info.curves, expected);
	EXPECT_EQ(transform, Transform{});
	EXPECT_FALSE(info.autoMetrics);
}

TEST(Cairo, DecomposedTransformIsWhatTheAtlasReturns) {
	const std::vector<std::pair<Origin, Transform>> cases = {
		{Origin(), {cv(20 * 0.01), cv(10 * 0.01)}},
		{Origin(Origin::Type::Centered), {cv(45 * 0.01), cv(35 * 0.01)}},
		// An explicit pivot is given in Cairo units, like the path.
		{Origin(30_cv, 40_cv), {cv(30 * double(SCALE)), cv(40 * double(SCALE))}},
	};

	for(const auto& [origin, want] : cases) {
		const Context cr;
		Atlas atlas;

		cairo_rectangle(cr.get(), 20, 10, 50, 50);

		auto [info, transform] = cairo::decomposePath(cr.get(), SCALE, true, origin);

		EXPECT_NEAR(transform.x, want.x, 1e-7);
		EXPECT_NEAR(transform.y, want.y, 1e-7);
		EXPECT_EQ(atlas.addShape("r", info), transform);
		EXPECT_EQ(atlas.getShape("r")->originX, transform.x);

		// loadShape stores the same shape and returns the same Transform.
		Atlas other;

		EXPECT_EQ(cairo::loadShape(cr.get(), other, "r", SCALE, true, origin), transform);
		EXPECT_EQ(other.getShape("r")->curves, atlas.getShape("r")->curves);
	}
}

TEST(Cairo, WithoutAutoMetricsCurvesStayAsAuthored) {
	const Context cr;
	Atlas atlas;

	cairo_rectangle(cr.get(), 20, 10, 50, 50);

	const auto [info, transform] = cairo::decomposePath(cr.get(), SCALE, false);

	EXPECT_EQ(cairo::loadShape(cr.get(), atlas, "r", SCALE, false), Transform{});

	const Shape* shape = atlas.getShape("r");

	EXPECT_EQ(shape->curves, info.curves);
	EXPECT_EQ(shape->bearingX, cv(20 * double(SCALE)));
	EXPECT_NEAR(shape->bearingY, 0.6, 1e-6);
}

TEST(Cairo, FillRuleComesFromTheContext) {
	const Context cr;
	Atlas atlas;

	cairo_set_fill_rule(cr.get(), CAIRO_FILL_RULE_EVEN_ODD);
	cairo_rectangle(cr.get(), 0, 0, 60, 60);
	cairo_rectangle(cr.get(), 40, 40, 60, 60);

	const Transform t = cairo::loadShape(cr.get(), atlas, "xor", SCALE);

	EXPECT_EQ(atlas.getShape("xor")->fillRule, FillRule::EvenOdd);

	const double s = SCALE;
	const Curves truth = test::joined(test::rectangle(0 - t.x, 0 - t.y, 60 * s - t.x, 60 * s - t.y),
		test::rectangle(40 * s - t.x, 40 * s - t.y, 100 * s - t.x, 100 * s - t.y));

	renderAgainstExact(atlas, "xor", truth, {0.000156, 0.0039}, FillRule::EvenOdd);
	// The overlap is a hole.
	EXPECT_EQ(render::decode(atlas, "xor").renderSample(0.5_cv, 0.5_cv).fill, 0);
}

TEST(Cairo, OpenSubpathsAreClosedLikeCairoFills) {
	const Context cr;

	cairo_move_to(cr.get(), 0, 0);
	cairo_line_to(cr.get(), 100, 0);
	cairo_line_to(cr.get(), 0, 100);
	cairo_move_to(cr.get(), 200, 200);
	cairo_line_to(cr.get(), 300, 200);
	cairo_line_to(cr.get(), 300, 300);

	const auto [info, transform] = cairo::decomposePath(cr.get(), SCALE, false);
	const Contours contours = splitContours(info.curves);

	ASSERT_EQ(contours.size(), 2u);

	for(const Curves& contour : contours) {
		EXPECT_EQ(contour.size(), 3u);
		EXPECT_EQ(contour.back().x3, contour.front().x1);
		EXPECT_EQ(contour.back().y3, contour.front().y1);
	}
}

TEST(Cairo, PathIsReadUnderTheCurrentTransform) {
	const Context cr;

	cairo_rectangle(cr.get(), 10, 20, 30, 40);
	// Flipping after the path is built mirrors Cairo's y-down canvas into y-up em-space.
	cairo_scale(cr.get(), 1, -1);

	const auto [info, transform] = cairo::decomposePath(cr.get(), 1, true);

	EXPECT_EQ(transform.x, 10);
	EXPECT_EQ(transform.y, -60);
}

TEST(Cairo, EmptyPathGivesAnEmptyShape) {
	const Context cr;
	Atlas atlas;

	EXPECT_EQ(cairo::loadShape(cr.get(), atlas, "nothing"), Transform{});
	ASSERT_NE(atlas.getShape("nothing"), nullptr);
	EXPECT_TRUE(atlas.getShape("nothing")->empty());
}

TEST(Cairo, ExistingKeyKeepsItsShapeAndTransform) {
	const Context cr;
	Atlas atlas;

	cairo_rectangle(cr.get(), 10, 20, 30, 40);

	const Transform first = cairo::loadShape(cr.get(), atlas, "r", SCALE);

	cairo_new_path(cr.get());
	cairo_rectangle(cr.get(), 70, 80, 5, 5);

	EXPECT_EQ(cairo::loadShape(cr.get(), atlas, "r", SCALE), first);
	EXPECT_EQ(atlas.shapes().size(), 1u);
	EXPECT_NEAR(atlas.getShape("r")->width, 0.3, 1e-6);
}

TEST(Cairo, BadArgumentsAndBrokenContextsSayWhatIsWrong) {
	const Context cr;
	Atlas atlas;

	EXPECT_EQ(errorOf([&] { cairo::decomposePath(nullptr); }), "slughorn::cairo::decomposePath: null cairo_t");
	EXPECT_EQ(errorOf([&] { cairo::loadShape(cr.get(), atlas, "k", 0_cv); }),
		"slughorn::cairo::decomposePath: scale 0.000000 must be positive and finite");
	EXPECT_NE(errorOf([&] { cairo::decomposePath(cr.get(), std::nanf("")); }).find("must be positive and finite"),
		std::string::npos);

	// A context in an error state (cairo_create on no surface).
	cairo_t* broken = cairo_create(nullptr);

	EXPECT_EQ(errorOf([&] { cairo::decomposePath(broken); }),
		std::string("slughorn::cairo::decomposePath: cannot read the path: ") +
			cairo_status_to_string(CAIRO_STATUS_NULL_POINTER));
	cairo_destroy(broken);

	// After build(), a shape waits for the next one.
	atlas.build();
	cairo_rectangle(cr.get(), 0, 0, 1, 1);
	EXPECT_NO_THROW(cairo::loadShape(cr.get(), atlas, "late"));
	EXPECT_TRUE(atlas.hasPendingChanges());
	EXPECT_EQ(atlas.getShape("k"), nullptr);
}
