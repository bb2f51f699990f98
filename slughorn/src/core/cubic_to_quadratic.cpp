#include "slughorn/detail/cubic_to_quadratic.hpp"

#include <algorithm>
#include <cmath>

namespace slughorn {

namespace {

// sqrt(3) / 36: the largest parametric distance between a cubic piece and its midpoint quadratic
// per unit of the piece's third difference |c3 - 3 c2 + 3 c1 - c0|.
constexpr double MIDPOINT_QUADRATIC_ERROR = 1.7320508075688772935 / 36.0;

// Half an ulp of slug_t relative to the value rounded (2^-24).
constexpr double SLUG_T_HALF_ULP = 1.0 / 16777216.0;

// Rounding the three stored points moves a quadratic by at most 1.5 * sqrt(2) half-ulps of the
// largest cubic coordinate (the control point may be twice as large); 4 also covers the double
// evaluation. This much of the tolerance is kept back for it.
constexpr double ROUNDING_SLACK = 4.0 * SLUG_T_HALF_ULP;

// Pieces beyond this cube of the cap are not tried (also catches non-finite ratios).
constexpr double MAX_PIECES_CUBED =
	static_cast<double>(MAX_CUBIC_PIECES) * static_cast<double>(MAX_CUBIC_PIECES) * static_cast<double>(MAX_CUBIC_PIECES);

struct Point {
	double x;
	double y;
};

// (1 - t) a + t b: exact at t = 0 and t = 1.
Point lerp(Point a, Point b, double t) {
	return {(1.0 - t) * a.x + t * b.x, (1.0 - t) * a.y + t * b.y};
}

// The cubic's blossom B(u, v, w): de Casteljau with one parameter per level. B(a, a, b) and
// B(a, b, b) are the inner control points of the piece [a, b]; B(t, t, t) is the point at t.
Point blossom(const Point (&p)[4], double u, double v, double w) {
	const Point a = lerp(p[0], p[1], u);
	const Point b = lerp(p[1], p[2], u);
	const Point c = lerp(p[2], p[3], u);
	const Point d = lerp(a, b, v);
	const Point e = lerp(b, c, v);

	return lerp(d, e, w);
}

// True when both control points project inside the chord and lie within `budget` of it: then the
// cubic's hull, hence the cubic, is within `budget` of the chord, and (its projection running
// continuously from 0 to 1) every chord point is within `budget` of the cubic.
bool liesOnChord(const Point (&p)[4], double budget) {
	const double dx = p[3].x - p[0].x;
	const double dy = p[3].y - p[0].y;
	const double lengthSquared = dx * dx + dy * dy;

	if(!(lengthSquared > 0.0)) return false;

	const double length = std::sqrt(lengthSquared);

	for(int i = 1; i <= 2; i++) {
		const double vx = p[i].x - p[0].x;
		const double vy = p[i].y - p[0].y;
		const double along = (dx * vx + dy * vy) / lengthSquared;
		const double across = std::abs(dx * vy - dy * vx) / length;

		if(along < 0.0 || along > 1.0 || across > budget) return false;
	}

	return true;
}

// The fewest uniform pieces whose midpoint quadratics stay within `budget` of the cubic.
std::size_t pieceCount(const Point (&p)[4], double budget) {
	const double d3x = p[3].x - 3.0 * p[2].x + 3.0 * p[1].x - p[0].x;
	const double d3y = p[3].y - 3.0 * p[2].y + 3.0 * p[1].y - p[0].y;
	const double thirdDifference = std::hypot(d3x, d3y);

	// An elevated quadratic (or a point) is reproduced exactly by one piece.
	if(thirdDifference == 0.0) return 1;

	// Non-finite input: one piece, so the caller's validation sees and names it.
	if(!std::isfinite(thirdDifference)) return 1;

	if(!(budget > 0.0)) return MAX_CUBIC_PIECES;

	const double ratio = MIDPOINT_QUADRATIC_ERROR * thirdDifference / budget;

	if(!(ratio <= MAX_PIECES_CUBED)) return MAX_CUBIC_PIECES;

	return std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(std::cbrt(ratio))), 1, MAX_CUBIC_PIECES);
}

} // namespace

std::size_t appendCubicAsQuadratics(Curves& out, double x0, double y0, double x1, double y1, double x2,
	double y2, double x3, double y3, double tolerance) {
	const Point p[4] = {{x0, y0}, {x1, y1}, {x2, y2}, {x3, y3}};

	double largest = 0.0;

	for(const Point& point : p) largest = std::max({largest, std::abs(point.x), std::abs(point.y)});

	const double budget = tolerance - ROUNDING_SLACK * largest;

	slug_t startX = cv(x0);
	slug_t startY = cv(y0);
	const slug_t endX = cv(x3);
	const slug_t endY = cv(y3);

	if(budget > 0.0 && liesOnChord(p, budget)) {
		out.push_back({startX, startY, cv((x0 + x3) * 0.5), cv((y0 + y3) * 0.5), endX, endY});

		return 1;
	}

	const std::size_t n = pieceCount(p, budget);
	const double pieces = static_cast<double>(n);

	out.reserve(out.size() + n);

	Point start = p[0];

	for(std::size_t i = 1; i <= n; i++) {
		const double a = static_cast<double>(i - 1) / pieces;
		const double b = static_cast<double>(i) / pieces;
		const bool last = i == n;
		const Point end = last ? p[3] : blossom(p, b, b, b);
		const Point c1 = blossom(p, a, a, b);
		const Point c2 = blossom(p, a, b, b);
		const double controlX = (3.0 * (c1.x + c2.x) - start.x - end.x) * 0.25;
		const double controlY = (3.0 * (c1.y + c2.y) - start.y - end.y) * 0.25;
		const slug_t pieceEndX = last ? endX : cv(end.x);
		const slug_t pieceEndY = last ? endY : cv(end.y);

		out.push_back({startX, startY, cv(controlX), cv(controlY), pieceEndX, pieceEndY});

		start = end;
		startX = pieceEndX;
		startY = pieceEndY;
	}

	return n;
}

} // namespace slughorn
