// Arc-length parameterization of a Path: a cumulative length table (Gauss-Legendre quadrature
// over equal parameter parts of every segment), inverted by safeguarded Newton steps.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "slughorn/path.hpp"

namespace slughorn::canvas {

namespace {

// Equal-parameter parts per segment in the table.
constexpr int PARTS_PER_SEGMENT = 16;

// Newton steps when inverting the length within one part.
constexpr int INVERSION_STEPS = 40;

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double GAUSS_NODES[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
	-0.1834346424956498, 0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr double GAUSS_WEIGHTS[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
	0.3626837833783620, 0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

PathPoint position(const PathSegment& s, double t) {
	const PathPoint* p = s.points;
	const double u = 1.0 - t;

	switch(s.kind) {
	case PathSegment::Kind::Line: return {u * p[0].x + t * p[1].x, u * p[0].y + t * p[1].y};
	case PathSegment::Kind::Quadratic:
		return {u * u * p[0].x + 2 * u * t * p[1].x + t * t * p[2].x, u * u * p[0].y + 2 * u * t * p[1].y + t * t * p[2].y};
	case PathSegment::Kind::Cubic:
		return {u * u * u * p[0].x + 3 * u * u * t * p[1].x + 3 * u * t * t * p[2].x + t * t * t * p[3].x,
			u * u * u * p[0].y + 3 * u * u * t * p[1].y + 3 * u * t * t * p[2].y + t * t * t * p[3].y};
	}

	return p[0];
}

PathPoint derivative(const PathSegment& s, double t) {
	const PathPoint* p = s.points;
	const double u = 1.0 - t;

	switch(s.kind) {
	case PathSegment::Kind::Line: return {p[1].x - p[0].x, p[1].y - p[0].y};
	case PathSegment::Kind::Quadratic:
		return {2 * (u * (p[1].x - p[0].x) + t * (p[2].x - p[1].x)), 2 * (u * (p[1].y - p[0].y) + t * (p[2].y - p[1].y))};
	case PathSegment::Kind::Cubic:
		return {3 * (u * u * (p[1].x - p[0].x) + 2 * u * t * (p[2].x - p[1].x) + t * t * (p[3].x - p[2].x)),
			3 * (u * u * (p[1].y - p[0].y) + 2 * u * t * (p[2].y - p[1].y) + t * t * (p[3].y - p[2].y))};
	}

	return {0, 0};
}

double speed(const PathSegment& s, double t) {
	const PathPoint d = derivative(s, t);

	return std::hypot(d.x, d.y);
}

// Length of the segment between parameters a and b.
double lengthBetween(const PathSegment& s, double a, double b) {
	const double half = 0.5 * (b - a);
	const double middle = 0.5 * (a + b);
	double sum = 0;

	for(int i = 0; i < 8; i++) sum += GAUSS_WEIGHTS[i] * speed(s, middle + half * GAUSS_NODES[i]);

	return sum * half;
}

// The tangent angle at t; where the derivative vanishes (a cusp or a control point on an end),
// the direction of the nearest motion, else of the segment's chord.
double tangentAngle(const PathSegment& s, double t) {
	PathPoint d = derivative(s, t);

	if(d.x == 0 && d.y == 0) {
		const PathPoint a = position(s, std::max(0.0, t - 1e-6));
		const PathPoint b = position(s, std::min(1.0, t + 1e-6));

		d = {b.x - a.x, b.y - a.y};
	}

	if(d.x == 0 && d.y == 0) d = {s.end().x - s.start().x, s.end().y - s.start().y};

	return std::atan2(d.y, d.x);
}

} // namespace

void Path::buildLengthTable() const {
	if(_lengthTableBuilt) return;

	_lengthTable.clear();

	double cumulative = 0;

	for(std::size_t i = 0; i < _subPaths.size(); i++) {
		for(std::size_t j = 0; j < _subPaths[i].segments.size(); j++) {
			const PathSegment& s = _subPaths[i].segments[j];

			for(int k = 0; k < PARTS_PER_SEGMENT; k++) {
				const double t0 = double(k) / PARTS_PER_SEGMENT;
				const double t1 = double(k + 1) / PARTS_PER_SEGMENT;

				cumulative += lengthBetween(s, t0, t1);
				_lengthTable.push_back({i, j, t0, t1, cumulative});
			}
		}
	}

	_lengthTableBuilt = true;
}

slug_t Path::arcLength() const {
	buildLengthTable();

	return _lengthTable.empty() ? 0 : cv(_lengthTable.back().cumulative);
}

PathSample Path::sample(double t) const {
	if(std::isnan(t)) throw std::invalid_argument("Path::sample: t is NaN");

	if(_subPaths.empty()) throw std::logic_error("Path::sample: the path has no points");

	buildLengthTable();

	const double total = _lengthTable.empty() ? 0.0 : _lengthTable.back().cumulative;

	if(!(total > 0)) return {cv(_subPaths.front().start.x), cv(_subPaths.front().start.y), 0};

	const double target = std::clamp(t, 0.0, 1.0) * total;
	auto it = std::lower_bound(_lengthTable.begin(), _lengthTable.end(), target,
		[](const LengthEntry& e, double value) { return e.cumulative < value; });

	if(it == _lengthTable.end()) --it;

	const LengthEntry& entry = *it;
	const double before = it == _lengthTable.begin() ? 0.0 : (it - 1)->cumulative;
	const PathSegment& segment = _subPaths[entry.subPath].segments[entry.segment];
	const double wanted = std::min(target - before, entry.cumulative - before);
	const double partLength = entry.cumulative - before;

	// Invert length(t0, u) = wanted within the part (monotone in u).
	double lo = entry.t0;
	double hi = entry.t1;
	double u = partLength > 0 ? entry.t0 + (entry.t1 - entry.t0) * (wanted / partLength) : entry.t0;

	for(int i = 0; i < INVERSION_STEPS; i++) {
		const double f = lengthBetween(segment, entry.t0, u) - wanted;

		if(std::fabs(f) <= 1e-15 * total) break;

		if(f > 0) hi = u;
		else lo = u;

		const double v = speed(segment, u);
		const double next = v > 0 ? u - f / v : 0.5 * (lo + hi);

		u = next > lo && next < hi ? next : 0.5 * (lo + hi);
	}

	const PathPoint p = position(segment, u);

	return {cv(p.x), cv(p.y), cv(tangentAngle(segment, u))};
}

} // namespace slughorn::canvas
