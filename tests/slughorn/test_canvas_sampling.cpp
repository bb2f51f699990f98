// Arc length and arc-length sampling against independent high-precision numeric integration
// (adaptive Simpson on the exact derivative).

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>

#include <slughorn/canvas.hpp>

#include "canvas_geometry.hpp"

using namespace slughorn;
using namespace slughorn::literals;
using slughorn::canvas::Path;
using slughorn::canvas::PathSegment;

namespace {

// Speed |B'(t)| by a central difference of the exact curve (step 1e-6: error ~1e-12).
double speed(const PathSegment& s, double t) {
	const double h = 1e-6;
	const double a = std::max(0.0, t - h);
	const double b = std::min(1.0, t + h);
	const test::Point2 p = test::evaluate(s, a);
	const test::Point2 q = test::evaluate(s, b);

	return std::hypot(q.x - p.x, q.y - p.y) / (b - a);
}

double simpson(const std::function<double(double)>& f, double a, double b, double fa, double fm, double fb, double whole,
	double tolerance, int depth) {
	const double m = 0.5 * (a + b);
	const double lm = f(0.5 * (a + m));
	const double rm = f(0.5 * (m + b));
	const double left = (m - a) / 6 * (fa + 4 * lm + fm);
	const double right = (b - m) / 6 * (fm + 4 * rm + fb);

	if(depth <= 0 || std::fabs(left + right - whole) <= 15 * tolerance) return left + right + (left + right - whole) / 15;

	return simpson(f, a, m, fa, lm, fm, left, 0.5 * tolerance, depth - 1) +
		simpson(f, m, b, fm, rm, fb, right, 0.5 * tolerance, depth - 1);
}

// Length of segment s over [0, u], to about 1e-11.
double referenceLength(const PathSegment& s, double u = 1) {
	const auto f = [&](double t) { return speed(s, t); };
	const double fa = f(0), fm = f(0.5 * u), fb = f(u);

	return simpson(f, 0, u, fa, fm, fb, u / 6 * (fa + 4 * fm + fb), 1e-12, 30);
}

double relativeError(double value, double expected) {
	return std::fabs(value - expected) / std::fabs(expected);
}

} // namespace

TEST(CanvasSampling, ArcLengthAgainstNumericIntegration) {
	Path circle;
	Path quadratic;
	Path cubic;

	circle.circle(0.5_cv, 0.5_cv, 0.4_cv);
	quadratic.moveTo(0, 0).quadTo(0.5_cv, 1, 1, 0);
	cubic.moveTo(0, 0).bezierTo(0.3_cv, 0.9_cv, 0.7_cv, -0.9_cv, 1, 0.2_cv);

	const double circleError = relativeError(circle.arcLength(), 2 * std::numbers::pi * 0.4);
	const double quadraticError = relativeError(quadratic.arcLength(), referenceLength(quadratic.subPaths()[0].segments[0]));
	const double cubicError = relativeError(cubic.arcLength(), referenceLength(cubic.subPaths()[0].segments[0]));

	std::cout << "[canvas] arc length relative error: circle " << circleError << " (vs 2 pi r), quadratic "
			  << quadraticError << ", cubic " << cubicError << "\n";
	EXPECT_LT(circleError, 1e-4);
	EXPECT_LT(quadraticError, 1e-6);
	EXPECT_LT(cubicError, 1e-6);
}

TEST(CanvasSampling, SampleInvertsArcLength) {
	Path p;

	p.moveTo(0, 0).bezierTo(0.3_cv, 0.9_cv, 0.7_cv, -0.9_cv, 1, 0.2_cv);

	const PathSegment& s = p.subPaths()[0].segments[0];
	const double total = referenceLength(s);
	double worstPosition = 0;
	double worstAngle = 0;

	for(int i = 0; i <= 20; i++) {
		const double t = i / 20.0;
		// The parameter where the reference length reaches t * total, by bisection.
		double lo = 0, hi = 1;

		for(int k = 0; k < 60; k++) {
			const double mid = 0.5 * (lo + hi);

			(referenceLength(s, mid) < t * total ? lo : hi) = mid;
		}

		const double u = 0.5 * (lo + hi);
		const test::Point2 expected = test::evaluate(s, u);
		const test::Point2 ahead = test::evaluate(s, std::min(1.0, u + 1e-7));
		const test::Point2 behind = test::evaluate(s, std::max(0.0, u - 1e-7));
		const canvas::PathSample got = p.sample(t);

		worstPosition = std::max(worstPosition, std::hypot(got.x - expected.x, got.y - expected.y));
		worstAngle = std::max(worstAngle, std::fabs(got.angle - std::atan2(ahead.y - behind.y, ahead.x - behind.x)));
	}

	std::cout << "[canvas] sample(t) on a cubic: position error " << worstPosition / total << " of the length, angle error "
			  << worstAngle << " rad\n";
	EXPECT_LT(worstPosition, 1e-6 * total);
	EXPECT_LT(worstAngle, 1e-5);
}

TEST(CanvasSampling, PolylineAndCircleSamples) {
	Path p;

	p.moveTo(0, 0).lineTo(2, 0).lineTo(2, 1);
	EXPECT_FLOAT_EQ(p.arcLength(), 3);
	EXPECT_FLOAT_EQ(p.sample(0.5).x, 1.5);
	EXPECT_FLOAT_EQ(p.sample(0.5).y, 0);
	EXPECT_FLOAT_EQ(p.sample(5.0 / 6).y, 0.5);
	EXPECT_NEAR(p.sample(5.0 / 6).angle, 0.5 * std::numbers::pi, 1e-6);
	// t is clamped.
	EXPECT_FLOAT_EQ(p.sample(2).y, 1);
	EXPECT_FLOAT_EQ(p.sample(-1).x, 0);

	// The geometry changed: the table is rebuilt.
	p.lineTo(0, 1);
	EXPECT_FLOAT_EQ(p.arcLength(), 5);
	EXPECT_FLOAT_EQ(p.sample(1).x, 0);

	// A circle: points on the circle, tangents a quarter turn ahead of the radius.
	Path c;

	c.circle(0, 0, 2);

	for(int i = 0; i < 16; i++) {
		const canvas::PathSample s = c.sample(i / 16.0 + 0.01);
		const double radial = std::atan2(s.y, s.x);
		double difference = s.angle - radial - 0.5 * std::numbers::pi;

		difference -= 2 * std::numbers::pi * std::round(difference / (2 * std::numbers::pi));
		EXPECT_NEAR(std::hypot(s.x, s.y), 2, 2 * 7.7e-5);
		EXPECT_NEAR(difference, 0, 1e-3);
	}
}

TEST(CanvasSampling, SubPathGapsCountNothing) {
	Path p;

	p.moveTo(0, 0).lineTo(1, 0).moveTo(10, 10).lineTo(10, 11);
	EXPECT_FLOAT_EQ(p.arcLength(), 2);
	EXPECT_FLOAT_EQ(p.sample(0.75).x, 10);
	EXPECT_FLOAT_EQ(p.sample(0.75).y, 10.5);

	// The guide's pattern 9 path is symmetric: half its length is the quadratic's apex.
	Path q;

	q.moveTo(0_cv, 0_cv).lineTo(0.3_cv, 0_cv).quadTo(0.5_cv, 1_cv, 0.7_cv, 0_cv).lineTo(1_cv, 0_cv);
	EXPECT_NEAR(q.sample(0.5).x, 0.5, 1e-6);
	EXPECT_NEAR(q.sample(0.5).y, 0.5, 1e-6);
	EXPECT_NEAR(q.sample(0.5).angle, 0, 1e-6);
}
