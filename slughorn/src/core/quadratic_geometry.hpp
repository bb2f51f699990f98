#pragma once

// Quadratic Béziers in double precision, and the small vector algebra on them, for the code
// that decides geometry exactly: exact coverage (render/exact_coverage) and the overlap test
// (core/winding_overlaps).

#include <algorithm>
#include <cmath>
#include <utility>

#include "slughorn/curve.hpp"

namespace slughorn::geometry {

struct Point {
	double x = 0;
	double y = 0;
};

inline Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
inline Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
inline Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double length(Point a) { return std::hypot(a.x, a.y); }
inline Point midpoint(Point a, Point b) { return {(a.x + b.x) * 0.5, (a.y + b.y) * 0.5}; }
inline bool isZero(Point a) { return a.x == 0.0 && a.y == 0.0; }

// One quadratic Bézier (em-space or pixel space).
struct Quadratic {
	Point p0;
	Point p1;
	Point p2;
};

// The em-space curve in double precision.
inline Quadratic toEm(const Curve& c) {
	return {{double(c.x1), double(c.y1)}, {double(c.x2), double(c.y2)}, {double(c.x3), double(c.y3)}};
}

// The point at parameter t (Bernstein form: exact endpoints at t = 0 and t = 1).
inline Point evaluate(const Quadratic& q, double t) {
	const double s = 1.0 - t;
	const double w0 = s * s;
	const double w1 = 2.0 * s * t;
	const double w2 = t * t;

	return {w0 * q.p0.x + w1 * q.p1.x + w2 * q.p2.x, w0 * q.p0.y + w1 * q.p1.y + w2 * q.p2.y};
}

// The halves at t = 1/2 (de Casteljau), sharing one computed midpoint.
inline std::pair<Quadratic, Quadratic> splitHalf(const Quadratic& q) {
	const Point a = midpoint(q.p0, q.p1);
	const Point b = midpoint(q.p1, q.p2);
	const Point m = midpoint(a, b);

	return {{q.p0, a, m}, {m, b, q.p2}};
}

// p0 - 2 p1 + p2: half the constant second derivative, which sets the chord error.
inline Point secondDifference(const Quadratic& q) {
	return {q.p0.x - 2.0 * q.p1.x + q.p2.x, q.p0.y - 2.0 * q.p1.y + q.p2.y};
}

// Largest distance of the curve from its chord segment: |p0 - 2 p1 + p2| / 4, at t = 1/2.
inline double chordDeviation(const Quadratic& q) {
	return 0.25 * length(secondDifference(q));
}

struct Box {
	double minX = 0;
	double minY = 0;
	double maxX = 0;
	double maxY = 0;
};

// The box of the control points, which contains the curve (convex hull property).
inline Box controlBox(const Quadratic& q) {
	// Pairwise, not std::min({...}): the same values, without the initializer list's loop, which
	// unoptimized and sanitized builds call (a fifth of an overlap test's subdivision there).
	return {std::min(std::min(q.p0.x, q.p1.x), q.p2.x), std::min(std::min(q.p0.y, q.p1.y), q.p2.y),
		std::max(std::max(q.p0.x, q.p1.x), q.p2.x), std::max(std::max(q.p0.y, q.p1.y), q.p2.y)};
}

// Whether two boxes, each grown by `margin`, overlap (touching counts).
inline bool boxesOverlap(const Box& a, const Box& b, double margin) {
	return a.minX <= b.maxX + margin && b.minX <= a.maxX + margin && a.minY <= b.maxY + margin && b.minY <= a.maxY + margin;
}

// Six times the signed area the curve and the segments to `origin` enclose (Green's theorem,
// exact for quadratics); summed over closed contours, six times their area.
inline double areaTerm(const Quadratic& q, Point origin) {
	const Point a = q.p0 - origin;
	const Point b = q.p1 - origin;
	const Point c = q.p2 - origin;

	return 2.0 * (cross(a, b) + cross(b, c)) + cross(a, c);
}

} // namespace slughorn::geometry
