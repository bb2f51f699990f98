// SVG path data through slughorn::svg: every command absolute and relative, implicit repeats,
// smooth-curve reflection, elliptical arcs against the analytic ellipse, and the
// render-up-to-the-error rule.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <slughorn/exact_coverage.hpp>

#include "svg_document.hpp"

using namespace slughorn;
using slughorn::test::importBody;

namespace {

Curves pathCurves(const std::string& d, const std::string& extra = "") {
	const auto svg = importBody("<path d=\"" + d + "\" " + extra + "/>");

	EXPECT_EQ(svg.composite().size(), 1u) << d;
	EXPECT_TRUE(svg.result.warnings.empty()) << (svg.result.warnings.empty() ? "" : svg.result.warnings[0]);

	return svg.composite().empty() ? Curves{} : svg.layerCurves(0);
}

double area(const Curves& curves) {
	return std::fabs(exact::signedArea(curves));
}

// The exact area of the ellipse (center, radii in em) inside each pixel of `frame`: the chord
// length of every column clipped to the pixel row, integrated with the midpoint rule.
std::vector<double> ellipseCoverage(double cx, double cy, double rx, double ry, const GridFrame& frame) {
	constexpr int STEPS = 400;
	std::vector<double> out(std::size_t(frame.width) * frame.height, 0.0);
	const double pixel = 1 / frame.pixelsPerEm;

	for(uint32_t col = 0; col < frame.width; col++) {
		for(int s = 0; s < STEPS; s++) {
			const double x = frame.left + (col + (s + 0.5) / STEPS) * pixel;
			const double u = (x - cx) / rx;

			if(std::fabs(u) >= 1) continue;

			const double half = ry * std::sqrt(1 - u * u);

			for(uint32_t row = 0; row < frame.height; row++) {
				const double top = frame.top - row * pixel, bottom = top - pixel;
				const double inside = std::min(top, cy + half) - std::max(bottom, cy - half);

				if(inside > 0) out[std::size_t(row) * frame.width + col] += inside / pixel / STEPS;
			}
		}
	}

	return out;
}

} // namespace

TEST(SvgPathData, RelativeCommandsDrawWhatTheirAbsoluteFormsDraw) {
	// Every command once, integer coordinates so relative sums are exact.
	const Curves absolute = pathCurves(
		"M10 10 L30 10 H50 V30 C60 30 70 40 70 50 S60 70 50 70 Q40 80 30 70 T10 50 A10 20 0 0 1 10 30 Z");
	const Curves relative = pathCurves(
		"m10 10 l20 0 h20 v20 c10 0 20 10 20 20 s-10 20 -20 20 q-10 10 -20 0 t-20 -20 a10 20 0 0 1 0 -20 z");

	slughorn::test::expectSameCurves(absolute, relative);
	EXPECT_GT(absolute.size(), 10u);
}

TEST(SvgPathData, ImplicitRepeatsAfterAMovetoAreLines) {
	// A triangle of legs 0.8 em: area 0.32 em^2, written with one M and implicit lines.
	EXPECT_NEAR(area(pathCurves("M10 10 90 10 90 90z")), 0.32, 1e-6);
	EXPECT_NEAR(area(pathCurves("m10 10 80 0 0 80z")), 0.32, 1e-6);
	// Repeated L and separators of every kind.
	EXPECT_NEAR(area(pathCurves("M10,10L90,10,90,90Z")), 0.32, 1e-6);
	EXPECT_NEAR(area(pathCurves("M1e1 10 L+9e1 1e1 90 .9e2z")), 0.32, 1e-6);
}

TEST(SvgPathData, SmoothCurvesReflectThePreviousControlPoint) {
	slughorn::test::expectSameCurves(pathCurves("M10 50 C10 10 50 10 50 50 S90 90 90 50 Z"),
		pathCurves("M10 50 C10 10 50 10 50 50 C50 90 90 90 90 50 Z"));
	slughorn::test::expectSameCurves(pathCurves("M10 50 Q30 10 50 50 T90 50 Z"), pathCurves("M10 50 Q30 10 50 50 Q70 90 90 50 Z"));
	// After a command of another kind the control point is the current point.
	slughorn::test::expectSameCurves(pathCurves("M10 50 L20 50 S40 10 60 50 Z"), pathCurves("M10 50 L20 50 C20 50 40 10 60 50 Z"));
	slughorn::test::expectSameCurves(pathCurves("M10 50 L20 50 T60 50 L60 80 Z"), pathCurves("M10 50 L20 50 Q20 50 60 50 L60 80 Z"));
}

TEST(SvgPathData, ArcsMatchTheAnalyticEllipse) {
	// Two half arcs of the ellipse centered (50, 50), radii 40 x 20: area pi * 0.4 * 0.2 em^2.
	const Curves ellipse = pathCurves("M90 50 A40 20 0 0 1 10 50 A40 20 0 0 1 90 50 Z");

	EXPECT_NEAR(area(ellipse), std::numbers::pi * 0.4 * 0.2, 2e-4 * std::numbers::pi * 0.08);

	// Pixel coverage against the analytic ellipse at 64 px/em: the arc's radial error is below
	// 7.7e-5 of the radius (ARC_SEGMENTS_PER_TURN), about 0.002 px here.
	GridFrame frame;
	frame.left = 0;
	frame.top = 1;
	frame.pixelsPerEm = 64;
	frame.width = 64;
	frame.height = 64;

	const std::vector<double> ours = exact::coverage(ellipse, frame);
	const std::vector<double> truth = ellipseCoverage(0.5, 0.5, 0.4, 0.2, frame);
	double worst = 0;

	for(std::size_t i = 0; i < ours.size(); i++) worst = std::max(worst, std::fabs(ours[i] - truth[i]));

	EXPECT_LT(worst, 0.004);

	// Rotated 30 degrees: every end point on the rotated ellipse, the area unchanged.
	// From angle 0 the long way (sweep 0) to angle 90 degrees of the ellipse's frame, then back.
	const Curves rotated = pathCurves("M84.6410162 70 A40 20 30 1 0 40 67.3205081 A40 20 30 0 0 84.6410162 70 Z");
	const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);

	for(const Curve& curve : rotated) {
		// Back to user units (y down), relative to the center, unrotated.
		const double x = curve.x3 * 100 - 50, y = (1 - curve.y3) * 100 - 50;
		const double u = c * x + s * y, v = -s * x + c * y;

		EXPECT_NEAR(u * u / 1600 + v * v / 400, 1.0, 2e-5) << curve.x3 << " " << curve.y3;
	}

	EXPECT_NEAR(area(rotated), std::numbers::pi * 0.08, 2e-4 * std::numbers::pi * 0.08);
}

TEST(SvgPathData, ArcFlagsMayTouchTheNextNumberAndSmallRadiiGrow) {
	slughorn::test::expectSameCurves(pathCurves("M10 50a40 40 0 1180 0z"), pathCurves("M10 50 a40 40 0 1 1 80 0 z"));
	// Radii too small for the chord scale up to a half circle of radius 40.
	EXPECT_NEAR(area(pathCurves("M10 50 A1 1 0 0 1 90 50 Z")), std::numbers::pi * 0.16 / 2, 1e-4);
	// A zero radius is a straight line: the triangle (10,50) (90,50) (90,10).
	EXPECT_NEAR(area(pathCurves("M10 50 A0 5 0 0 1 90 50 L90 10 Z")), 0.16, 1e-6);
}

TEST(SvgPathData, MalformedDataDrawsUpToTheErrorWithAWarning) {
	const auto svg = importBody("<path id=\"broken\"\n d=\"M10 10 L90 10 L90 90 L10 x L10 90\"/>");

	ASSERT_EQ(svg.composite().size(), 1u);
	EXPECT_NEAR(area(svg.layerCurves(0)), 0.32, 1e-6);
	ASSERT_EQ(svg.result.warnings.size(), 1u);
	EXPECT_EQ(svg.result.warnings[0],
		"test.svg:2: <path> id='broken': path data error at offset 25: expected a number for 'L'; drawn up to there");

	// No moveto first: nothing is drawn.
	const auto noMove = importBody("<path d=\"L10 10 90 90\"/>");

	EXPECT_TRUE(noMove.composite().empty());
	EXPECT_TRUE(slughorn::test::warned(noMove, "must start with a moveto"));

	EXPECT_TRUE(slughorn::test::warned(importBody("<path d=\"M10 10 L90 10 90 90 Z 5\"/>"), "a number after closepath"));
	EXPECT_TRUE(slughorn::test::warned(importBody("<path d=\"M10 10 L90 10 K90 90\"/>"), "unknown command 'K'"));
	EXPECT_TRUE(slughorn::test::warned(importBody("<path d=\"M10 10 A5 5 0 2 0 20 20\"/>"), "expected an arc flag"));
}
