// Band placement policies: the normalized split lists a SplitStrategy returns.

#include <algorithm>
#include <cmath>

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

} // namespace

std::pair<std::vector<slug_t>, std::vector<slug_t>> Atlas::computeUniformSplits(
	const Curves&, uint32_t numBandsX, uint32_t numBandsY) {
	return {evenSplits(numBandsX), evenSplits(numBandsY)};
}

std::pair<std::vector<slug_t>, std::vector<slug_t>> Atlas::computeAdaptiveSplits(
	const Curves& curves, uint32_t numBandsX, uint32_t numBandsY) {
	return {valleySplits(curves, numBandsX, true), valleySplits(curves, numBandsY, false)};
}

} // namespace slughorn
