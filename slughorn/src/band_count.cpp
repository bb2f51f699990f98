#include "band_count.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace slughorn {

namespace {

// Most candidates are counted from estimates: with u = (lo - BAND_OVERLAP - span.lo) / size, a
// range's first band among n is floor(n u) and one past its last is floor(n v) + 1 with
// v = (hi + BAND_OVERLAP - span.lo) / size (both clamped to [0, n]), except where n u or n v is
// so close to an integer that the rounding of the boundary values decides. Such a candidate is
// counted again against the exact boundaries.

// Scaled ends closer than this to an integer make a candidate uncertain.
constexpr double ESTIMATE_GUARD = 1e-6;

// Estimates are used only on spans at least this long whose coordinates are at most
// ESTIMATE_MAX_COORD in magnitude (local units lie in [0, 1]): there the boundaries and the
// estimates are off by a few ulps of ESTIMATE_MAX_COORD times n / size <= 32768, below 1e-10,
// far inside ESTIMATE_GUARD.
constexpr double ESTIMATE_MIN_SPAN = 1.0 / 1024;
constexpr double ESTIMATE_MAX_COORD = 4;

// A range's ends in units of the span (see above).
struct ScaledRange {
	double u = 0;
	double v = 0;
};

bool nearInteger(double fraction) {
	return fraction < ESTIMATE_GUARD || fraction > 1 - ESTIMATE_GUARD;
}

// Curve references of n uniform bands, counted against the boundary values that
// overlappedBands() searches in the built bands. Each range's first and last band are
// estimated from the band size and then corrected against those values.
std::size_t exactEntries(uint32_t n, AxisRange span, const std::vector<AxisRange>& ranges) {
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

	for(const AxisRange& r : ranges) {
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

	return entries;
}

// Estimated curve references of n uniform bands; `certain` is false when a scaled end lies
// within ESTIMATE_GUARD of an integer where the count can change.
std::size_t estimatedEntries(uint32_t n, const std::vector<ScaledRange>& scaled, bool& certain) {
	const double bands = double(n);
	std::size_t entries = 0;
	bool uncertain = false;

	for(const ScaledRange& r : scaled) {
		// The first band is 0 for any n u below 1, whatever the rounding: 0.5 stands for all of them.
		const double a = std::max(r.u * bands, 0.5);
		const double b = r.v * bands; // > 0: hi + BAND_OVERLAP lies above span.lo
		const auto first = static_cast<uint32_t>(a);
		const auto last = static_cast<uint32_t>(b);

		uncertain |= nearInteger(a - double(first)) | nearInteger(b - double(last));
		entries += std::min(last + 1, n) - std::min(first, n);
	}

	certain = !uncertain;

	return entries;
}

} // namespace

uint32_t autoBandCount(AxisRange span, const std::vector<AxisRange>& ranges) {
	const double size = span.hi - span.lo;
	const bool estimable = size >= ESTIMATE_MIN_SPAN && std::fabs(span.lo) <= ESTIMATE_MAX_COORD &&
		std::fabs(span.hi) <= ESTIMATE_MAX_COORD;
	std::vector<ScaledRange> scaled;
	// Mean list length can never drop below the ranges' summed fraction of the span (less the
	// guard): once the penalty alone lifts a candidate above the best cost, no larger n can win.
	double meanFloor = 0;

	if(estimable) {
		scaled.reserve(ranges.size());

		for(const AxisRange& r : ranges) {
			const ScaledRange s{(r.lo - BAND_OVERLAP - span.lo) / size, (r.hi + BAND_OVERLAP - span.lo) / size};

			scaled.push_back(s);
			meanFloor += std::min(s.v, 1.0) - std::max(s.u, 0.0) - ESTIMATE_GUARD;
		}
	}

	const auto entries = [&](uint32_t n) {
		bool certain = false;
		const std::size_t estimate = estimable ? estimatedEntries(n, scaled, certain) : 0;

		return certain ? estimate : exactEntries(n, span, ranges);
	};

	uint32_t best = 1;
	double bestCost = double(entries(1)) + AUTO_BAND_PENALTY;

	for(uint32_t n = 2; n <= MAX_AUTO_BANDS; n++) {
		if(estimable && meanFloor + AUTO_BAND_PENALTY * double(n) > bestCost) break;

		const double cost = double(entries(n)) / double(n) + AUTO_BAND_PENALTY * double(n);

		if(cost < bestCost) {
			bestCost = cost;
			best = n;
		}
	}

	return best;
}

} // namespace slughorn
