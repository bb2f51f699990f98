#include "bands/band_count.hpp"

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
// counted again against the exact boundaries. u and v are held in 32-bit fixed point, so the
// loop over all candidates is plain integer arithmetic that the compiler vectorizes.

// Fraction bits of the fixed-point u and v: n u and n v stay below 2^31 for n <= 40 (the lanes
// below step once past 32), u in [0, 1) and v in (0, 2] (ESTIMATE_MIN_SPAN >= BAND_OVERLAP).
constexpr int32_t FRACTION_BITS = 24;
constexpr int32_t ONE = int32_t(1) << FRACTION_BITS;

// A scaled end closer than this to an integer (2^-16 of a band, in fixed point) makes the
// candidate uncertain. Truncation to fixed point moves n u by less than 32 * 2^-24 = 2^-19.
constexpr int32_t ESTIMATE_GUARD = ONE >> 16;

// Estimates are used only on spans at least this long whose coordinates are at most
// ESTIMATE_MAX_COORD in magnitude (local units lie in [0, 1]): there the boundary values and
// u, v are off by a few ulps of ESTIMATE_MAX_COORD times n / size <= 32768, below 1e-10.
constexpr double ESTIMATE_MIN_SPAN = 1.0 / 1024;
constexpr double ESTIMATE_MAX_COORD = 4;

// Scaled starts below this give first band 0 for every n <= 32 (n u < 1/2 < 1, whatever the
// rounding), so they are raised to it: n u then never goes negative nor near an integer there.
constexpr double LOWEST_SCALED_START = 1.0 / (2 * MAX_AUTO_BANDS);

// A range's ends in units of the span, fixed point (see above).
struct ScaledRange {
	int32_t u = 0;
	int32_t v = 0;
};

// Truncated, not rounded: cheaper, and the guard allows for either.
int32_t toFixed(double value) {
	return static_cast<int32_t>(value * double(ONE));
}

// 1 when a fixed-point value (>= 0) lies within ESTIMATE_GUARD of an integer: a fraction below
// ESTIMATE_GUARD or above ONE - ESTIMATE_GUARD. Moved on by ESTIMATE_GUARD - 1 (mod ONE), those
// are exactly the fractions below 2 ESTIMATE_GUARD - 1: one comparison, and no branch, so that
// the candidate loop vectorizes.
int32_t nearInteger(int32_t value) {
	return int32_t(((value + (ESTIMATE_GUARD - 1)) & (ONE - 1)) < 2 * ESTIMATE_GUARD - 1);
}

// Curve references of n uniform bands, counted by the search that fills the built bands' lists
// (overlappedBands()) against the same boundary values.
std::size_t exactEntries(uint32_t n, AxisRange span, const std::vector<AxisRange>& ranges) {
	std::array<double, MAX_AUTO_BANDS> upper;
	std::array<double, MAX_AUTO_BANDS> lower;

	for(uint32_t j = 0; j < n; j++) {
		upper[j] = uniformBoundary(span, n, j + 1) + BAND_OVERLAP;
		lower[j] = uniformBoundary(span, n, j) - BAND_OVERLAP;
	}

	const MarginEdges edges{n, span.lo, double(n) / (span.hi - span.lo), upper.data(), lower.data()};
	std::size_t entries = 0;

	for(const AxisRange& r : ranges) {
		const auto [first, last] = overlappedBands(edges, r.lo, r.hi);

		if(first <= last) entries += last - first + 1;
	}

	return entries;
}

// Candidates handled side by side: one AVX2 register per array (the SSE2 clone emulates the
// 32-bit multiply, which SSE2 lacks).
constexpr std::size_t LANES = 8;
static_assert(MAX_AUTO_BANDS % LANES == 0);

// Estimates for every candidate: entries[n - 1] curve references, uncertain[n - 1] nonzero when
// a scaled end lies within ESTIMATE_GUARD of an integer where the count can change.
struct Estimates {
	std::array<int32_t, MAX_AUTO_BANDS> entries{};
	std::array<int32_t, MAX_AUTO_BANDS> uncertain{};
};

// On x86-64 GNU/Linux (ifunc) GCC and Clang also compile the candidate loop for AVX2 (8 lanes,
// native 32-bit multiply and min), chosen at load time where the CPU has it: less than half
// the instructions of the SSE2 loop. Integer math either way, so the counts are the same.
// Not under ThreadSanitizer: it instruments the ifunc resolver too, which the dynamic loader runs
// before TSan's runtime is up (a crash while relocating a shared library holding this code).
#if defined(__SANITIZE_THREAD__)
#define SLUGHORN_TSAN
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define SLUGHORN_TSAN
#endif
#endif
#if defined(__x86_64__) && defined(__GNUC__) && defined(__gnu_linux__) && !defined(SLUGHORN_TSAN)
#define SLUGHORN_AVX2_CLONE __attribute__((target_clones("avx2", "default")))
#else
#define SLUGHORN_AVX2_CLONE
#endif

// The ranges are scaled once into `scaled`; then each group of LANES candidates takes one pass
// over them, its sums held in registers throughout.
SLUGHORN_AVX2_CLONE Estimates estimateEntries(AxisRange span, const std::vector<AxisRange>& ranges, std::vector<ScaledRange>& scaled) {
	const double size = span.hi - span.lo;
	Estimates estimates;

	scaled.resize(ranges.size());

	for(std::size_t i = 0; i < ranges.size(); i++) {
		const AxisRange& range = ranges[i];

		scaled[i] = {toFixed(std::max((range.lo - BAND_OVERLAP - span.lo) / size, LOWEST_SCALED_START)),
			toFixed((range.hi + BAND_OVERLAP - span.lo) / size)};
	}

	for(std::size_t base = 0; base < MAX_AUTO_BANDS; base += LANES) {
		std::array<int32_t, LANES> entries{};
		std::array<int32_t, LANES> uncertain{};

		for(const ScaledRange& r : scaled) {
			for(std::size_t l = 0; l < LANES; l++) {
				const int32_t n = int32_t(base + l + 1);
				// n u and n v of this lane's candidate.
				const int32_t nu = r.u * n;
				const int32_t nv = r.v * n;
				// first < n: u < 1 since lo <= span.hi. last + 1 may pass n: v > 1 near span.hi.
				const int32_t first = nu >> FRACTION_BITS;
				const int32_t last = nv >> FRACTION_BITS;

				uncertain[l] |= nearInteger(nu) | nearInteger(nv);
				entries[l] += std::min(last + 1, n) - first;
			}
		}

		for(std::size_t l = 0; l < LANES; l++) {
			estimates.entries[base + l] = entries[l];
			estimates.uncertain[base + l] = uncertain[l];
		}
	}

	return estimates;
}

} // namespace

uint32_t autoBandCount(AxisRange span, const std::vector<AxisRange>& ranges) {
	const double size = span.hi - span.lo;
	const bool estimable = size >= ESTIMATE_MIN_SPAN && std::fabs(span.lo) <= ESTIMATE_MAX_COORD &&
		std::fabs(span.hi) <= ESTIMATE_MAX_COORD;
	Estimates estimates;

	estimates.uncertain.fill(1);

	// Kept per thread, so that building thousands of shapes allocates it once.
	thread_local std::vector<ScaledRange> scaled;

	if(estimable) estimates = estimateEntries(span, ranges, scaled);

	const auto entries = [&](uint32_t n) {
		return estimates.uncertain[n - 1] ? exactEntries(n, span, ranges) : std::size_t(estimates.entries[n - 1]);
	};

	uint32_t best = 1;
	double bestCost = double(entries(1)) + AUTO_BAND_PENALTY;

	for(uint32_t n = 2; n <= MAX_AUTO_BANDS; n++) {
		const double cost = double(entries(n)) / double(n) + AUTO_BAND_PENALTY * double(n);

		if(cost < bestCost) {
			bestCost = cost;
			best = n;
		}
	}

	return best;
}

} // namespace slughorn
