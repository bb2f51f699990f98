#include "band_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slughorn {

namespace {

// The coordinate of a curve along one axis (0 = x, 1 = y).
struct AxisView {
	int axis;

	slug_t p1(const Curve& c) const { return axis == 0 ? c.x1 : c.y1; }
	slug_t p2(const Curve& c) const { return axis == 0 ? c.x2 : c.y2; }
	slug_t p3(const Curve& c) const { return axis == 0 ? c.x3 : c.y3; }
};

// The range [lo, hi] of the shape's local curves on an axis.
struct Span {
	double lo = 0;
	double hi = 0;
};

// A line along the other axis never crosses this axis's rays: y1 == y2 == y3 for horizontal
// bands, x1 == x2 == x3 for vertical ones.
bool parallelToBands(const Curve& c, AxisView bandAxis) {
	return bandAxis.p1(c) == bandAxis.p2(c) && bandAxis.p2(c) == bandAxis.p3(c);
}

// Boundary k of n equal parts of the span (k = 0 .. n); one expression for every user, so
// the automatic choice counts exactly what the built bands hold.
double uniformBoundary(Span span, uint32_t n, uint32_t k) {
	return span.lo + (span.hi - span.lo) * double(k) / double(n);
}

// Uniform bands: n equal parts of the span, mapped directly.
AxisBands uniformBands(uint32_t n, Span span) {
	AxisBands bands;
	const double size = span.hi - span.lo;

	bands.count = n;
	bands.indirect = false;
	bands.scale = size > 0 ? cv(double(n) / size) : 0;
	bands.offset = size > 0 ? cv(-span.lo * double(n) / size) : 0;
	bands.lower.reserve(n);
	bands.upper.reserve(n);

	for(uint32_t j = 0; j < n; j++) {
		bands.lower.push_back(uniformBoundary(span, n, j));
		bands.upper.push_back(uniformBoundary(span, n, j + 1));

		if(j > 0) bands.splits.push_back(cv(double(j) / double(n)));
	}

	return bands;
}

// Bands at snapped split slots; direct when the slots happen to cut the span uniformly.
AxisBands slotBands(const std::vector<uint32_t>& slots, Span span) {
	const uint32_t n = static_cast<uint32_t>(slots.size()) + 1;
	const uint32_t step = INDIRECTION_SLOT_COUNT / n;
	bool uniform = INDIRECTION_SLOT_COUNT % n == 0;

	for(uint32_t j = 0; uniform && j < slots.size(); j++) uniform = slots[j] == step * (j + 1);

	if(uniform) return uniformBands(n, span);

	AxisBands bands;
	const double size = span.hi - span.lo;

	bands.count = n;
	bands.indirect = true;
	bands.scale = size > 0 ? cv(double(INDIRECTION_SLOT_COUNT) / size) : 0;
	bands.offset = size > 0 ? cv(-span.lo * double(INDIRECTION_SLOT_COUNT) / size) : 0;

	uint32_t band = 0;

	for(uint32_t slot = 0; slot < INDIRECTION_SLOT_COUNT; slot++) {
		if(band < slots.size() && slot == slots[band]) band++;

		bands.slotToBand[slot] = static_cast<uint16_t>(band);
	}

	for(uint32_t j = 0; j < n; j++) {
		const uint32_t first = j == 0 ? 0 : slots[j - 1];
		const uint32_t last = j == n - 1 ? INDIRECTION_SLOT_COUNT : slots[j];

		bands.lower.push_back(span.lo + size * double(first) / double(INDIRECTION_SLOT_COUNT));
		bands.upper.push_back(span.lo + size * double(last) / double(INDIRECTION_SLOT_COUNT));
	}

	for(uint32_t slot : slots) bands.splits.push_back(cv(double(slot) / double(INDIRECTION_SLOT_COUNT)));

	return bands;
}

// The bands (first, last) of `bands` that the range [lo, hi] overlaps, margin included
// (first > last when none). Band ranges are sorted, so two binary searches find them.
std::pair<uint32_t, uint32_t> overlappedBands(const AxisBands& bands, double lo, double hi) {
	const auto firstIt = std::lower_bound(bands.upper.begin(), bands.upper.end(), lo,
		[](double upper, double value) { return upper + BAND_OVERLAP < value; });
	const auto lastIt = std::upper_bound(bands.lower.begin(), bands.lower.end(), hi,
		[](double value, double lower) { return value < lower - BAND_OVERLAP; });
	const auto first = static_cast<uint32_t>(firstIt - bands.upper.begin());
	const auto last = static_cast<uint32_t>(lastIt - bands.lower.begin());

	if(last == 0) return {1, 0};

	return {first, last - 1};
}

// Mean list length (curve references per band) of n uniform bands over the curves' exact
// ranges, without building the bands. Each range's first and last band are estimated from the
// band size and then corrected against the same boundary values that overlappedBands()
// searches in the built bands, so the counts are exactly those the lists will have.
double uniformMeanListLength(uint32_t n, Span span, const std::vector<Span>& ranges) {
	// Band edges with the margin applied, as overlappedBands() compares them.
	std::array<double, MAX_AUTO_BANDS> upper;
	std::array<double, MAX_AUTO_BANDS> lower;

	for(uint32_t j = 0; j < n; j++) {
		upper[j] = uniformBoundary(span, n, j + 1) + BAND_OVERLAP;
		lower[j] = uniformBoundary(span, n, j) - BAND_OVERLAP;
	}

	const double bandsPerUnit = double(n) / (span.hi - span.lo);
	// Truncation of a non-negative estimate, clamped to [0, n] (the corrections below make it exact).
	const auto clampedIndex = [n](double estimate) {
		return estimate >= double(n) ? n : static_cast<uint32_t>(std::max(estimate, 0.0));
	};
	const double firstBias = (BAND_OVERLAP + span.lo) * bandsPerUnit;
	const double endBias = 1 + (BAND_OVERLAP - span.lo) * bandsPerUnit;
	std::size_t entries = 0;

	for(const Span& r : ranges) {
		// first: the lowest band whose upper edge (plus margin) reaches r.lo.
		uint32_t first = clampedIndex(r.lo * bandsPerUnit - firstBias);

		while(first > 0 && !(upper[first - 1] < r.lo)) first--;
		while(first < n && upper[first] < r.lo) first++;

		// end: one past the highest band whose lower edge (minus margin) is at or below r.hi.
		uint32_t end = clampedIndex(r.hi * bandsPerUnit + endBias);

		while(end > 0 && r.hi < lower[end - 1]) end--;
		while(end < n && !(r.hi < lower[end])) end++;

		if(first < end) entries += end - first;
	}

	return double(entries) / double(n);
}

// Bands for one axis: explicit splits, an explicit count, or the count with the lowest
// estimated cost (mean curves per band plus a per-band penalty).
AxisBands chooseBands(const AxisRequest& request, Span span, const std::vector<Span>& ranges) {
	if(!request.splits.empty()) return slotBands(snapSplits(request.splits), span);

	if(request.count > 0) return uniformBands(request.count, span);

	if(ranges.empty() || span.hi <= span.lo) return uniformBands(1, span);

	uint32_t best = 1;
	double bestCost = uniformMeanListLength(1, span, ranges) + AUTO_BAND_PENALTY;

	for(uint32_t n = 2; n <= MAX_AUTO_BANDS; n++) {
		const double cost = uniformMeanListLength(n, span, ranges) + AUTO_BAND_PENALTY * double(n);

		if(cost < bestCost) {
			bestCost = cost;
			best = n;
		}
	}

	return uniformBands(best, span);
}

slug_t maxControl(const Curve& c, AxisView axis) {
	return std::max({axis.p1(c), axis.p2(c), axis.p3(c)});
}

// Fills each band's list with the curves whose exact range overlaps it, sorted for the
// shader's early exit (descending max control coordinate along the ray).
std::vector<std::vector<uint32_t>> fillLists(const Curves& curves, const std::vector<CurveExtent>& extents,
	const AxisBands& bands, AxisView bandAxis, AxisView rayAxis, uint32_t& dropped) {
	std::vector<std::vector<uint32_t>> lists(bands.count);
	// The sort key of each curve, computed once.
	std::vector<slug_t> reach(curves.size());

	for(uint32_t i = 0; i < curves.size(); i++) reach[i] = maxControl(curves[i], rayAxis);

	for(uint32_t i = 0; i < curves.size(); i++) {
		const double lo = bandAxis.axis == 0 ? extents[i].minX : extents[i].minY;
		const double hi = bandAxis.axis == 0 ? extents[i].maxX : extents[i].maxY;
		const auto [first, last] = overlappedBands(bands, lo, hi);

		if(first > last) continue;

		if(parallelToBands(curves[i], bandAxis)) {
			dropped += last - first + 1;
			continue;
		}

		for(uint32_t j = first; j <= last; j++) lists[j].push_back(i);
	}

	for(auto& list : lists) {
		std::stable_sort(list.begin(), list.end(), [&](uint32_t a, uint32_t b) { return reach[a] > reach[b]; });
	}

	return lists;
}

} // namespace

std::vector<uint32_t> snapSplits(const std::vector<slug_t>& splits) {
	std::vector<uint32_t> slots;

	for(slug_t s : splits) {
		const long slot = std::lround(double(s) * double(INDIRECTION_SLOT_COUNT));

		if(slot > 0 && slot < long(INDIRECTION_SLOT_COUNT)) slots.push_back(static_cast<uint32_t>(slot));
	}

	std::sort(slots.begin(), slots.end());
	slots.erase(std::unique(slots.begin(), slots.end()), slots.end());

	return slots;
}

ShapeBands buildBands(const Curves& localCurves, const AxisRequest& requestX, const AxisRequest& requestY) {
	std::vector<CurveExtent> extents;
	std::vector<Span> rangesX;
	std::vector<Span> rangesY;
	const AxisView alongX{0};
	const AxisView alongY{1};

	for(const Curve& c : localCurves) {
		const CurveExtent e = exactExtent(c);

		extents.push_back(e);

		// Only curves that can cross a ray count toward the automatic band choice.
		if(!parallelToBands(c, alongX)) rangesX.push_back({e.minX, e.maxX});
		if(!parallelToBands(c, alongY)) rangesY.push_back({e.minY, e.maxY});
	}

	const CurveExtent total = exactExtent(localCurves);
	ShapeBands result;

	result.x = chooseBands(requestX, {total.minX, total.maxX}, rangesX);
	result.y = chooseBands(requestY, {total.minY, total.maxY}, rangesY);
	result.horizontal = fillLists(localCurves, extents, result.y, alongY, alongX, result.axisParallelDropped);
	result.vertical = fillLists(localCurves, extents, result.x, alongX, alongY, result.axisParallelDropped);

	return result;
}

} // namespace slughorn
