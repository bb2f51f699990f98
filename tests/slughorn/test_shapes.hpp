#pragma once

// Shape generators shared by the core tests: lines, polygons, circles, random contours.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <slughorn/curve.hpp>

namespace slughorn::test {

// A straight segment as a quadratic (control point at the exact midpoint, computed in double).
inline Curve line(double x1, double y1, double x2, double y2) {
	return {cv(x1), cv(y1), cv(0.5 * (x1 + x2)), cv(0.5 * (y1 + y2)), cv(x2), cv(y2)};
}

// A closed polygon through the points (x0, y0, x1, y1, ...).
inline Curves polygon(const std::vector<double>& v) {
	Curves curves;
	const std::size_t n = v.size() / 2;

	for(std::size_t i = 0; i < n; i++) {
		const std::size_t j = (i + 1) % n;

		curves.push_back(line(v[2 * i], v[2 * i + 1], v[2 * j], v[2 * j + 1]));
	}

	// Bit-exact closure: each curve starts where the previous ends.
	for(std::size_t i = 0; i < curves.size(); i++) {
		const Curve& prev = curves[(i + curves.size() - 1) % curves.size()];

		curves[i].x1 = prev.x3;
		curves[i].y1 = prev.y3;
	}

	return curves;
}

inline Curves polygon(std::initializer_list<double> coords) {
	return polygon(std::vector<double>(coords));
}

// An axis-aligned rectangle, counter-clockwise.
inline Curves rectangle(double x0, double y0, double x1, double y1) {
	return polygon({x0, y0, x1, y0, x1, y1, x0, y1});
}

// A circle from `segments` quadratic arcs (control points on the tangents' intersections).
inline Curves circle(double cx, double cy, double r, int segments = 16, bool clockwise = false) {
	Curves curves;
	const double step = 2.0 * std::numbers::pi / segments * (clockwise ? -1.0 : 1.0);
	const double reach = r / std::cos(0.5 * step);

	for(int i = 0; i < segments; i++) {
		const double a0 = step * i;
		const double a1 = step * (i + 1);
		const double am = 0.5 * (a0 + a1);

		curves.push_back({cv(cx + r * std::cos(a0)), cv(cy + r * std::sin(a0)), cv(cx + reach * std::cos(am)),
			cv(cy + reach * std::sin(am)), cv(cx + r * std::cos(a1)), cv(cy + r * std::sin(a1))});
	}

	for(int i = 0; i < segments; i++) {
		const Curve& prev = curves[static_cast<std::size_t>((i + segments - 1) % segments)];

		curves[static_cast<std::size_t>(i)].x1 = prev.x3;
		curves[static_cast<std::size_t>(i)].y1 = prev.y3;
	}

	return curves;
}

// Appends b to a.
inline Curves joined(Curves a, const Curves& b) {
	a.insert(a.end(), b.begin(), b.end());
	return a;
}

// An axis-aligned rectangle with corners rounded to radius r, each quarter arc from `arcSegments`
// quadratics (control points on the tangents' intersections), counter-clockwise unless asked.
inline Curves roundedRectangle(double x0, double y0, double x1, double y1, double r, int arcSegments = 2, bool clockwise = false) {
	Curves curves;
	const double step = 0.5 * std::numbers::pi / arcSegments;
	const double reach = r / std::cos(0.5 * step);
	// Corner centers counter-clockwise from the bottom right, each arc starting at angle -90 + 90 k.
	const double cx[4] = {x1 - r, x1 - r, x0 + r, x0 + r};
	const double cy[4] = {y0 + r, y1 - r, y1 - r, y0 + r};

	for(int k = 0; k < 4; k++) {
		const double start = std::numbers::pi * (0.5 * k - 0.5);

		for(int i = 0; i < arcSegments; i++) {
			const double a0 = start + step * i;
			const double a1 = a0 + step;
			const double am = 0.5 * (a0 + a1);

			curves.push_back({cv(cx[k] + r * std::cos(a0)), cv(cy[k] + r * std::sin(a0)), cv(cx[k] + reach * std::cos(am)),
				cv(cy[k] + reach * std::sin(am)), cv(cx[k] + r * std::cos(a1)), cv(cy[k] + r * std::sin(a1))});
		}

		// The straight side to the next corner's arc.
		const int next = (k + 1) % 4;
		const double side = start + 0.5 * std::numbers::pi;

		curves.push_back(line(cx[k] + r * std::cos(side), cy[k] + r * std::sin(side), cx[next] + r * std::cos(side), cy[next] + r * std::sin(side)));
	}

	if(clockwise) {
		std::reverse(curves.begin(), curves.end());

		for(Curve& c : curves) {
			std::swap(c.x1, c.x3);
			std::swap(c.y1, c.y3);
		}
	}

	// Bit-exact closure: each curve starts where the previous ends.
	for(std::size_t i = 0; i < curves.size(); i++) {
		const Curve& prev = curves[(i + curves.size() - 1) % curves.size()];

		curves[i].x1 = prev.x3;
		curves[i].y1 = prev.y3;
	}

	return curves;
}

// The user guide's 10.5.1 shape: roundedRect(0.1, 0.1, 0.9, 0.9, 0.05) stroked 0.05 wide, as
// its analytic outline: the outer offset (radius 0.075) and the inner one (0.025, reversed).
inline Curves strokedRoundedRect() {
	return joined(roundedRectangle(0.075, 0.075, 0.925, 0.925, 0.075), roundedRectangle(0.125, 0.125, 0.875, 0.875, 0.025, 2, true));
}

// A random closed star-shaped contour of quadratics around (cx, cy): radii in [0.3, 1] * r,
// control points jittered around the chord midpoints (so contours may self-intersect).
inline Curves randomContour(std::mt19937& rng, double cx, double cy, double r, int points) {
	std::uniform_real_distribution<double> radius(0.3, 1.0);
	std::uniform_real_distribution<double> jitter(-0.4, 0.4);
	std::vector<double> xs;
	std::vector<double> ys;

	for(int i = 0; i < points; i++) {
		const double a = 2.0 * std::numbers::pi * i / points;
		const double rr = r * radius(rng);

		xs.push_back(cx + rr * std::cos(a));
		ys.push_back(cy + rr * std::sin(a));
	}

	Curves curves;

	for(int i = 0; i < points; i++) {
		const auto j = static_cast<std::size_t>((i + 1) % points);
		const auto k = static_cast<std::size_t>(i);
		const double mx = 0.5 * (xs[k] + xs[j]) + jitter(rng) * r;
		const double my = 0.5 * (ys[k] + ys[j]) + jitter(rng) * r;

		curves.push_back({cv(xs[k]), cv(ys[k]), cv(mx), cv(my), cv(xs[j]), cv(ys[j])});
	}

	return curves;
}

} // namespace slughorn::test
