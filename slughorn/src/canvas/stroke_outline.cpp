// Stroke expansion. An outline is traced as one loop per open sub-path (right side forward, end
// cap, left side backward, start cap) or two per closed one. The inner side of every join runs
// through the join's vertex: the loop is then the sum of one consistently oriented loop per
// segment and per join, so its winding is nonzero exactly on the union of the swept pen, even
// where the offsets of neighbouring segments cross. Within a curve tighter than half the width
// the offset itself runs backwards; there the loop follows the centers of curvature, and the
// region between them and the offset becomes a contour of its own (see offsetPiece()).

#include "canvas/stroke_outline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "canvas/arc_quadratics.hpp"

namespace slughorn::canvas {

namespace {

// Geometry this much smaller than the half-width (relative) counts as a point.
constexpr double DEGENERATE_RATIO = 1e-9;

// Curves that deviate from their chord by less than this fraction of the tolerance are lines.
constexpr double STRAIGHTNESS_RATIO = 0.01;

// Bisection depth limit of one offset curve: 2^12 pieces at most, reached only at cusps.
constexpr int MAX_OFFSET_DEPTH = 12;

// Points of each offset piece compared with the exact offset (interior, evenly spaced in t).
constexpr int OFFSET_ERROR_SAMPLES = 7;

// Samples of a piece searched for where its offset becomes tighter than the curvature.
constexpr int TIGHTNESS_SAMPLES = 64;

// Central-difference step for tangents of the centers of curvature, relative to the interval.
constexpr double TANGENT_STEP = 1e-6;

// Newton steps of the closest-point search on a candidate quadratic.
constexpr int CLOSEST_POINT_STEPS = 6;

PathPoint operator+(PathPoint a, PathPoint b) { return {a.x + b.x, a.y + b.y}; }
PathPoint operator-(PathPoint a, PathPoint b) { return {a.x - b.x, a.y - b.y}; }
PathPoint operator*(PathPoint a, double s) { return {a.x * s, a.y * s}; }
double dot(PathPoint a, PathPoint b) { return a.x * b.x + a.y * b.y; }
double cross(PathPoint a, PathPoint b) { return a.x * b.y - a.y * b.x; }
double length(PathPoint a) { return std::hypot(a.x, a.y); }
PathPoint unit(PathPoint a) { return a * (1.0 / length(a)); }
// The left normal (counter-clockwise quarter turn) of a direction.
PathPoint leftNormal(PathPoint a) { return {-a.y, a.x}; }

// One centerline piece: a line, a quadratic or a cubic (p[0] .. p[order]), without cusps.
struct Piece {
	PathSegment::Kind kind;
	PathPoint p[4];

	std::size_t order() const { return static_cast<std::size_t>(kind) + 1; }
	PathPoint start() const { return p[0]; }
	PathPoint end() const { return p[order()]; }

	PathPoint at(double t) const {
		const double s = 1.0 - t;

		switch(kind) {
		case PathSegment::Kind::Line: return p[0] * s + p[1] * t;
		case PathSegment::Kind::Quadratic: return p[0] * (s * s) + p[1] * (2.0 * s * t) + p[2] * (t * t);
		case PathSegment::Kind::Cubic: break;
		}

		return p[0] * (s * s * s) + p[1] * (3.0 * s * s * t) + p[2] * (3.0 * s * t * t) + p[3] * (t * t * t);
	}

	PathPoint derivative(double t) const {
		const double s = 1.0 - t;

		switch(kind) {
		case PathSegment::Kind::Line: return p[1] - p[0];
		case PathSegment::Kind::Quadratic: return ((p[1] - p[0]) * s + (p[2] - p[1]) * t) * 2.0;
		case PathSegment::Kind::Cubic: break;
		}

		return ((p[1] - p[0]) * (s * s) + (p[2] - p[1]) * (2.0 * s * t) + (p[3] - p[2]) * (t * t)) * 3.0;
	}

	PathPoint secondDerivative(double t) const {
		switch(kind) {
		case PathSegment::Kind::Line: return {0, 0};
		case PathSegment::Kind::Quadratic: return (p[0] - p[1] * 2.0 + p[2]) * 2.0;
		case PathSegment::Kind::Cubic: break;
		}

		return ((p[2] - p[1] * 2.0 + p[0]) * (1.0 - t) + (p[3] - p[2] * 2.0 + p[1]) * t) * 6.0;
	}

	// Unit tangent; where the derivative vanishes (a control point on an end) the direction to
	// the next distinct control point, at the end from the previous one.
	PathPoint direction(double t, double tiny) const {
		const PathPoint d = derivative(t);

		if(length(d) > tiny) return unit(d);

		const std::size_t n = order();

		if(t < 0.5) {
			for(std::size_t i = 1; i <= n; i++)
				if(length(p[i] - p[0]) > tiny) return unit(p[i] - p[0]);
		} else {
			for(std::size_t i = n; i-- > 0;)
				if(length(p[n] - p[i]) > tiny) return unit(p[n] - p[i]);
		}

		return unit(end() - start());
	}

	PathPoint startDirection(double tiny) const { return direction(0.0, tiny); }
	PathPoint endDirection(double tiny) const { return direction(1.0, tiny); }
};

Piece linePiece(PathPoint a, PathPoint b) {
	return {PathSegment::Kind::Line, {a, b, {}, {}}};
}

PathSegment lineSegment(PathPoint a, PathPoint b) {
	PathSegment s;

	s.kind = PathSegment::Kind::Line;
	s.points[0] = a;
	s.points[1] = b;

	return s;
}

PathSegment quadSegment(PathPoint a, PathPoint c, PathPoint b) {
	PathSegment s;

	s.kind = PathSegment::Kind::Quadratic;
	s.points[0] = a;
	s.points[1] = c;
	s.points[2] = b;

	return s;
}

PathSegment reversed(const PathSegment& s) {
	return s.kind == PathSegment::Kind::Line ? lineSegment(s.points[1], s.points[0])
											 : quadSegment(s.points[2], s.points[1], s.points[0]);
}

// Accumulates one closed contour; every segment starts exactly where the previous ended.
class ContourBuilder {
public:
	explicit ContourBuilder(PathPoint start): _start(start), _current(start) {}

	PathPoint current() const { return _current; }

	void lineTo(PathPoint p) {
		if(p == _current) return;

		_segments.push_back(lineSegment(_current, p));
		_current = p;
	}

	void quadTo(PathPoint control, PathPoint p) {
		_segments.push_back(quadSegment(_current, control, p));
		_current = p;
	}

	// An arc around `center` from the current point, sweeping `sweep`, ending exactly at `target`.
	void arcTo(PathPoint center, double radius, double sweep, PathPoint target) {
		const double from = std::atan2(_current.y - center.y, _current.x - center.x);
		const std::vector<ArcPiece> pieces = arcQuadratics(center.x, center.y, radius, radius, from, sweep);

		for(std::size_t i = 0; i < pieces.size(); i++) quadTo(pieces[i].control, i + 1 == pieces.size() ? target : pieces[i].end);

		lineTo(target);
	}

	// Appends another chain backwards (it must end at the current point).
	void appendReversed(const std::vector<PathSegment>& chain) {
		for(auto it = chain.rbegin(); it != chain.rend(); ++it) {
			PathSegment s = reversed(*it);

			s.points[0] = _current;
			_segments.push_back(s);
			_current = s.end();
		}
	}

	const std::vector<PathSegment>& segments() const { return _segments; }

	SubPath close() {
		lineTo(_start);

		if(!_segments.empty()) _segments.back().points[_segments.back().order()] = _start;

		SubPath sub;

		sub.start = _start;
		sub.segments = std::move(_segments);
		sub.closed = true;
		sub.outline = true;

		return sub;
	}

private:
	PathPoint _start;
	PathPoint _current;
	std::vector<PathSegment> _segments;
};

// Distance from x to the quadratic (a, c, b), by Newton's method from the parameter `guess`.
double distanceToQuadratic(PathPoint a, PathPoint c, PathPoint b, PathPoint x, double guess) {
	const PathPoint d1 = (c - a) * 2.0;          // Q'(0)
	const PathPoint d2 = (a - c * 2.0 + b) * 2.0; // Q''
	double u = guess;

	for(int i = 0; i < CLOSEST_POINT_STEPS; i++) {
		const double s = 1.0 - u;
		const PathPoint q = a * (s * s) + c * (2.0 * s * u) + b * (u * u);
		const PathPoint dq = d1 + d2 * u;
		const PathPoint r = q - x;
		const double f = dot(r, dq);
		const double df = dot(dq, dq) + dot(r, d2);

		if(!(df > 0)) break;

		u = std::clamp(u - f / df, 0.0, 1.0);
	}

	const double s = 1.0 - u;
	const PathPoint q = a * (s * s) + c * (2.0 * s * u) + b * (u * u);

	return std::min({length(q - x), length(a - x), length(b - x)});
}

SubPath reversedContour(const SubPath& sub);

class Stroker {
public:
	Stroker(double halfWidth, const StrokeStyle& style, double tolerance)
		: _h(halfWidth), _style(style), _tolerance(tolerance), _tiny(halfWidth * DEGENERATE_RATIO),
		  // Tangent changes below this are not joins: the offsets' gap is under the tolerance.
		  _smoothAngle(0.5 * tolerance / halfWidth), _straightness(STRAIGHTNESS_RATIO * tolerance) {}

	// Not reentrant: one Stroker per centerline.
	std::vector<SubPath> run(const SubPath& centerline) {
		std::vector<Piece> pieces = decompose(centerline);
		std::vector<SubPath> out;

		if(pieces.empty()) {
			if(!centerline.segments.empty()) zeroLengthCap(centerline.start, out);

			return out;
		}

		if(centerline.closed) {
			out.push_back(closedSide(pieces, -_h));

			ContourBuilder left(offsetStart(pieces.front(), _h));

			closedChain(left, pieces, _h);

			ContourBuilder inner(left.current());

			inner.appendReversed(left.segments());
			out.push_back(inner.close());
			out.insert(out.end(), _swallowtails.begin(), _swallowtails.end());

			return out;
		}

		ContourBuilder right(offsetStart(pieces.front(), -_h));

		chain(right, pieces, -_h);
		endCap(right, pieces.back());

		ContourBuilder left(offsetStart(pieces.front(), _h));

		chain(left, pieces, _h);
		right.appendReversed(left.segments());
		startCap(right, pieces.front());
		out.push_back(right.close());
		out.insert(out.end(), _swallowtails.begin(), _swallowtails.end());

		return out;
	}

private:
	bool negligible(PathPoint v) const { return length(v) <= _tiny; }

	void addQuadratic(std::vector<Piece>& pieces, PathPoint p0, PathPoint p1, PathPoint p2) const {
		const PathPoint chord = p2 - p0;

		if(negligible(chord) && negligible(p1 - p0)) return;

		const double chordLength = length(chord);
		// A control point this close to the chord bends the curve by half as much: straight.
		const bool collinear = chordLength > _tiny && std::fabs(cross(p1 - p0, chord)) / chordLength <= 2 * _straightness;

		if(!collinear) {
			pieces.push_back({PathSegment::Kind::Quadratic, {p0, p1, p2, {}}});
			return;
		}

		// On its chord's line: straight, or a hairpin turning back at the extreme point.
		const double along = dot(p1 - p0, chord) / (chordLength * chordLength);

		if(along >= 0 && along <= 1) {
			pieces.push_back(linePiece(p0, p2));
			return;
		}

		const PathPoint second = p0 - p1 * 2.0 + p2;
		const double t = dot(p0 - p1, second) / dot(second, second);
		const PathPoint tip = Piece{PathSegment::Kind::Quadratic, {p0, p1, p2, {}}}.at(t);

		if(!negligible(tip - p0)) pieces.push_back(linePiece(p0, tip));
		if(!negligible(p2 - tip)) pieces.push_back(linePiece(tip, p2));
	}

	// A cubic, split at its cusps (where the derivative vanishes and the direction turns back).
	void addCubic(std::vector<Piece>& pieces, const PathPoint (&p)[4]) const {
		double size = 0;

		for(int i = 1; i < 4; i++) size = std::max(size, length(p[i] - p[0]));

		if(size <= _tiny) return;

		const Piece whole{PathSegment::Kind::Cubic, {p[0], p[1], p[2], p[3]}};
		const PathPoint chord = p[3] - p[0];
		const double chordLength = length(chord);

		// Control points near the chord and between its ends: a line (the cubic stays in their hull).
		if(chordLength > _tiny) {
			bool straight = true;

			for(int i = 1; i <= 2; i++) {
				const double along = dot(p[i] - p[0], chord) / (chordLength * chordLength);

				straight = straight && along >= 0 && along <= 1 && std::fabs(cross(p[i] - p[0], chord)) / chordLength <= _straightness;
			}

			if(straight) {
				pieces.push_back(linePiece(p[0], p[3]));
				return;
			}
		}

		// Derivative / 3 = a t^2 + b t + c per axis; cusps are common roots of both axes.
		const PathPoint a = p[3] - p[2] * 3.0 + p[1] * 3.0 - p[0];
		const PathPoint b = (p[2] - p[1] * 2.0 + p[0]) * 2.0;
		const PathPoint c = p[1] - p[0];
		std::vector<double> cusps;

		for(const bool alongX : {true, false}) {
			const double qa = alongX ? a.x : a.y;
			const double qb = alongX ? b.x : b.y;
			const double qc = alongX ? c.x : c.y;
			std::vector<double> roots;

			if(std::fabs(qa) > 1e-14 * size) {
				const double disc = qb * qb - 4 * qa * qc;

				if(disc >= 0) {
					const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));

					roots.push_back(q / qa);
					if(q != 0) roots.push_back(qc / q);
				}
			}

			else if(std::fabs(qb) > 1e-14 * size) roots.push_back(-qc / qb);

			for(double t : roots)
				if(t > 1e-9 && t < 1 - 1e-9 && length(whole.derivative(t)) <= 1e-7 * size) cusps.push_back(t);
		}

		std::sort(cusps.begin(), cusps.end());

		double from = 0;

		for(std::size_t i = 0; i <= cusps.size(); i++) {
			const double to = i < cusps.size() ? cusps[i] : 1.0;

			if(to - from > 1e-9) pieces.push_back(subCubic(whole, from, to));

			from = to;
		}
	}

	// The part [t0, t1] of a cubic (blossoming).
	static Piece subCubic(const Piece& c, double t0, double t1) {
		if(t0 == 0 && t1 == 1) return c;

		const auto blossom = [&](double u, double v, double w) {
			const auto lerp = [](PathPoint x, PathPoint y, double t) { return x * (1 - t) + y * t; };
			const PathPoint a = lerp(c.p[0], c.p[1], u), b = lerp(c.p[1], c.p[2], u), d = lerp(c.p[2], c.p[3], u);

			return lerp(lerp(a, b, v), lerp(b, d, v), w);
		};

		return {PathSegment::Kind::Cubic, {blossom(t0, t0, t0), blossom(t0, t0, t1), blossom(t0, t1, t1), blossom(t1, t1, t1)}};
	}

	std::vector<Piece> decompose(const SubPath& sub) const {
		std::vector<Piece> pieces;

		for(const PathSegment& s : sub.segments) {
			const PathPoint* p = s.points;

			switch(s.kind) {
			case PathSegment::Kind::Line:
				if(!negligible(p[1] - p[0])) pieces.push_back(linePiece(p[0], p[1]));
				break;
			case PathSegment::Kind::Quadratic: addQuadratic(pieces, p[0], p[1], p[2]); break;
			case PathSegment::Kind::Cubic: addCubic(pieces, s.points); break;
			}
		}

		// Pieces meet exactly (cusp splits are evaluated twice).
		for(std::size_t i = 1; i < pieces.size(); i++) pieces[i].p[0] = pieces[i - 1].end();

		return pieces;
	}

	PathPoint offsetStart(const Piece& piece, double d) const {
		return piece.start() + leftNormal(piece.startDirection(_tiny)) * d;
	}

	PathPoint offsetEnd(const Piece& piece, double d) const {
		return piece.end() + leftNormal(piece.endDirection(_tiny)) * d;
	}

	PathPoint offsetAt(const Piece& piece, double t, double d) const {
		return piece.at(t) + leftNormal(piece.direction(t, _tiny)) * d;
	}

	// Quadratics from `from` (the builder's current point) to `to` approximating point(t) over
	// [t0, t1] within the tolerance: each candidate's control point is where the end tangents
	// meet (the chord's midpoint when they do not), checked against point(t) at interior samples,
	// bisected until it passes.
	template<typename PointAt, typename TangentAt>
	void approximate(ContourBuilder& b, const PointAt& point, const TangentAt& tangent, double t0, double t1,
		PathPoint from, PathPoint to, int depth) const {
		const PathPoint tangent0 = tangent(t0, t0, t1);
		const PathPoint tangent1 = tangent(t1, t0, t1);
		const PathPoint chord = to - from;
		const double denominator = cross(tangent0, tangent1);
		PathPoint control = (from + to) * 0.5;

		if(std::fabs(denominator) > 1e-12) {
			const double s = cross(chord, tangent1) / denominator;
			const double u = -cross(chord, tangent0) / denominator;

			if(s > 0 && u > 0) control = from + tangent0 * s;
		}

		// The outline is stored in slug_t: an error below the resolution of its coordinates cannot
		// be bisected away (a stroke far thinner than its coordinates' magnitude, width 1e-26 at
		// 1.5, went to MAX_OFFSET_DEPTH on every curve: 4096 pieces each, the canvas fuzzer's slow input).
		const double magnitude = std::max({std::fabs(from.x), std::fabs(from.y), std::fabs(control.x), std::fabs(control.y),
			std::fabs(to.x), std::fabs(to.y)});
		const double tolerance = std::max(_tolerance, double(std::numeric_limits<slug_t>::epsilon()) * magnitude);
		double error = 0;

		for(int k = 1; k <= OFFSET_ERROR_SAMPLES && error <= tolerance; k++) {
			const double f = double(k) / double(OFFSET_ERROR_SAMPLES + 1);

			error = std::max(error, distanceToQuadratic(from, control, to, point(t0 + (t1 - t0) * f), f));
		}

		if(error <= tolerance || depth >= MAX_OFFSET_DEPTH) {
			b.quadTo(control, to);
			return;
		}

		const double tm = 0.5 * (t0 + t1);
		const PathPoint middle = point(tm);

		approximate(b, point, tangent, t0, tm, from, middle, depth + 1);
		approximate(b, point, tangent, tm, t1, middle, to, depth + 1);
	}

	// > 0 where the side at distance d is tighter than its offset: d * curvature > 1, i.e. the
	// center of curvature lies between the centerline and the offset point.
	static double tightness(const Piece& piece, double t, double d) {
		const PathPoint d1 = piece.derivative(t);
		const double speed = length(d1);

		return d * cross(d1, piece.secondDerivative(t)) - speed * speed * speed;
	}

	// The center of curvature at t (only where tightness() > 0, so the curvature is not zero).
	PathPoint evolute(const Piece& piece, double t) const {
		const PathPoint d1 = piece.derivative(t);
		const double speed = length(d1);

		// Where the derivative vanishes (a cubic's control point on its end: "c 0,0 ..." in SVG)
		// the radius, speed^3 / cross, goes to 0 like speed^2: the center is the point itself.
		if(!(speed > _tiny)) return piece.at(t);
		const double radius = speed * speed * speed / cross(d1, piece.secondDerivative(t));

		return piece.at(t) + leftNormal(piece.direction(t, _tiny)) * radius;
	}

	// Parameters splitting [0, 1] where tightness() changes sign (sampled, then bisected).
	static std::vector<double> tightnessBreaks(const Piece& piece, double d) {
		std::vector<double> breaks{0.0};
		double previous = tightness(piece, 0, d);

		for(int i = 1; i <= TIGHTNESS_SAMPLES; i++) {
			const double t = double(i) / TIGHTNESS_SAMPLES;
			const double value = tightness(piece, t, d);

			if((previous > 0) != (value > 0)) {
				double lo = double(i - 1) / TIGHTNESS_SAMPLES;
				double hi = t;

				for(int k = 0; k < 60; k++) {
					const double mid = 0.5 * (lo + hi);

					((tightness(piece, mid, d) > 0) == (previous > 0) ? lo : hi) = mid;
				}

				breaks.push_back(0.5 * (lo + hi));
			}

			previous = value;
		}

		breaks.push_back(1.0);

		return breaks;
	}

	// The signed area of a closed contour of lines and quadratics (Green's theorem, exact).
	static double signedArea(const SubPath& contour) {
		double area = 0;

		for(const PathSegment& s : contour.segments) {
			const PathPoint a = s.points[0];
			const PathPoint e = s.end();
			const PathPoint c = s.kind == PathSegment::Kind::Line ? (a + e) * 0.5 : s.points[1];

			area += (cross(a, c) + cross(c, e)) / 3.0 + cross(a, e) / 6.0;
		}

		return 0.5 * area;
	}

	// The offset of a piece on the side at distance d, from the builder's current point (the
	// piece's offset start) to its offset end. Where that side is tighter than d the offset runs
	// backwards (a swallowtail whose winding would cancel the stroke's): the outline follows the
	// centers of curvature instead, and the region between them and the true offset is added as a
	// separate counter-clockwise contour.
	void offsetPiece(ContourBuilder& b, const Piece& piece, double d) {
		const PathPoint end = offsetEnd(piece, d);

		if(piece.kind == PathSegment::Kind::Line) {
			b.lineTo(end);
			return;
		}

		const auto offsetPoint = [&](double t) { return offsetAt(piece, t, d); };
		const auto evolutePoint = [&](double t) { return evolute(piece, t); };
		const auto forward = [&](double t, double, double) { return piece.direction(t, _tiny); };
		const auto backward = [&](double t, double, double) { return piece.direction(t, _tiny) * -1.0; };
		// The centers of curvature's tangent, by a central difference kept inside [lo, hi].
		const auto evoluteTangent = [&](double t, double lo, double hi) {
			const double step = TANGENT_STEP * (hi - lo);

			return unit(evolute(piece, std::min(hi, t + step)) - evolute(piece, std::max(lo, t - step)));
		};

		const std::vector<double> breaks = tightnessBreaks(piece, d);

		for(std::size_t i = 0; i + 1 < breaks.size(); i++) {
			const double t0 = breaks[i];
			const double t1 = breaks[i + 1];
			const bool last = i + 2 == breaks.size();

			if(!(tightness(piece, 0.5 * (t0 + t1), d) > 0)) {
				approximate(b, offsetPoint, forward, t0, t1, b.current(), last ? end : offsetPoint(t1), 0);
				continue;
			}

			const PathPoint e0 = evolutePoint(t0);
			const PathPoint e1 = evolutePoint(t1);

			b.lineTo(e0);
			approximate(b, evolutePoint, evoluteTangent, t0, t1, e0, e1, 0);
			b.lineTo(last ? end : offsetPoint(t1));

			ContourBuilder swallowtail(e0);
			ContourBuilder reversedOffset(offsetPoint(t0));

			approximate(swallowtail, evolutePoint, evoluteTangent, t0, t1, e0, e1, 0);
			swallowtail.lineTo(offsetPoint(t1));
			approximate(reversedOffset, offsetPoint, backward, t0, t1, offsetPoint(t0), offsetPoint(t1), 0);
			swallowtail.appendReversed(reversedOffset.segments());

			SubPath contour = swallowtail.close();

			_swallowtails.push_back(signedArea(contour) < 0 ? reversedContour(contour) : contour);
		}
	}

	// Joins piece `a` to piece `next` on the side at distance d (the builder is at a's offset end).
	void join(ContourBuilder& b, const Piece& a, const Piece& next, double d) const {
		const PathPoint in = a.endDirection(_tiny);
		const PathPoint out = next.startDirection(_tiny);
		const PathPoint target = offsetStart(next, d);
		const double turn = std::atan2(cross(in, out), dot(in, out)); // signed, (-pi, pi]

		if(std::fabs(turn) <= _smoothAngle) {
			b.lineTo(target);
			return;
		}

		// A left turn (or an exact reversal) has its outer side on the right.
		const bool left = turn > 0;
		const bool outer = left ? d < 0 : d > 0;
		const PathPoint vertex = a.end();

		if(!outer) {
			b.lineTo(vertex);
			b.lineTo(target);
			return;
		}

		switch(_style.join) {
		case LineJoin::Round: b.arcTo(vertex, _h, turn, target); return;
		case LineJoin::Miter: {
			const double half = 0.5 * std::fabs(turn);
			const double ratio = 1.0 / std::cos(half);

			if(std::fabs(turn) < std::numbers::pi && ratio <= double(_style.miterLimit)) {
				const PathPoint bisector = unit(leftNormal(in) + leftNormal(out)) * (d > 0 ? 1.0 : -1.0);

				b.lineTo(vertex + bisector * (_h * ratio));
			}

			b.lineTo(target);
			return;
		}
		case LineJoin::Bevel: b.lineTo(target); return;
		}
	}

	void chain(ContourBuilder& b, const std::vector<Piece>& pieces, double d) {
		for(std::size_t i = 0; i < pieces.size(); i++) {
			offsetPiece(b, pieces[i], d);

			if(i + 1 < pieces.size()) join(b, pieces[i], pieces[i + 1], d);
		}
	}

	void closedChain(ContourBuilder& b, const std::vector<Piece>& pieces, double d) {
		chain(b, pieces, d);
		join(b, pieces.back(), pieces.front(), d);
	}

	SubPath closedSide(const std::vector<Piece>& pieces, double d) {
		ContourBuilder b(offsetStart(pieces.front(), d));

		closedChain(b, pieces, d);

		return b.close();
	}

	// From the right offset of the end to the left one, around the end point.
	void endCap(ContourBuilder& b, const Piece& last) const {
		const PathPoint direction = last.endDirection(_tiny);
		const PathPoint target = offsetEnd(last, _h);

		cap(b, last.end(), direction, target);
	}

	// From the left offset of the start to the right one, around the start point.
	void startCap(ContourBuilder& b, const Piece& first) const {
		const PathPoint direction = first.startDirection(_tiny) * -1.0;
		const PathPoint target = offsetStart(first, -_h);

		cap(b, first.start(), direction, target);
	}

	// A cap at `point` facing `outward`, from the builder's point to `target` (counter-clockwise).
	void cap(ContourBuilder& b, PathPoint point, PathPoint outward, PathPoint target) const {
		switch(_style.cap) {
		case LineCap::Butt: b.lineTo(target); return;
		case LineCap::Square:
			b.lineTo(b.current() + outward * _h);
			b.lineTo(target + outward * _h);
			b.lineTo(target);
			return;
		case LineCap::Round: b.arcTo(point, _h, std::numbers::pi, target); return;
		}
	}

	// A sub-path of zero length: the cap shape alone.
	void zeroLengthCap(PathPoint point, std::vector<SubPath>& out) const {
		if(_style.cap == LineCap::Butt) return;

		if(_style.cap == LineCap::Round) {
			ContourBuilder b(point + PathPoint{_h, 0});

			b.arcTo(point, _h, 2.0 * std::numbers::pi, b.current());
			out.push_back(b.close());
			return;
		}

		ContourBuilder b(point + PathPoint{-_h, -_h});

		b.lineTo(point + PathPoint{_h, -_h});
		b.lineTo(point + PathPoint{_h, _h});
		b.lineTo(point + PathPoint{-_h, _h});
		out.push_back(b.close());
	}

	double _h;
	StrokeStyle _style;
	double _tolerance;
	double _tiny;
	double _smoothAngle;
	double _straightness;
	// Contours filling the regions where an offset runs backwards (see offsetPiece()).
	std::vector<SubPath> _swallowtails;
};

SubPath reversedContour(const SubPath& sub) {
	SubPath r = sub;

	r.segments.clear();

	for(auto it = sub.segments.rbegin(); it != sub.segments.rend(); ++it) r.segments.push_back(reversed(*it));

	return r;
}

} // namespace

std::vector<SubPath> strokeOutline(const SubPath& centerline, double halfWidth, const StrokeStyle& style,
	double tolerance, bool cw) {
	std::vector<SubPath> contours = Stroker(halfWidth, style, tolerance).run(centerline);

	if(cw)
		for(SubPath& contour : contours) contour = reversedContour(contour);

	return contours;
}

} // namespace slughorn::canvas
