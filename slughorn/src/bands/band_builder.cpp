#include "bands/band_builder.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace slughorn {

namespace {

// The coordinate of a curve along one axis (0 = x, 1 = y).
struct AxisView {
	int axis;

	slug_t p1(const Curve& c) const { return axis == 0 ? c.x1 : c.y1; }
	slug_t p2(const Curve& c) const { return axis == 0 ? c.x2 : c.y2; }
	slug_t p3(const Curve& c) const { return axis == 0 ? c.x3 : c.y3; }
	double lo(const CurveExtent& e) const { return axis == 0 ? e.minX : e.minY; }
	double hi(const CurveExtent& e) const { return axis == 0 ? e.maxX : e.maxY; }
};

// A line along the other axis never crosses this axis's rays: y1 == y2 == y3 for horizontal
// bands, x1 == x2 == x3 for vertical ones. Both comparisons always (& rather than &&): whether
// a glyph's next curve is such a line is a coin toss the branch predictor loses.
bool parallelToBands(const Curve& c, AxisView bandAxis) {
	return (int(bandAxis.p1(c) == bandAxis.p2(c)) & int(bandAxis.p2(c) == bandAxis.p3(c))) != 0;
}

// Clears `bands` for reuse (keeping the buffers) and sets its count.
void resetBands(AxisBands& bands, uint32_t n, bool indirect) {
	bands.count = n;
	bands.indirect = indirect;
	bands.slotToBand = {};
	bands.splits.clear();
	bands.lower.clear();
	bands.upper.clear();
}

// Uniform bands: n equal parts of the span, mapped directly.
void uniformBands(uint32_t n, AxisRange span, AxisBands& bands) {
	const double size = span.hi - span.lo;

	resetBands(bands, n, false);
	bands.scale = size > 0 ? cv(double(n) / size) : 0;
	bands.offset = size > 0 ? cv(-span.lo * double(n) / size) : 0;

	// Sized once and written in place (no capacity check per band); each boundary computed
	// once: a band's upper edge is the next one's lower edge.
	bands.lower.resize(n);
	bands.upper.resize(n);
	bands.splits.resize(n - 1);

	double* lower = bands.lower.data();
	double* upper = bands.upper.data();

	lower[0] = uniformBoundary(span, n, 0);

	for(uint32_t j = 0; j < n; j++) {
		upper[j] = uniformBoundary(span, n, j + 1);

		if(j + 1 < n) {
			lower[j + 1] = upper[j];
			bands.splits[j] = cv(double(j + 1) / double(n));
		}
	}
}

// Bands at snapped split slots; direct when the slots happen to cut the span uniformly.
void slotBands(const std::vector<uint32_t>& slots, AxisRange span, AxisBands& bands) {
	const uint32_t n = static_cast<uint32_t>(slots.size()) + 1;
	const uint32_t step = INDIRECTION_SLOT_COUNT / n;
	bool uniform = INDIRECTION_SLOT_COUNT % n == 0;

	for(uint32_t j = 0; uniform && j < slots.size(); j++) uniform = slots[j] == step * (j + 1);

	if(uniform) return uniformBands(n, span, bands);

	const double size = span.hi - span.lo;

	resetBands(bands, n, true);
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
}

// Bands per local unit for estimating which bands a range overlaps: exact for uniform bands,
// a starting point for the search otherwise; 0 (search from the ends) on a degenerate span.
double bandsPerUnit(const AxisBands& bands) {
	const double size = bands.upper.back() - bands.lower.front();
	const double perUnit = size > 0 ? double(bands.count) / size : 0;

	return std::isfinite(perUnit) ? perUnit : 0;
}

slug_t maxControl(const Curve& c, AxisView axis) {
	return std::max({axis.p1(c), axis.p2(c), axis.p3(c)});
}

// A key whose ascending order is descending `reach`, ties by ascending curve index: the float's
// bits made monotonic (negative values flipped), inverted, above the index. -0 sorts as +0, as
// the float comparison has it.
uint64_t listOrderKey(slug_t reach, uint32_t curve) {
	const uint32_t bits = std::bit_cast<uint32_t>(reach == 0 ? 0.0f : reach);
	const uint32_t monotonic = (bits & 0x80000000u) ? ~bits : bits | 0x80000000u;

	return (uint64_t(~monotonic) << 32) | curve;
}

} // namespace

// Explicit splits, an explicit count, or the automatic count.
void BandBuilder::chooseBands(const AxisRequest& request, AxisRange span, const std::vector<AxisRange>& ranges, AxisBands& bands) {
	if(!request.splits.empty()) return slotBands(snapSplits(request.splits), span, bands);

	if(request.count > 0) return uniformBands(request.count, span, bands);

	if(ranges.empty() || span.hi <= span.lo) return uniformBands(1, span, bands);

	uniformBands(autoBandCount(span, ranges), span, bands);
}

// Fills each band's list with the curves whose exact range overlaps it, sorted for the
// shader's early exit (descending max control coordinate along the ray, ties by curve index).
// The curves are sorted once and dealt out to their bands in that order, so every list comes
// out sorted.
void BandBuilder::fillLists(const Curves& curves, const AxisBands& bands, int bandAxis, BandLists& lists) {
	const AxisView along{bandAxis};
	const AxisView ray{1 - bandAxis};
	const auto curveCount = static_cast<uint32_t>(curves.size());

	lists.begin.assign(bands.count + 1, 0);
	lists.reach.resize(curveCount);

	_marginUpper.resize(bands.count);
	_marginLower.resize(bands.count);

	for(uint32_t j = 0; j < bands.count; j++) {
		_marginUpper[j] = bands.upper[j] + BAND_OVERLAP;
		_marginLower[j] = bands.lower[j] - BAND_OVERLAP;
	}

	const MarginEdges edges{bands.count, bands.lower.front(), bandsPerUnit(bands), _marginUpper.data(), _marginLower.data()};
	// Each listed curve adds 1 to its bands' list lengths as a difference (+1 at its first band,
	// -1 past its last), summed up below: no loop of data-dependent length per curve.
	_lengthSteps.assign(bands.count + 1, 0);
	_order.resize(curveCount);

	int32_t* steps = _lengthSteps.data();
	uint64_t* order = _order.data();
	uint32_t listedCurves = 0;
	uint32_t dropped = 0;

	for(uint32_t i = 0; i < curveCount; i++) {
		const auto [first, last] = overlappedBands(edges, along.lo(_extents[i]), along.hi(_extents[i]));
		const uint32_t reached = first <= last ? last - first + 1 : 0;
		const bool parallel = parallelToBands(curves[i], along);
		// Written whether or not the curve is listed; only a listed one moves on.
		const uint32_t inList = reached > 0 && !parallel;

		lists.reach[i] = {first, last};
		dropped += parallel ? reached : 0;
		steps[std::min(first, bands.count)] += int32_t(inList);
		steps[std::min(last + 1, bands.count)] -= int32_t(inList);
		order[listedCurves] = listOrderKey(maxControl(curves[i], ray), i);
		listedCurves += inList;
	}

	_bands.axisParallelDropped += dropped;
	_order.resize(listedCurves);
	std::sort(_order.begin(), _order.end());

	int32_t length = 0;

	for(uint32_t j = 0; j < bands.count; j++) {
		length += steps[j];
		lists.begin[j + 1] = lists.begin[j] + uint32_t(length);
	}

	lists.curves.resize(lists.begin[bands.count]);
	_cursor.assign(lists.begin.begin(), lists.begin.end() - 1);

	// Raw pointers: the stores into the lists would otherwise reload every vector's data.
	uint32_t* listed = lists.curves.data();
	uint32_t* cursor = _cursor.data();
	const std::pair<uint32_t, uint32_t>* reach = lists.reach.data();

	for(const uint64_t key : _order) {
		const auto i = static_cast<uint32_t>(key);

		for(uint32_t j = reach[i].first; j <= reach[i].second; j++) listed[cursor[j]++] = i;
	}
}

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

const ShapeBands& BandBuilder::build(const Curves& localCurves, const AxisRequest& requestX, const AxisRequest& requestY) {
	const AxisView alongX{0};
	const AxisView alongY{1};
	CurveExtent total;

	_extents.clear();
	_rangesX.clear();
	_rangesY.clear();

	for(const Curve& c : localCurves) {
		const CurveExtent e = exactExtent(c);

		if(_extents.empty()) total = e;

		total.minX = std::min(total.minX, e.minX);
		total.minY = std::min(total.minY, e.minY);
		total.maxX = std::max(total.maxX, e.maxX);
		total.maxY = std::max(total.maxY, e.maxY);
		_extents.push_back(e);

		// Only curves that can cross a ray count toward the automatic band choice.
		if(!parallelToBands(c, alongX)) _rangesX.push_back({e.minX, e.maxX});
		if(!parallelToBands(c, alongY)) _rangesY.push_back({e.minY, e.maxY});
	}

	_bands.extent = total;
	chooseBands(requestX, {total.minX, total.maxX}, _rangesX, _bands.x);
	chooseBands(requestY, {total.minY, total.maxY}, _rangesY, _bands.y);
	_bands.axisParallelDropped = 0;
	fillLists(localCurves, _bands.y, 1, _bands.horizontal);
	fillLists(localCurves, _bands.x, 0, _bands.vertical);

	return _bands;
}

} // namespace slughorn
