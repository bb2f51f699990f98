#include "slughorn/exact_coverage.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <utility>

#include "core/quadratic_geometry.hpp"

namespace slughorn::exact {

using namespace geometry;

namespace {

// A piece of curve that needs more chords than this is halved first, so that a curve far larger
// than the frame is only flattened where it can reach the frame.
constexpr double MAX_CHORDS_PER_PIECE = 65536.0;

// Depth limit of that halving; a piece this deep is flattened with at most MAX_CHORDS_PER_PIECE.
constexpr int MAX_FLATTEN_DEPTH = 48;

using geometry::Box;
using geometry::Point;
using geometry::Quadratic;

// The curve in pixel space (x right, y down, origin at the frame's top-left corner). The frame
// origin is subtracted before scaling, so a frame far from the em origin loses nothing.
Quadratic toPixels(const Curve& c, const GridFrame& frame) {
	const auto map = [&](slug_t x, slug_t y) {
		return Point{(static_cast<double>(x) - frame.left) * frame.pixelsPerEm,
			(frame.top - static_cast<double>(y)) * frame.pixelsPerEm};
	};

	return {map(c.x1, c.y1), map(c.x2, c.y2), map(c.x3, c.y3)};
}

// The curves that can bound area: finite, and not all three points the same.
Curves boundingCurves(const Curves& curves) {
	Curves kept;

	for(const Curve& c : curves) {
		const bool isPoint = c.x1 == c.x2 && c.x2 == c.x3 && c.y1 == c.y2 && c.y2 == c.y3;

		if(isFinite(c) && !isPoint) kept.push_back(c);
	}

	return kept;
}

// ---------------------------------------------------------------------------------------------
// Analytic crossings of horizontal lines with quadratics (winding numbers and scanlines).

// A y-monotone part [t0, t1] of a quadratic; y0 and y1 are its end heights, computed once so that
// neighbouring parts agree exactly.
struct MonotonePart {
	Quadratic curve;
	double t0 = 0;
	double t1 = 1;
	double y0 = 0;
	double y1 = 0;
};

// Splits a quadratic at its interior y extremum into at most two y-monotone parts; returns how
// many it wrote.
int monotoneParts(const Quadratic& q, MonotonePart (&parts)[2]) {
	const double a = q.p0.y - 2.0 * q.p1.y + q.p2.y;
	const double b = q.p0.y - q.p1.y;

	if(a != 0.0) {
		const double t = b / a;

		if(t > 0.0 && t < 1.0) {
			const double y = evaluate(q, t).y;

			parts[0] = {q, 0.0, t, q.p0.y, y};
			parts[1] = {q, t, 1.0, y, q.p2.y};

			return 2;
		}
	}

	parts[0] = {q, 0.0, 1.0, q.p0.y, q.p2.y};

	return 1;
}

// The parameter in [t0, t1] where a monotone part reaches height y (between its end heights):
// a t^2 - 2 b t + c = 0 solved in the stable form (no cancellation, and a = 0 needs no special
// case), keeping the root that lies in the part.
double solveHeight(const MonotonePart& part, double y) {
	const Quadratic& q = part.curve;
	const double a = q.p0.y - 2.0 * q.p1.y + q.p2.y;
	const double b = q.p0.y - q.p1.y;
	const double c = q.p0.y - y;
	const double k = b + std::copysign(std::sqrt(std::max(0.0, b * b - a * c)), b);

	double best = part.t0;
	double bestDistance = std::numeric_limits<double>::infinity();

	const auto consider = [&](double t) {
		if(!std::isfinite(t)) return;

		const double distance = std::max({part.t0 - t, t - part.t1, 0.0});

		if(distance < bestDistance) {
			best = t;
			bestDistance = distance;
		}
	};

	// k = 0 only when y is the height at t = 0 of a part that starts at an extremum.
	if(k != 0.0) {
		consider(c / k);
		consider(k / a);
	}

	return std::clamp(best, part.t0, part.t1);
}

// Where a monotone part crosses the horizontal line at height y: returns +1 (rising) or -1
// (falling) and sets x, or 0 when it does not cross. Half-open in y (lower end in, upper end
// out), so a line through a vertex counts each passage of the contour exactly once.
int crossing(const MonotonePart& part, double y, double& x) {
	int direction = 0;

	if(part.y0 <= y && y < part.y1) direction = 1;
	else if(part.y1 <= y && y < part.y0) direction = -1;
	else return 0;

	x = evaluate(part.curve, solveHeight(part, y)).x;

	return direction;
}

// The winding contribution of one quadratic at (x, y): its signed crossings of the ray towards +x.
int windingContribution(const Quadratic& q, double x, double y) {
	MonotonePart parts[2];
	const int count = monotoneParts(q, parts);
	int winding = 0;

	for(int i = 0; i < count; i++) {
		double crossX = 0;
		const int direction = crossing(parts[i], y, crossX);

		if(direction != 0 && crossX > x) winding += direction;
	}

	return winding;
}

// Whether a region of winding number w is filled under `rule`.
bool isFilled(long w, FillRule rule) { return rule == FillRule::NonZero ? w != 0 : w % 2 != 0; }

// ---------------------------------------------------------------------------------------------
// Signed-area accumulation of a polyline (pixel space).

// The classic coverage/area scan converter in double: each line deposits, per cell it crosses,
// deltas whose running sum along the row is the integral of the winding number over each pixel.
// Also marks the pixels an edge passes through.
class AreaAccumulator {
public:
	AreaAccumulator(uint32_t width, uint32_t height):
		width_(width),
		height_(height),
		cells_(static_cast<std::size_t>(height) * (width_ + 1), 0.0),
		touched_(static_cast<std::size_t>(height) * width_, 0) {}

	double width() const { return static_cast<double>(width_); }
	double height() const { return static_cast<double>(height_); }

	// Adds the directed line a -> b. Parts above or below the frame add nothing, parts right of it
	// nothing, parts left of it their height change at x = 0 (the winding they carry rightwards).
	void addLine(Point a, Point b) {
		if(a.y == b.y) {
			markHorizontal(a.y, std::min(a.x, b.x), std::max(a.x, b.x));
			return;
		}

		const bool descending = a.y < b.y;
		const Point upper = descending ? a : b;
		const Point lower = descending ? b : a;

		if(lower.y <= 0.0 || upper.y >= height()) return;

		const double dxdy = (lower.x - upper.x) / (lower.y - upper.y);
		const auto pointAtY = [&](double y) { return Point{upper.x + (y - upper.y) * dxdy, y}; };

		Point start = upper.y < 0.0 ? pointAtY(0.0) : upper;
		const Point end = lower.y > height() ? pointAtY(height()) : lower;
		auto row = static_cast<std::size_t>(std::floor(start.y));

		while(true) {
			const double nextY = std::min(static_cast<double>(row + 1), end.y);
			const Point next = nextY == end.y ? end : pointAtY(nextY);

			if(descending) addRowPiece(row, start, next);
			else addRowPiece(row, next, start);

			if(nextY == end.y) break;

			start = next;
			row++;
		}
	}

	// The integral of the winding number over each pixel, row-major.
	std::vector<double> integrals() const {
		std::vector<double> values(static_cast<std::size_t>(height_) * width_);

		for(std::size_t row = 0; row < height_; row++) {
			double sum = 0;

			for(std::size_t col = 0; col < width_; col++) {
				sum += cells_[row * (width_ + 1) + col];
				values[row * width_ + col] = sum;
			}
		}

		return values;
	}

	// Nonzero for each pixel (row-major) that an edge passes through.
	const std::vector<uint8_t>& touched() const { return touched_; }

private:
	// Adds the directed line a -> b lying within pixel row `row`, clipped to the frame in x.
	void addRowPiece(std::size_t row, Point a, Point b) {
		const double sign = a.x <= b.x ? 1.0 : -1.0;
		const Point left = a.x <= b.x ? a : b;
		const Point right = a.x <= b.x ? b : a;
		double* cells = &cells_[row * (width_ + 1)];

		if(right.x <= 0.0) {
			cells[0] += b.y - a.y;
			return;
		}

		if(left.x >= width()) return;

		if(left.x == right.x) {
			deposit(row, static_cast<std::size_t>(std::floor(left.x)), left.x, left.x, b.y - a.y);
			return;
		}

		const double dydx = (right.y - left.y) / (right.x - left.x);
		const auto pointAtX = [&](double x) { return Point{x, left.y + (x - left.x) * dydx}; };

		Point start = left;

		if(left.x < 0.0) {
			start = pointAtX(0.0);
			cells[0] += sign * (start.y - left.y);
		}

		const Point end = right.x > width() ? pointAtX(width()) : right;
		auto col = static_cast<std::size_t>(std::floor(start.x));

		while(true) {
			const double nextX = std::min(static_cast<double>(col + 1), end.x);
			const Point next = nextX == end.x ? end : pointAtX(nextX);

			deposit(row, col, start.x, next.x, sign * (next.y - start.y));

			if(nextX == end.x) break;

			start = next;
			col++;
		}
	}

	// A piece from x0 to x1 inside cell (row, col) with height change dy: the area right of it in
	// the cell goes to the cell, the rest of dy to the next one, so every pixel further right
	// gets the whole dy.
	void deposit(std::size_t row, std::size_t col, double x0, double x1, double dy) {
		const double inside = (x0 + x1) * 0.5 - static_cast<double>(col);
		double* cell = &cells_[row * (width_ + 1) + col];

		cell[0] += dy * (1.0 - inside);
		cell[1] += dy * inside;
		touched_[row * width_ + col] = 1;
	}

	// Marks the pixels a horizontal edge at height y passes through (it adds no area).
	void markHorizontal(double y, double x0, double x1) {
		if(y < 0.0 || y >= height() || x1 < 0.0 || x0 >= width()) return;

		const auto row = static_cast<std::size_t>(std::floor(y));
		const auto first = static_cast<std::size_t>(std::floor(std::max(x0, 0.0)));
		const auto last = std::min(static_cast<std::size_t>(std::floor(std::min(x1, width()))), width_ - 1);

		for(std::size_t col = first; col <= last; col++) touched_[row * width_ + col] = 1;
	}

	std::size_t width_;
	std::size_t height_;
	std::vector<double> cells_;   // height x (width + 1) deltas
	std::vector<uint8_t> touched_; // height x width
};

// Adds one quadratic (pixel space) as chords within `flatness` of it. Parts that cannot reach the
// frame are culled; a part entirely left of it only carries its height change, so its chord
// stands in for it.
void addQuadratic(AreaAccumulator& accumulator, const Quadratic& q, double flatness, int depth) {
	const Box box = controlBox(q);

	if(box.minX >= accumulator.width() || box.minY >= accumulator.height() || box.maxY <= 0.0) return;

	if(box.maxX <= 0.0) {
		accumulator.addLine(q.p0, q.p2);
		return;
	}

	// Chord error of n uniform chords is |p0 - 2 p1 + p2| / (4 n^2).
	const double chords = std::ceil(std::sqrt(length(secondDifference(q)) / (4.0 * flatness)));

	if(chords > MAX_CHORDS_PER_PIECE && depth < MAX_FLATTEN_DEPTH) {
		const auto [first, second] = splitHalf(q);

		addQuadratic(accumulator, first, flatness, depth + 1);
		addQuadratic(accumulator, second, flatness, depth + 1);

		return;
	}

	const auto count = static_cast<uint32_t>(std::clamp(chords, 1.0, MAX_CHORDS_PER_PIECE));
	Point previous = q.p0;

	for(uint32_t i = 1; i < count; i++) {
		const Point next = evaluate(q, static_cast<double>(i) / static_cast<double>(count));

		accumulator.addLine(previous, next);
		previous = next;
	}

	accumulator.addLine(previous, q.p2);
}

} // namespace

// The build's overlap test (core/winding_overlaps) answers exactly this question.
bool hasSimpleWinding(const Curves& curves) {
	return !windingOverlaps(curves);
}

namespace {

// ---------------------------------------------------------------------------------------------
// Supersampled edge pixels of shapes whose contours meet.

// Adds the span [x0, x1) (pixel units, clipped to [0, width)) with weight w to a row: partial
// pixels into `partial`, whole pixels as +w/-w run marks into `runs` (width + 1 entries).
void addSpan(double x0, double x1, double w, std::vector<double>& partial, std::vector<double>& runs) {
	const double width = static_cast<double>(partial.size());

	x0 = std::max(x0, 0.0);
	x1 = std::min(x1, width);

	if(x1 <= x0) return;

	const auto first = static_cast<std::size_t>(std::floor(x0));
	const auto last = static_cast<std::size_t>(std::floor(x1));

	if(first == last) {
		partial[first] += w * (x1 - x0);
		return;
	}

	partial[first] += w * (static_cast<double>(first + 1) - x0);
	runs[first + 1] += w;
	runs[last] -= w;

	if(last < partial.size()) partial[last] += w * (x1 - static_cast<double>(last));
}

// Crosses the scanline at height y with the parts, and adds the filled spans under `rule`, with
// weight w, to the row's accumulators.
void measureScanline(std::span<const MonotonePart* const> parts, double y, double w, FillRule rule,
	std::vector<std::pair<double, int>>& crossings, std::vector<double>& partial, std::vector<double>& runs) {
	crossings.clear();

	for(const MonotonePart* part : parts) {
		double x = 0;

		if(const int direction = crossing(*part, y, x); direction != 0) crossings.emplace_back(x, direction);
	}

	std::sort(crossings.begin(), crossings.end());

	// Winding towards +x: left of every crossing it is the sum of all of them.
	long winding = 0;

	for(const auto& entry : crossings) winding += entry.second;

	bool inside = isFilled(winding, rule);
	double spanStart = -std::numeric_limits<double>::infinity();

	for(const auto& [x, direction] : crossings) {
		winding -= direction;

		const bool nowInside = isFilled(winding, rule);

		if(nowInside == inside) continue;
		if(inside) addSpan(spanStart, x, w, partial, runs);
		else spanStart = x;

		inside = nowInside;
	}

	if(inside) addSpan(spanStart, std::numeric_limits<double>::infinity(), w, partial, runs);
}

// Coverage of the pixels that edges pass through. Each pixel row is cut at the heights where a
// y-monotone part starts or ends (vertices, y extrema, horizontal edges), so the covered length
// of every pixel is continuous within each slice; each slice gets midpoint scanlines in
// proportion to its height (`samples` per pixel in all, at least one per slice), crossed
// analytically with every curve and measured exactly in x.
void coverEdgePixels(std::span<const Quadratic> curves, uint32_t width, uint32_t height, FillRule rule,
	uint32_t samples, const std::vector<uint8_t>& touched, std::vector<double>& result) {
	std::vector<MonotonePart> parts;

	for(const Quadratic& q : curves) {
		MonotonePart split[2];
		const int count = monotoneParts(q, split);

		parts.insert(parts.end(), split, split + count);
	}

	std::vector<const MonotonePart*> active;
	std::vector<double> cuts;
	std::vector<std::pair<double, int>> crossings;
	std::vector<double> partial(width);
	std::vector<double> runs(static_cast<std::size_t>(width) + 1);

	for(std::size_t row = 0; row < height; row++) {
		const auto rowTouched = touched.begin() + static_cast<std::ptrdiff_t>(row * width);

		if(std::find(rowTouched, rowTouched + width, uint8_t{1}) == rowTouched + width) continue;

		const double top = static_cast<double>(row);
		const double bottom = top + 1.0;

		active.clear();
		cuts.assign({top, bottom});

		for(const MonotonePart& part : parts) {
			if(std::min(part.y0, part.y1) > bottom || std::max(part.y0, part.y1) < top) continue;

			active.push_back(&part);

			for(const double y : {part.y0, part.y1})
				if(y > top && y < bottom) cuts.push_back(y);
		}

		std::sort(cuts.begin(), cuts.end());
		cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
		std::fill(partial.begin(), partial.end(), 0.0);
		std::fill(runs.begin(), runs.end(), 0.0);

		for(std::size_t i = 0; i + 1 < cuts.size(); i++) {
			const double sliceHeight = cuts[i + 1] - cuts[i];
			const double count = std::max(1.0, std::ceil(sliceHeight * static_cast<double>(samples)));
			const double step = sliceHeight / count;

			for(double k = 0; k < count; k++)
				measureScanline(active, cuts[i] + (k + 0.5) * step, step, rule, crossings, partial, runs);
		}

		double run = 0;

		for(std::size_t col = 0; col < width; col++) {
			run += runs[col];

			const std::size_t index = row * width + col;

			if(touched[index] != 0) result[index] = std::clamp(partial[col] + run, 0.0, 1.0);
		}
	}
}

} // namespace

std::vector<double> coverage(const Curves& curves, const GridFrame& frame, FillRule rule, const CoverageOptions& options) {
	if(!(frame.pixelsPerEm > 0.0) || !std::isfinite(frame.pixelsPerEm))
		throw std::invalid_argument("exact::coverage: pixelsPerEm must be positive and finite");

	if(!(options.flatness > 0.0) || !std::isfinite(options.flatness))
		throw std::invalid_argument("exact::coverage: flatness must be positive and finite");

	if(options.supersample == 0) throw std::invalid_argument("exact::coverage: supersample must be at least 1");

	std::vector<double> result(static_cast<std::size_t>(frame.width) * frame.height, 0.0);
	const Curves bounding = boundingCurves(curves);

	if(result.empty() || bounding.empty()) return result;

	std::vector<Quadratic> pixelCurves;
	AreaAccumulator accumulator(frame.width, frame.height);

	pixelCurves.reserve(bounding.size());

	for(const Curve& c : bounding) {
		pixelCurves.push_back(toPixels(c, frame));
		addQuadratic(accumulator, pixelCurves.back(), options.flatness, 0);
	}

	const std::vector<double> integrals = accumulator.integrals();

	// |accumulated area| is then the exact coverage.
	if(hasSimpleWinding(bounding)) {
		for(std::size_t i = 0; i < result.size(); i++) result[i] = std::min(1.0, std::abs(integrals[i]));

		return result;
	}

	// Pixels no edge passes through hold one winding number, exactly an integer up to rounding.
	for(std::size_t i = 0; i < result.size(); i++) result[i] = isFilled(std::lround(integrals[i]), rule) ? 1.0 : 0.0;

	coverEdgePixels(pixelCurves, frame.width, frame.height, rule, options.supersample, accumulator.touched(), result);

	return result;
}

int windingNumber(const Curves& curves, double x, double y) {
	int winding = 0;

	for(const Curve& c : curves)
		if(isFinite(c)) winding += windingContribution(toEm(c), x, y);

	return winding;
}

void appendCrossings(const Curve& curve, double y, std::vector<Crossing>& out) {
	if(!isFinite(curve)) return;

	MonotonePart parts[2];
	const int count = monotoneParts(toEm(curve), parts);

	for(int i = 0; i < count; i++) {
		Crossing c;

		c.direction = crossing(parts[i], y, c.x);

		if(c.direction != 0) out.push_back(c);
	}
}

double signedArea(const Curves& curves) {
	const Curves bounding = boundingCurves(curves);

	if(bounding.empty()) return 0.0;

	// Relative to a point of the shape, so a shape far from the origin keeps its digits; for closed
	// contours the choice of point does not change the result.
	const Point origin = toEm(bounding.front()).p0;
	double sum = 0;

	for(const Curve& c : bounding) sum += areaTerm(toEm(c), origin);

	return sum / 6.0;
}

} // namespace slughorn::exact
