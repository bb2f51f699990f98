// Band placement policies: the normalized split lists a SplitStrategy returns.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "bands/band_builder.hpp"
#include "slughorn/atlas.hpp"

namespace slughorn {

namespace {

using Splits = std::vector<slug_t>;

Splits evenSplits(uint32_t n) {
	Splits splits;

	for(uint32_t j = 1; j < n; j++) splits.push_back(cv(double(j) / double(n)));

	return splits;
}

// The n - 1 slot boundaries crossed by the fewest curve extents (ties go to the boundary
// nearest its uniform position), as normalized splits.
Splits valleySplits(const Curves& curves, uint32_t n, bool alongX) {
	const uint32_t slots = Atlas::INDIRECTION_SIZE;

	if(n <= 1 || curves.empty()) return {};

	const CurveExtent total = exactExtent(curves);
	const double lo = alongX ? total.minX : total.minY;
	const double size = (alongX ? total.maxX : total.maxY) - lo;

	if(!(size > 0)) return {};

	// crossings[k] = curves whose extent strictly contains boundary k / slots.
	std::vector<uint32_t> crossings(slots, 0);

	for(const Curve& c : curves) {
		const CurveExtent e = exactExtent(c);
		const double a = ((alongX ? e.minX : e.minY) - lo) / size;
		const double b = ((alongX ? e.maxX : e.maxY) - lo) / size;

		for(uint32_t k = 1; k < slots; k++) {
			const double at = double(k) / double(slots);

			if(a < at && at < b) crossings[k]++;
		}
	}

	std::vector<uint32_t> boundaries;

	for(uint32_t k = 1; k < slots; k++) boundaries.push_back(k);

	const auto uniformDistance = [&](uint32_t k) {
		const double position = double(k) * double(n) / double(slots);

		return std::fabs(position - std::round(position));
	};

	std::stable_sort(boundaries.begin(), boundaries.end(), [&](uint32_t a, uint32_t b) {
		if(crossings[a] != crossings[b]) return crossings[a] < crossings[b];

		return uniformDistance(a) < uniformDistance(b);
	});

	boundaries.resize(std::min<std::size_t>(boundaries.size(), n - 1));
	std::sort(boundaries.begin(), boundaries.end());

	Splits splits;

	for(uint32_t k : boundaries) splits.push_back(cv(double(k) / double(slots)));

	return splits;
}

// Least expected curves per fragment on one axis. A fragment in a band evaluates the band's
// curves that reach past it along the ray (the lists are sorted for that early exit), so over
// fragments spread evenly across the shape's box a band of slots [i, j) costs
//   (j - i) / slots * sum over its curves of the fraction of the box each one reaches,
// where a curve is in the band when its exact extent meets the band plus the builder's overlap,
// and lines parallel to the bands are left out, as the band builder does. The expected work of
// a fragment is the sum of both rays' costs, and each ray's depends on one axis's splits only,
// so minimizing each axis exactly (dynamic programming over the slot boundaries) minimizes the
// sum. Bands that would not lower the cost are not used.
Splits costSplits(const Curves& curves, uint32_t n, bool alongX) {
	constexpr uint32_t slots = Atlas::INDIRECTION_SIZE;

	n = std::min(n, slots);

	if(n <= 1 || curves.empty()) return {};

	const CurveExtent total = exactExtent(curves);
	const double lo = alongX ? total.minX : total.minY;
	const double size = (alongX ? total.maxX : total.maxY) - lo;
	const double rayLo = alongX ? total.minY : total.minX;
	const double raySize = (alongX ? total.maxY : total.maxX) - rayLo;

	if(!(size > 0)) return {};

	// The overlap is in local units (the box's largest side is 1); here in fractions of this axis.
	const double margin = BAND_OVERLAP * std::max(size, raySize) / size;

	// reach[i][j]: summed reach of the curves in the band of slots [i, j).
	std::array<std::array<double, slots + 1>, slots + 1> reach{};

	for(const Curve& c : curves) {
		const auto along = [&](slug_t x, slug_t y) { return alongX ? x : y; };
		const auto across = [&](slug_t x, slug_t y) { return alongX ? y : x; };

		if(along(c.x1, c.y1) == along(c.x2, c.y2) && along(c.x2, c.y2) == along(c.x3, c.y3)) continue;

		const CurveExtent e = exactExtent(c);
		const double a = ((alongX ? e.minX : e.minY) - lo) / size;
		const double b = ((alongX ? e.maxX : e.maxY) - lo) / size;
		const double farthest = std::max({across(c.x1, c.y1), across(c.x2, c.y2), across(c.x3, c.y3)});
		const double fraction = raySize > 0 ? std::clamp((farthest - rayLo) / raySize, 0.0, 1.0) : 1.0;

		for(uint32_t i = 0; i < slots; i++) {
			if(b < double(i) / slots - margin) break;

			for(uint32_t j = i + 1; j <= slots; j++) {
				if(!(double(j) / slots + margin < a)) reach[i][j] += fraction;
			}
		}
	}

	const auto bandCost = [&](uint32_t i, uint32_t j) { return double(j - i) / slots * reach[i][j]; };
	constexpr double none = std::numeric_limits<double>::infinity();
	// best[k][j]: least cost of k bands covering slots [0, j); from[k][j]: where the last begins.
	std::vector<std::array<double, slots + 1>> best(n + 1);
	std::vector<std::array<uint32_t, slots + 1>> from(n + 1);

	for(auto& row : best) row.fill(none);

	for(uint32_t j = 1; j <= slots; j++) best[1][j] = bandCost(0, j);

	for(uint32_t k = 2; k <= n; k++) {
		for(uint32_t j = k; j <= slots; j++) {
			for(uint32_t i = k - 1; i < j; i++) {
				const double cost = best[k - 1][i] + bandCost(i, j);

				if(cost < best[k][j]) {
					best[k][j] = cost;
					from[k][j] = i;
				}
			}
		}
	}

	// The fewest bands within rounding of the least cost.
	uint32_t bands = 1;

	for(uint32_t k = 1; k <= n; k++) {
		if(best[k][slots] < best[bands][slots] * (1 - 1e-9)) bands = k;
	}

	Splits splits(bands - 1);

	for(uint32_t k = bands, j = slots; k > 1; j = from[k][j], k--) splits[k - 2] = cv(double(from[k][j]) / slots);

	return splits;
}

} // namespace

std::pair<std::vector<slug_t>, std::vector<slug_t>> Atlas::computeUniformSplits(
	const Curves&, uint32_t numBandsX, uint32_t numBandsY) {
	return {evenSplits(numBandsX), evenSplits(numBandsY)};
}

std::pair<std::vector<slug_t>, std::vector<slug_t>> Atlas::computeAdaptiveSplits(
	const Curves& curves, uint32_t numBandsX, uint32_t numBandsY) {
	return {valleySplits(curves, numBandsX, true), valleySplits(curves, numBandsY, false)};
}

std::pair<std::vector<slug_t>, std::vector<slug_t>> Atlas::computeCostSplits(
	const Curves& curves, uint32_t numBandsX, uint32_t numBandsY) {
	return {costSplits(curves, numBandsX, true), costSplits(curves, numBandsY, false)};
}

} // namespace slughorn
