#pragma once

// Geometry measurements shared by the Canvas tests: curve evaluation, point-to-curve distances,
// and areas from the CPU renderer's summed coverage.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <slughorn/canvas.hpp>
#include <slughorn/render.hpp>

namespace slughorn::test {

struct Point2 {
	double x;
	double y;
};

// The point at t of a Path segment (line, quadratic or cubic), in double.
inline Point2 evaluate(const canvas::PathSegment& s, double t) {
	const auto* p = s.points;
	const double u = 1 - t;

	switch(s.kind) {
	case canvas::PathSegment::Kind::Line: return {u * p[0].x + t * p[1].x, u * p[0].y + t * p[1].y};
	case canvas::PathSegment::Kind::Quadratic:
		return {u * u * p[0].x + 2 * u * t * p[1].x + t * t * p[2].x, u * u * p[0].y + 2 * u * t * p[1].y + t * t * p[2].y};
	case canvas::PathSegment::Kind::Cubic: break;
	}

	return {u * u * u * p[0].x + 3 * u * u * t * p[1].x + 3 * u * t * t * p[2].x + t * t * t * p[3].x,
		u * u * u * p[0].y + 3 * u * u * t * p[1].y + 3 * u * t * t * p[2].y + t * t * t * p[3].y};
}

// The point at t of a stored quadratic.
inline Point2 evaluate(const Curve& c, double t) {
	const double u = 1 - t;

	return {u * u * c.x1 + 2 * u * t * c.x2 + t * t * c.x3, u * u * c.y1 + 2 * u * t * c.y2 + t * t * c.y3};
}

// Distance from p to a parametric curve: the closest of `coarse` samples, refined by ternary
// search around it (the distance is unimodal there for the smooth curves of the tests).
template<typename Curve_>
double distanceTo(const Curve_& curve, Point2 p, int coarse = 256) {
	const auto d = [&](double t) {
		const Point2 q = evaluate(curve, t);

		return std::hypot(q.x - p.x, q.y - p.y);
	};

	int best = 0;
	double bestDistance = std::numeric_limits<double>::infinity();

	for(int i = 0; i <= coarse; i++) {
		const double v = d(double(i) / coarse);

		if(v < bestDistance) bestDistance = v, best = i;
	}

	double lo = std::max(0.0, double(best - 1) / coarse);
	double hi = std::min(1.0, double(best + 1) / coarse);

	for(int i = 0; i < 60; i++) {
		const double a = lo + (hi - lo) / 3;
		const double b = hi - (hi - lo) / 3;

		if(d(a) < d(b)) hi = b;
		else lo = a;
	}

	return std::min(bestDistance, d(0.5 * (lo + hi)));
}

// Distance from p to the box of some control points: a lower bound of the distance to the curve
// (which lies in their convex hull).
template<typename Points>
double boxDistance(const Points& points, Point2 p) {
	double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;

	for(const auto& q : points) {
		x0 = std::min(x0, double(q.x));
		x1 = std::max(x1, double(q.x));
		y0 = std::min(y0, double(q.y));
		y1 = std::max(y1, double(q.y));
	}

	return std::hypot(std::max({x0 - p.x, 0.0, p.x - x1}), std::max({y0 - p.y, 0.0, p.y - y1}));
}

// Distance from p to the nearest segment of all sub-paths of a path.
inline double distanceToPath(const canvas::Path& path, Point2 p, int coarse = 256) {
	double best = std::numeric_limits<double>::infinity();

	for(const canvas::SubPath& sub : path.subPaths()) {
		for(const canvas::PathSegment& s : sub.segments) {
			const std::vector<canvas::PathPoint> points(s.points, s.points + s.order() + 1);

			if(boxDistance(points, p) < best) best = std::min(best, distanceTo(s, p, coarse));
		}
	}

	return best;
}

// Distance from p to the nearest of a set of stored curves.
inline double distanceToCurves(const Curves& curves, Point2 p, int coarse = 64) {
	double best = std::numeric_limits<double>::infinity();

	for(const Curve& c : curves) {
		const Point2 points[3] = {{c.x1, c.y1}, {c.x2, c.y2}, {c.x3, c.y3}};

		if(boxDistance(points, p) < best) best = std::min(best, distanceTo(c, p, coarse));
	}

	return best;
}

// Area of a built atlas shape: the CPU renderer's coverage summed over a grid at `pixelsPerEm`.
inline double coveredArea(const Atlas& atlas, const Key& key, double pixelsPerEm) {
	const render::Sampler sampler = render::decode(atlas, key);
	const Shape& shape = sampler.shape();
	GridFrame frame;

	frame.pixelsPerEm = pixelsPerEm;
	frame.left = double(shape.bearingX) - 2 / pixelsPerEm;
	frame.top = double(shape.bearingY) + 2 / pixelsPerEm;
	frame.width = static_cast<uint32_t>(std::ceil(double(shape.width) * pixelsPerEm)) + 4;
	frame.height = static_cast<uint32_t>(std::ceil(double(shape.height) * pixelsPerEm)) + 4;

	const render::Grid grid = sampler.renderFrame(frame);
	double sum = 0;

	for(slug_t v : grid.pixels) sum += double(v);

	return sum / (pixelsPerEm * pixelsPerEm);
}

} // namespace slughorn::test
