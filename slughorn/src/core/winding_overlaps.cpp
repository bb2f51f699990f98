#include "core/winding_overlaps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "slughorn/exact_coverage.hpp"
#include "slughorn/shape.hpp"

namespace slughorn {

namespace {

// Curves closer than this fraction of the extent meet; a pair still undecided at this depth, or
// a shape whose pair tests exceed its budget, counts as meeting (so does a pathological shape:
// the per-crossing fill rule and exact coverage's supersampled path are right for any shape).
constexpr double MEETING_TOLERANCE = 1e-9;
constexpr int MAX_MEETING_DEPTH = 60;
// The budget bounds the build time of an adversarial shape: pair tests per curve, at most
// 2^18 per shape (which let mutated 1.x DejaVu files, several such shapes each, take 0.8-1.3 s
// in the fuzzing build before the fat-line test). The most any real shape measured needs:
// 41 tests per curve (952 for 23 curves, 1,500 Papirus app icons), 6.4 (full DejaVu Sans
// charmap), 2.5 (400 Adwaita icons); the largest shape totals 4,477 (Papirus).
constexpr std::size_t MAX_PAIR_TESTS_PER_CURVE = 256;
constexpr std::size_t MAX_PAIR_TESTS = std::size_t{1} << 18;

constexpr std::size_t NO_NEXT = std::numeric_limits<std::size_t>::max();

using namespace geometry;

// The halves of a piece.
std::pair<CurvePiece, CurvePiece> splitPiece(const CurvePiece& piece) {
	const auto [first, second] = splitHalf(piece.curve);

	return {{first, piece.hasStart, false}, {second, false, piece.hasEnd}};
}

double pointSegmentDistance(Point p, Point a, Point b) {
	const Point ab = b - a;
	const double lengthSquared = dot(ab, ab);
	const double t = lengthSquared > 0.0 ? std::clamp(dot(p - a, ab) / lengthSquared, 0.0, 1.0) : 0.0;

	return length(p - (a + t * ab));
}

// Distance between the segments ab and cd (0 when they cross).
double segmentDistance(Point a, Point b, Point c, Point d) {
	const double abc = cross(b - a, c - a);
	const double abd = cross(b - a, d - a);
	const double cda = cross(d - c, a - c);
	const double cdb = cross(d - c, b - c);

	if(((abc > 0.0 && abd < 0.0) || (abc < 0.0 && abd > 0.0)) && ((cda > 0.0 && cdb < 0.0) || (cda < 0.0 && cdb > 0.0)))
		return 0.0;

	// Pairwise, as controlBox (quadratic_geometry.hpp): the same value without the initializer
	// list's loop, 9% of an overlap test's subdivision in the fuzzing build.
	return std::min(std::min(pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d)),
		std::min(pointSegmentDistance(c, a, b), pointSegmentDistance(d, a, b)));
}

// The cone, with its apex at one end of a piece, that holds the piece.
struct Cone {
	Point u;
	Point v;
};

Cone endCone(const Quadratic& q) { return {q.p1 - q.p2, q.p0 - q.p2}; }
Cone startCone(const Quadratic& q) { return {q.p1 - q.p0, q.p2 - q.p0}; }

// Gives a zero edge the other edge's direction and orders the edges counter-clockwise; false
// when both are zero.
bool normalize(Cone& cone) {
	const bool zeroU = isZero(cone.u);
	const bool zeroV = isZero(cone.v);

	if(zeroU && zeroV) return false;
	if(zeroU) cone.u = cone.v;
	else if(zeroV) cone.v = cone.u;
	if(cross(cone.u, cone.v) < 0.0) std::swap(cone.u, cone.v);

	return true;
}

// Whether two cones with the same apex share only the apex (a lambda for the containment test,
// which the compiler inlines where it kept a function call).
bool conesDisjoint(Cone a, Cone b) {
	if(!normalize(a) || !normalize(b)) return true;

	const auto isHalfTurn = [](const Cone& c) { return cross(c.u, c.v) == 0.0 && dot(c.u, c.v) < 0.0; };

	if(isHalfTurn(a) || isHalfTurn(b)) return false;

	const auto contains = [](const Cone& cone, Point w) {
		return cross(cone.u, w) >= 0.0 && cross(w, cone.v) >= 0.0 && (dot(w, cone.u) > 0.0 || dot(w, cone.v) > 0.0);
	};

	return !contains(a, b.u) && !contains(a, b.v) && !contains(b, a.u) && !contains(b, a.v);
}

// Recursive subdivision of a curve pair with a budget (the budget runs over the whole shape, so
// the order of the pairs and pieces decides when it ends).
// Control boxes are computed once per piece.
class MeetingTest {
public:
	MeetingTest(double tolerance, std::size_t curves):
		_tolerance(tolerance), _budget(std::min(MAX_PAIR_TESTS, MAX_PAIR_TESTS_PER_CURVE * curves)) {}

	// A pair whose control boxes the sweep found overlapping.
	bool meetOverlapping(const CurvePiece& a, const CurvePiece& b, bool joinAB, bool joinBA) {
		if(++_tests > _budget) return true;

		return decide(a, b, joinAB, joinBA, 0);
	}

private:
	bool meet(const CurvePiece& a, const Box& boxA, const CurvePiece& b, const Box& boxB, bool joinAB, bool joinBA,
		int depth) {
		if(++_tests > _budget) return true;
		if(!boxesOverlap(boxA, boxB, _tolerance)) return false;

		return decide(a, b, joinAB, joinBA, depth);
	}

	// A counted pair whose boxes overlap: decided at the joint, from the chords or by a chord's band
	// (fatLineSeparates), else halved.
	bool decide(const CurvePiece& a, const CurvePiece& b, bool joinAB, bool joinBA, int depth) {
		const bool atAB = joinAB && a.hasEnd && b.hasStart;
		const bool atBA = joinBA && b.hasEnd && a.hasStart;

		if(atAB && !atBA) {
			if(conesDisjoint(endCone(a.curve), startCone(b.curve))) return false;
		}
		else if(atBA && !atAB) {
			if(conesDisjoint(endCone(b.curve), startCone(a.curve))) return false;
		}
		else if(!atAB && mayBeFlat(a.curve) && mayBeFlat(b.curve)) {
			const double deviationA = chordDeviation(a.curve);
			const double deviationB = chordDeviation(b.curve);

			if(deviationA <= _tolerance && deviationB <= _tolerance)
				return segmentDistance(a.curve.p0, a.curve.p2, b.curve.p0, b.curve.p2) <=
					deviationA + deviationB + _tolerance;
		}

		if(fatLineSeparates(a.curve, b.curve) || fatLineSeparates(b.curve, a.curve)) return false;
		if(depth >= MAX_MEETING_DEPTH) return true;

		const auto [a0, a1] = splitPiece(a);
		const auto [b0, b1] = splitPiece(b);
		const Box boxA0 = controlBox(a0.curve);
		const Box boxA1 = controlBox(a1.curve);
		const Box boxB0 = controlBox(b0.curve);
		const Box boxB1 = controlBox(b1.curve);

		return meet(a0, boxA0, b0, boxB0, joinAB, joinBA, depth + 1) || meet(a0, boxA0, b1, boxB1, joinAB, joinBA, depth + 1) ||
			meet(a1, boxA1, b0, boxB0, joinAB, joinBA, depth + 1) || meet(a1, boxA1, b1, boxB1, joinAB, joinBA, depth + 1);
	}

	// Whether b lies wholly to one side of the band around a's chord that holds a, by more than
	// the tolerance. Boxes alone cannot part two close parallel curves that run diagonally:
	// their pieces' boxes overlap down to pieces as short as the gap, 2^20 of them for a gap of
	// 1e-6 of the extent, where the band parts them once a piece's bulge is under the gap.
	bool fatLineSeparates(const Quadratic& a, const Quadratic& b) const {
		const Point chord = a.p2 - a.p0;
		const double chordLength = length(chord);

		if(!(chordLength > 0.0)) return false;

		// Distances from the chord's line, scaled by the chord's length. The curve's own reach
		// 2t(1 - t) d(p1) is largest at t = 1/2.
		const auto distance = [&](Point p) { return cross(chord, p - a.p0); };
		const double bulge = 0.5 * distance(a.p1);
		const double margin = _tolerance * chordLength;
		const double below = std::min(0.0, bulge) - margin;
		const double above = std::max(0.0, bulge) + margin;
		const double d0 = distance(b.p0);
		const double d1 = distance(b.p1);
		const double d2 = distance(b.p2);

		return (d0 > above && d1 > above && d2 > above) || (d0 < below && d1 < below && d2 < below);
	}

	// Whether chordDeviation(q) may be within the tolerance: the length it takes is at least the
	// larger component, so most pieces are ruled out without the square root.
	bool mayBeFlat(const Quadratic& q) const {
		const Point d = secondDifference(q);

		return 0.25 * std::max(std::fabs(d.x), std::fabs(d.y)) <= _tolerance;
	}

	double _tolerance;
	std::size_t _budget;
	std::size_t _tests = 0;
};

} // namespace

// Whether any two curves meet other than neighbours at their shared joint: a sweep over the
// control boxes sorted along the axis on which they are narrower in total, then the pair
// subdivision.
bool WindingOverlapTest::anyCurvesMeet(double tolerance) {
	const std::size_t count = _curves.size();
	double widths = 0;
	double heights = 0;

	for(const Box& box : _boxes) {
		widths += box.maxX - box.minX;
		heights += box.maxY - box.minY;
	}

	_entries.resize(count);

	for(std::size_t i = 0; i < count; i++) {
		const Box& box = _boxes[i];

		// The far ends with the tolerance added once, not per pair.
		_entries[i] = heights < widths ? Entry{box.minY, box.maxY + tolerance, box.minX, box.maxX + tolerance, i}
			: Entry{box.minX, box.maxX + tolerance, box.minY, box.maxY + tolerance, i};
	}

	std::sort(_entries.begin(), _entries.end(), [](const Entry& a, const Entry& b) { return a.lo < b.lo; });

	MeetingTest test(tolerance, count);

	for(std::size_t i = 0; i < count; i++) {
		const Entry& a = _entries[i];

		// Sorted by lo, the boxes overlap along the sweep axis exactly while this loop runs, so
		// only the other axis is left of boxesOverlap().
		for(std::size_t j = i + 1; j < count && _entries[j].lo <= a.hiTolerant; j++) {
			const Entry& b = _entries[j];

			if(!(a.otherLo <= b.otherHiTolerant && b.otherLo <= a.otherHiTolerant)) continue;
			if(test.meetOverlapping(_curves[a.curve], _curves[b.curve], _next[a.curve] == b.curve, _next[b.curve] == a.curve))
				return true;
		}
	}

	return false;
}

// With no curves meeting, every contour is a simple closed curve; the regions beside contour c
// have winding W_c (the other contours' winding at a point of c) and W_c + o_c (o_c its
// orientation). Whether all of those are 0 or one common s = +-1. One contour always passes
// (W = 0, o = +-1 or a zero area), and a contour whose box the ray misses adds nothing to W.
bool WindingOverlapTest::regionWindingsUniform(const Curves& curves) {
	const std::size_t contours = _contourStart.size();

	if(contours == 1) return true;

	int sign = 0;

	const auto admit = [&](int winding) {
		if(winding == 0) return true;
		if(winding != 1 && winding != -1) return false;
		if(sign == 0) sign = winding;

		return winding == sign;
	};

	const auto contourEnd = [&](std::size_t c) { return c + 1 < contours ? _contourStart[c + 1] : _curves.size(); };

	// Each contour's box holds its curves' boxes: a ray that misses it misses all of them.
	_contourBoxes.resize(contours);

	for(std::size_t c = 0; c < contours; c++) {
		Box& box = _contourBoxes[c];

		box = _boxes[_contourStart[c]];

		for(std::size_t i = _contourStart[c] + 1; i < contourEnd(c); i++) {
			box.minY = std::min(box.minY, _boxes[i].minY);
			box.maxX = std::max(box.maxX, _boxes[i].maxX);
			box.maxY = std::max(box.maxY, _boxes[i].maxY);
		}
	}

	// Whether the ray towards +x from `origin` may meet `box`.
	const auto rayMeets = [](const Box& box, Point origin) {
		return !(origin.y < box.minY || origin.y > box.maxY || origin.x > box.maxX);
	};

	for(std::size_t c = 0; c < contours; c++) {
		const std::size_t begin = _contourStart[c];
		const std::size_t end = contourEnd(c);
		const Point origin = _curves[begin].curve.p0;
		double area = 0;

		for(std::size_t i = begin; i < end; i++) area += areaTerm(_curves[i].curve, origin);

		if(area == 0.0) continue;

		// The curves of the other contours whose control box the ray towards +x meets.
		_crossing.clear();

		for(std::size_t other = 0; other < contours; other++) {
			if(other == c || !rayMeets(_contourBoxes[other], origin)) continue;

			for(std::size_t i = _contourStart[other]; i < contourEnd(other); i++)
				if(rayMeets(_boxes[i], origin)) _crossing.push_back(curves[i]);
		}

		const int outside = exact::windingNumber(_crossing, origin.x, origin.y);

		if(!admit(outside) || !admit(outside + (area > 0.0 ? 1 : -1))) return false;
	}

	return true;
}

bool WindingOverlapTest::overlaps(const Curves& localCurves, const CurveExtent& extent) {
	if(localCurves.empty()) return false;

	const std::size_t count = localCurves.size();
	// Non-finite as soon as one coordinate is (a sum of floats cannot overflow a double).
	double sum = 0;

	_curves.resize(count);
	_boxes.resize(count);
	_next.resize(count);
	_contourStart.clear();

	// Contours as splitContours() cuts them; a contour whose last end is its first start is closed.
	for(std::size_t i = 0; i < count; i++) {
		const Curve& c = localCurves[i];

		if(i == 0 || localCurves[i - 1].x3 != c.x1 || localCurves[i - 1].y3 != c.y1) _contourStart.push_back(i);

		const Quadratic q = toEm(c);

		_curves[i] = {q};
		_boxes[i] = controlBox(q);
		sum += q.p0.x + q.p0.y + q.p1.x + q.p1.y + q.p2.x + q.p2.y;
	}

	// A non-finite curve leaves the windings undefined: take the path that is right for any shape.
	if(!std::isfinite(sum)) return true;

	for(std::size_t k = 0; k < _contourStart.size(); k++) {
		const std::size_t begin = _contourStart[k];
		const std::size_t end = k + 1 < _contourStart.size() ? _contourStart[k + 1] : count;
		const bool closed = localCurves[end - 1].x3 == localCurves[begin].x1 && localCurves[end - 1].y3 == localCurves[begin].y1;

		for(std::size_t i = begin; i + 1 < end; i++) _next[i] = i + 1;

		_next[end - 1] = closed ? begin : NO_NEXT;
	}

	const double tolerance = MEETING_TOLERANCE * std::max(extent.maxX - extent.minX, extent.maxY - extent.minY);

	return anyCurvesMeet(tolerance) || !regionWindingsUniform(localCurves);
}

bool windingOverlaps(const Curves& localCurves) {
	return WindingOverlapTest().overlaps(localCurves, exactExtent(localCurves));
}

} // namespace slughorn
