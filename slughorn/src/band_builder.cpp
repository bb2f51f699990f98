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

// Uniform bands: n equal parts of the span, mapped directly.
AxisBands uniformBands(uint32_t n, Span span) {
	AxisBands bands;
	const double size = span.hi - span.lo;

	bands.count = n;
	bands.indirect = false;
	bands.scale = size > 0 ? cv(double(n) / size) : 0;
	bands.offset = size > 0 ? cv(-span.lo * double(n) / size) : 0;

	for(uint32_t j = 0; j < n; j++) {
		bands.lower.push_back(span.lo + size * double(j) / double(n));
		bands.upper.push_back(span.lo + size * double(j + 1) / double(n));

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

// Mean list length of `bands` over the curves' exact ranges on that axis.
double meanListLength(const AxisBands& bands, const std::vector<Span>& ranges) {
	std::size_t entries = 0;

	for(const Span& r : ranges) {
		const auto [first, last] = overlappedBands(bands, r.lo, r.hi);

		if(first <= last) entries += last - first + 1;
	}

	return double(entries) / double(bands.count);
}

// Bands for one axis: explicit splits, an explicit count, or the count with the lowest
// estimated cost (mean curves per band plus a per-band penalty).
AxisBands chooseBands(const AxisRequest& request, Span span, const std::vector<Span>& ranges) {
	if(!request.splits.empty()) return slotBands(snapSplits(request.splits), span);

	if(request.count > 0) return uniformBands(request.count, span);

	if(ranges.empty() || span.hi <= span.lo) return uniformBands(1, span);

	AxisBands best = uniformBands(1, span);
	double bestCost = meanListLength(best, ranges) + AUTO_BAND_PENALTY;

	for(uint32_t n = 2; n <= MAX_AUTO_BANDS; n++) {
		AxisBands candidate = uniformBands(n, span);
		const double cost = meanListLength(candidate, ranges) + AUTO_BAND_PENALTY * double(n);

		if(cost < bestCost) {
			bestCost = cost;
			best = std::move(candidate);
		}
	}

	return best;
}

slug_t maxControl(const Curve& c, AxisView axis) {
	return std::max({axis.p1(c), axis.p2(c), axis.p3(c)});
}

// Fills each band's list with the curves whose exact range overlaps it, sorted for the
// shader's early exit (descending max control coordinate along the ray).
std::vector<std::vector<uint32_t>> fillLists(const Curves& curves, const std::vector<CurveExtent>& extents,
	const AxisBands& bands, AxisView bandAxis, AxisView rayAxis, uint32_t& dropped) {
	std::vector<std::vector<uint32_t>> lists(bands.count);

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
		std::stable_sort(list.begin(), list.end(), [&](uint32_t a, uint32_t b) {
			return maxControl(curves[a], rayAxis) > maxControl(curves[b], rayAxis);
		});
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
