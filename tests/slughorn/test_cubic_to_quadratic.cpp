#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "slughorn/detail/cubic_to_quadratic.hpp"

#include "curve_distance.hpp"

using slughorn::Curve;
using slughorn::Curves;
using slughorn::cv;
using namespace slughorn::test;

namespace {

// sqrt(3) / 36, the bound's constant, recomputed here independently.
const double BOUND_CONSTANT = std::sqrt(3.0) / 36.0;

Curves convert(const Cubic& c, double tolerance) {
	Curves out;
	const std::size_t n = slughorn::appendCubicAsQuadratics(
		out, c.p[0].x, c.p[0].y, c.p[1].x, c.p[1].y, c.p[2].x, c.p[2].y, c.p[3].x, c.p[3].y, tolerance);

	EXPECT_EQ(n, out.size());

	return out;
}

// Endpoints: the cubic's own (rounded once), shared exactly between consecutive pieces.
void expectChained(const Cubic& c, const Curves& pieces) {
	ASSERT_FALSE(pieces.empty());
	EXPECT_EQ(pieces.front().x1, cv(c.p[0].x));
	EXPECT_EQ(pieces.front().y1, cv(c.p[0].y));
	EXPECT_EQ(pieces.back().x3, cv(c.p[3].x));
	EXPECT_EQ(pieces.back().y3, cv(c.p[3].y));

	for(std::size_t i = 1; i < pieces.size(); i++) {
		EXPECT_EQ(pieces[i - 1].x3, pieces[i].x1) << "piece " << i;
		EXPECT_EQ(pieces[i - 1].y3, pieces[i].y1) << "piece " << i;
	}
}

// The piece count the bound asks for.
std::size_t boundPieces(const Cubic& c, double tolerance) {
	return std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(std::cbrt(BOUND_CONSTANT * c.thirdDifference() / tolerance))));
}

void expectWithinTolerance(const Cubic& c, double tolerance) {
	const Curves pieces = convert(c, tolerance);

	expectChained(c, pieces);
	EXPECT_LE(measuredError(c, pieces), tolerance) << "pieces " << pieces.size();
}

} // namespace

TEST(CubicToQuadratic, RandomCubicsStayWithinToleranceAtEveryScale) {
	std::mt19937 rng(20240611);
	std::uniform_real_distribution<double> unit(-1.0, 1.0);

	for(const double scale : {1e-3, 1.0, 1e3}) {
		for(const double relativeTolerance : {1e-2, 1e-3, 1e-4}) {
			const double tolerance = relativeTolerance * scale;

			for(int i = 0; i < 12; i++) {
				Cubic c;

				for(Point& p : c.p) p = {unit(rng) * scale, unit(rng) * scale};

				SCOPED_TRACE(testing::Message() << "scale " << scale << " tolerance " << tolerance << " cubic " << i);
				expectWithinTolerance(c, tolerance);
			}
		}
	}
}

TEST(CubicToQuadratic, DefaultToleranceOnEmSizedCubics) {
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> unit(0.0, 1.0);

	for(int i = 0; i < 24; i++) {
		Cubic c;

		for(Point& p : c.p) p = {unit(rng), unit(rng)};

		Curves pieces;
		slughorn::appendCubicAsQuadratics(pieces, c.p[0].x, c.p[0].y, c.p[1].x, c.p[1].y, c.p[2].x, c.p[2].y, c.p[3].x, c.p[3].y);

		expectChained(c, pieces);
		EXPECT_LE(measuredError(c, pieces), static_cast<double>(slughorn::DEFAULT_CUBIC_TOLERANCE));
	}
}

TEST(CubicToQuadratic, FarFromTheOriginTheRoundingIsAccountedFor) {
	// At 1e3 the float spacing (6e-5) is a sizable share of the tolerance.
	const Cubic c{{{1000.0, 1000.0}, {1000.3, 1000.9}, {1000.7, 1000.9}, {1001.0, 1000.0}}};

	expectWithinTolerance(c, 1e-3);
}

TEST(CubicToQuadratic, LoopsAndCusps) {
	const Cubic loop{{{0.0, 0.0}, {1.5, 1.0}, {-0.5, 1.0}, {1.0, 0.0}}};
	// P2 + P3 = P0 + P1: the derivative vanishes at t = 0.5.
	const Cubic cusp{{{0.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}, {1.0, 0.0}}};
	// Closed: starts and ends at the same point.
	const Cubic teardrop{{{0.0, 0.0}, {2.0, 2.0}, {-2.0, 2.0}, {0.0, 0.0}}};

	for(const Cubic& c : {loop, cusp, teardrop}) {
		for(const double tolerance : {1e-2, 1e-3, 1.0 / 4096}) expectWithinTolerance(c, tolerance);
	}
}

TEST(CubicToQuadratic, StraightCubicsBecomeOneLine) {
	// Evenly spaced, a line written with coincident controls (as SVG converters do), diagonal
	// with uneven spacing, and large coordinates.
	const Cubic straight[] = {
		{{{0.0, 0.0}, {1.0 / 3, 0.0}, {2.0 / 3, 0.0}, {1.0, 0.0}}},
		{{{0.0, 0.0}, {0.0, 0.0}, {5.0, 5.0}, {5.0, 5.0}}},
		{{{-2.0, 1.0}, {-1.9, 1.05}, {1.0, 2.5}, {2.0, 3.0}}},
		{{{100.0, -300.0}, {100.0, 0.0}, {100.0, 50.0}, {100.0, 700.0}}},
	};

	for(const Cubic& c : straight) {
		const Curves pieces = convert(c, 1.0 / 4096);

		ASSERT_EQ(pieces.size(), 1u);
		expectChained(c, pieces);
		EXPECT_LE(measuredError(c, pieces), 1.0 / 4096);
	}
}

TEST(CubicToQuadratic, CollinearCubicThatBacktracksIsNotCutShort) {
	// The control point overshoots the end: the curve reaches x = 1.5 and comes back.
	const Cubic c{{{0.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}, {1.0, 0.0}}};
	const Curves pieces = convert(c, 1e-3);

	EXPECT_GT(pieces.size(), 1u);
	expectChained(c, pieces);
	EXPECT_LE(measuredError(c, pieces), 1e-3);
}

TEST(CubicToQuadratic, PointAndElevatedQuadraticAreOnePiece) {
	const Cubic point{{{0.25, 0.5}, {0.25, 0.5}, {0.25, 0.5}, {0.25, 0.5}}};
	// The degree elevation of the quadratic (0, 0) (1, 2) (2, 0): third difference 0.
	const Cubic elevated{{{0.0, 0.0}, {2.0 / 3, 4.0 / 3}, {4.0 / 3, 4.0 / 3}, {2.0, 0.0}}};

	const Curves onePoint = convert(point, 1e-3);

	ASSERT_EQ(onePoint.size(), 1u);
	EXPECT_EQ(onePoint[0], (Curve{0.25f, 0.5f, 0.25f, 0.5f, 0.25f, 0.5f}));

	const Curves quadratic = convert(elevated, 1e-6);

	ASSERT_EQ(quadratic.size(), 1u);
	EXPECT_EQ(quadratic[0], (Curve{0.0f, 0.0f, 1.0f, 2.0f, 2.0f, 0.0f}));
}

TEST(CubicToQuadratic, PieceCountFollowsTheBound) {
	const Cubic c{{{0.0, 0.0}, {0.2, 1.0}, {0.9, -0.6}, {1.0, 0.3}}};
	std::size_t previous = 0;

	for(const double tolerance : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
		const std::size_t n = convert(c, tolerance).size();
		const std::size_t bound = boundPieces(c, tolerance);

		// The rounding reserve may add one piece, never more.
		EXPECT_GE(n, bound) << "tolerance " << tolerance;
		EXPECT_LE(n, bound + 1) << "tolerance " << tolerance;
		EXPECT_GE(n, previous);
		previous = n;
	}

	// A tenfold smaller tolerance costs cbrt(10) ~ 2.15 times the pieces, not ten.
	const double ratio = static_cast<double>(convert(c, 1e-5).size()) / static_cast<double>(convert(c, 1e-4).size());

	EXPECT_LT(ratio, 2.6);
}

TEST(CubicToQuadratic, UnreachableToleranceIsCapped) {
	const Cubic c{{{0.0, 0.0}, {1000.0, 3000.0}, {2000.0, -3000.0}, {3000.0, 0.0}}};
	const Curves pieces = convert(c, 1e-9);

	EXPECT_EQ(pieces.size(), slughorn::MAX_CUBIC_PIECES);
	expectChained(c, pieces);
}

TEST(CubicToQuadratic, AppendsAfterExistingCurves) {
	Curves out{Curve{1.0f, 1.0f, 2.0f, 2.0f, 3.0f, 3.0f}};
	const std::size_t n = slughorn::appendCubicAsQuadratics(out, 3.0, 3.0, 4.0, 5.0, 6.0, 5.0, 7.0, 3.0);

	ASSERT_EQ(out.size(), n + 1);
	EXPECT_EQ(out[0], (Curve{1.0f, 1.0f, 2.0f, 2.0f, 3.0f, 3.0f}));
	EXPECT_EQ(out[1].x1, 3.0f);
	EXPECT_EQ(out[1].y1, 3.0f);
}
