#pragma once

// The automatic band count of one axis (FORMAT.md "Band counts"): the n in 1..MAX_AUTO_BANDS
// minimizing (mean list length + AUTO_BAND_PENALTY * n) over n uniform bands; and the search for
// the bands a curve's range overlaps, which counts those lengths and fills the built lists.

#include <cstdint>
#include <utility>
#include <vector>

namespace slughorn {

// A closed range [lo, hi] on one axis, in local units.
struct AxisRange {
	double lo = 0;
	double hi = 0;
};

// Overlap added to each side of a band, in local units (the shape's largest side is 1):
// covers the rounding of the band index computation and curves ending on a boundary.
inline constexpr double BAND_OVERLAP = 1.0 / 1024.0;

// Most bands per axis the automatic choice uses.
inline constexpr uint32_t MAX_AUTO_BANDS = 32;

// Curve evaluations per pixel one more band must save to be worth its memory (automatic choice).
// Against 0.1 it takes about 2x the bands, 37% more .slugb bytes for the DejaVu charmap, and 6-11%
// fewer instructions per llvmpipe frame (text at 10-20 px/em, a glyph filling the view).
inline constexpr double AUTO_BAND_PENALTY = 0.02;

// Boundary k of n equal parts of the span (k = 0 .. n); one expression for every user, so
// the automatic choice counts exactly what the built bands hold.
inline double uniformBoundary(AxisRange span, uint32_t n, uint32_t k) {
	return span.lo + (span.hi - span.lo) * double(k) / double(n);
}

// A band search's starting index, the truncation of `estimate` clamped to [0, n]; NaN (0 * inf on
// an axis of zero extent) gives 0. The searches that follow correct it by exact comparisons.
inline uint32_t clampedBandIndex(double estimate, uint32_t n) {
	return estimate >= double(n) ? n : (estimate > 0.0 ? static_cast<uint32_t>(estimate) : 0u);
}

// One axis's band edges with the overlap margin applied (upper + BAND_OVERLAP, lower -
// BAND_OVERLAP), as the band search compares them: `count` bands from `origin` (the first
// band's lower edge), `perUnit` bands per local unit for the search's first guess (exact for
// uniform bands, a starting point otherwise; 0 searches from the ends).
struct MarginEdges {
	uint32_t count = 0;
	double origin = 0;
	double perUnit = 0;
	const double* upper = nullptr;
	const double* lower = nullptr;
};

// The bands (first, last) that the closed range [lo, hi] overlaps, margin included (first > last
// when none): guessed from the band size, then moved to the exact boundary comparisons (the
// band ranges are sorted). The builder's lists and the automatic count's candidates both count
// through this search, so the count chosen is what the built bands hold.
inline std::pair<uint32_t, uint32_t> overlappedBands(const MarginEdges& edges, double lo, double hi) {
	const uint32_t n = edges.count;
	// first: the lowest band whose upper edge (plus margin) reaches lo.
	uint32_t first = clampedBandIndex((lo - edges.origin) * edges.perUnit, n);

	while(first > 0 && !(edges.upper[first - 1] < lo)) first--;
	while(first < n && edges.upper[first] < lo) first++;

	// end: one past the highest band whose lower edge (minus margin) is at or below hi.
	uint32_t end = clampedBandIndex((hi - edges.origin) * edges.perUnit + 1, n);

	while(end > 0 && hi < edges.lower[end - 1]) end--;
	while(end < n && !(hi < edges.lower[end])) end++;

	if(end == 0) return {1, 0};

	return {first, end - 1};
}

// The count with the lowest cost for curves with these exact ranges (`ranges` inside `span`,
// span.hi > span.lo, at least one range). Each candidate's list lengths are the exact counts
// the built bands will have.
uint32_t autoBandCount(AxisRange span, const std::vector<AxisRange>& ranges);

} // namespace slughorn
