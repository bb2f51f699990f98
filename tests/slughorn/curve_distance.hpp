#pragma once

// Distances between curves, measured independently of the library (double precision, dense
// sampling refined by Newton): how the tests check the cubic -> quadratic conversion error.

#include <algorithm>
#include <cmath>
#include <iterator>

#include <slughorn/curve.hpp>

namespace slughorn::test {

// Query points per output quadratic (and per piece's share of the cubic) when measuring error.
inline constexpr int SAMPLES_PER_PIECE = 200;
// Coarse samples seeding the nearest-point search (refined by Newton): the whole cubic, and
// one output quadratic (a small, simple arc).
inline constexpr int CUBIC_SEARCH_SAMPLES = 256;
inline constexpr int QUADRATIC_SEARCH_SAMPLES = 32;
// Newton steps refining a nearest point.
inline constexpr int NEWTON_STEPS = 8;
struct Point {
	double x;
	double y;
};

inline Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

struct Cubic {
	Point p[4];

	Point at(double t) const {
		const double s = 1.0 - t;
		const double w0 = s * s * s, w1 = 3.0 * s * s * t, w2 = 3.0 * s * t * t, w3 = t * t * t;

		return {w0 * p[0].x + w1 * p[1].x + w2 * p[2].x + w3 * p[3].x,
			w0 * p[0].y + w1 * p[1].y + w2 * p[2].y + w3 * p[3].y};
	}

	Point d1(double t) const {
		const double s = 1.0 - t;
		const double w0 = 3.0 * s * s, w1 = 6.0 * s * t, w2 = 3.0 * t * t;

		return {w0 * (p[1].x - p[0].x) + w1 * (p[2].x - p[1].x) + w2 * (p[3].x - p[2].x),
			w0 * (p[1].y - p[0].y) + w1 * (p[2].y - p[1].y) + w2 * (p[3].y - p[2].y)};
	}

	Point d2(double t) const {
		const double s = 1.0 - t;

		return {6.0 * (s * (p[2].x - 2.0 * p[1].x + p[0].x) + t * (p[3].x - 2.0 * p[2].x + p[1].x)),
			6.0 * (s * (p[2].y - 2.0 * p[1].y + p[0].y) + t * (p[3].y - 2.0 * p[2].y + p[1].y))};
	}

	double thirdDifference() const {
		return std::hypot(p[3].x - 3.0 * p[2].x + 3.0 * p[1].x - p[0].x, p[3].y - 3.0 * p[2].y + 3.0 * p[1].y - p[0].y);
	}
};

// A stored quadratic, read back exactly (float -> double is exact).
struct Quadratic {
	Point p[3];

	explicit Quadratic(const Curve& c): p{{c.x1, c.y1}, {c.x2, c.y2}, {c.x3, c.y3}} {}

	Point at(double t) const {
		const double s = 1.0 - t;

		return {s * s * p[0].x + 2.0 * s * t * p[1].x + t * t * p[2].x, s * s * p[0].y + 2.0 * s * t * p[1].y + t * t * p[2].y};
	}

	Point d1(double t) const {
		return {2.0 * ((1.0 - t) * (p[1].x - p[0].x) + t * (p[2].x - p[1].x)),
			2.0 * ((1.0 - t) * (p[1].y - p[0].y) + t * (p[2].y - p[1].y))};
	}

	Point d2(double) const { return {2.0 * (p[2].x - 2.0 * p[1].x + p[0].x), 2.0 * (p[2].y - 2.0 * p[1].y + p[0].y)}; }
};

// Distance from q to a curve: Newton on (C(t) - q) . C'(t) = 0 from every local minimum of the
// coarse samples (a loop's other branch may hold the nearest point), kept inside the
// neighbouring sample intervals.
template<int SEARCH_SAMPLES, typename C>
double nearestDistance(const C& curve, Point q) {
	double samples[SEARCH_SAMPLES + 1];

	for(int i = 0; i <= SEARCH_SAMPLES; i++) samples[i] = distance(curve.at(static_cast<double>(i) / SEARCH_SAMPLES), q);

	double nearest = *std::min_element(std::begin(samples), std::end(samples));

	for(int i = 0; i <= SEARCH_SAMPLES; i++) {
		const bool localMinimum =
			(i == 0 || samples[i] <= samples[i - 1]) && (i == SEARCH_SAMPLES || samples[i] <= samples[i + 1]);

		if(!localMinimum) continue;

		const double lo = static_cast<double>(std::max(i - 1, 0)) / SEARCH_SAMPLES;
		const double hi = static_cast<double>(std::min(i + 1, SEARCH_SAMPLES)) / SEARCH_SAMPLES;
		double t = static_cast<double>(i) / SEARCH_SAMPLES;

		for(int step = 0; step < NEWTON_STEPS; step++) {
			const Point offset = curve.at(t) - q;
			const Point tangent = curve.d1(t);
			const double slope = dot(tangent, tangent) + dot(offset, curve.d2(t));

			if(!(slope > 0.0)) break;

			t = std::clamp(t - dot(offset, tangent) / slope, lo, hi);
			nearest = std::min(nearest, distance(curve.at(t), q));
		}
	}

	return nearest;
}

// The Hausdorff distance (estimated by dense sampling) between the cubic and the quadratics.
inline double measuredError(const Cubic& cubic, const Curves& pieces) {
	double worst = 0.0;

	for(const Curve& piece : pieces) {
		const Quadratic quadratic(piece);

		for(int i = 0; i <= SAMPLES_PER_PIECE; i++)
			worst = std::max(worst, nearestDistance<CUBIC_SEARCH_SAMPLES>(cubic, quadratic.at(static_cast<double>(i) / SAMPLES_PER_PIECE)));
	}

	const int cubicSamples = SAMPLES_PER_PIECE * static_cast<int>(pieces.size());

	for(int i = 0; i <= cubicSamples; i++) {
		const Point q = cubic.at(static_cast<double>(i) / cubicSamples);
		double nearest = INFINITY;

		for(const Curve& piece : pieces) nearest = std::min(nearest, nearestDistance<QUADRATIC_SEARCH_SAMPLES>(Quadratic(piece), q));

		worst = std::max(worst, nearest);
	}

	return worst;
}

} // namespace slughorn::test
