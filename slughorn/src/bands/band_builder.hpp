#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "bands/band_count.hpp"
#include "slughorn/curve.hpp"
#include "slughorn/scalar.hpp"

namespace slughorn {

// How one axis of a shape is cut into bands.
struct AxisBands {
	uint32_t count = 1;
	// True: local -> slot (0..31) -> slotToBand; false: local -> band directly.
	bool indirect = false;
	std::array<uint16_t, 32> slotToBand{};
	// index = clamp(int(local * scale + offset), 0, max)
	slug_t scale = 0;
	slug_t offset = 0;
	// Band boundaries in use, normalized to the extent.
	std::vector<slug_t> splits;
	// Each band's range in local units, before the overlap margin.
	std::vector<double> lower;
	std::vector<double> upper;
};

// The curve lists of one direction's bands, back to back (one buffer instead of one per band):
// band b holds curves[begin[b] .. begin[b + 1]).
struct BandLists {
	std::vector<uint32_t> curves;
	std::vector<uint32_t> begin;
	// Per curve, the bands (first, last) its extent reaches, margin included, whether or not it
	// is in their lists (first > last: none).
	std::vector<std::pair<uint32_t, uint32_t>> reach;

	uint32_t bandCount() const noexcept { return static_cast<uint32_t>(begin.size()) - 1; }

	std::span<const uint32_t> band(uint32_t b) const noexcept {
		return {curves.data() + begin[b], curves.data() + begin[b + 1]};
	}
};

// Bands and their sorted curve lists for one shape.
struct ShapeBands {
	AxisBands x; // vertical bands (cut along x), used by the vertical ray
	AxisBands y; // horizontal bands (cut along y), used by the horizontal ray
	// Curve indices per horizontal band, by descending max control-point x.
	BandLists horizontal;
	// Curve indices per vertical band, by descending max control-point y.
	BandLists vertical;
	// (curve, band) pairs skipped because the curve is a line parallel to the band.
	uint32_t axisParallelDropped = 0;
	// exactExtent() of all the curves.
	CurveExtent extent;
};

// What the caller asked for on one axis: explicit splits (normalized, any order) or a count
// (0 = automatic).
struct AxisRequest {
	const std::vector<slug_t>& splits;
	uint32_t count = 0;
};

// Slots of an indirection table (Atlas::INDIRECTION_SIZE).
inline constexpr uint32_t INDIRECTION_SLOT_COUNT = 32;

// Builds the bands of shape after shape. It keeps its buffers from one shape to the next, so a
// build of thousands of glyphs allocates per shape only what grows; one builder per thread.
class BandBuilder {
public:
	// The bands of a shape whose curves are in local units; valid until the next call.
	const ShapeBands& build(const Curves& localCurves, const AxisRequest& requestX, const AxisRequest& requestY);

private:
	void chooseBands(const AxisRequest& request, AxisRange span, const std::vector<AxisRange>& ranges, AxisBands& bands);
	void fillLists(const Curves& curves, const AxisBands& bands, int bandAxis, BandLists& lists);

	ShapeBands _bands;
	std::vector<CurveExtent> _extents;
	// Extents of the curves that can cross each axis's rays (the automatic count's input).
	std::vector<AxisRange> _rangesX;
	std::vector<AxisRange> _rangesY;
	// fillLists() scratch: curves in list order (sort keys), the list lengths as differences from
	// band to band, band cursors, band edges with the overlap margin applied.
	std::vector<uint64_t> _order;
	std::vector<int32_t> _lengthSteps;
	std::vector<uint32_t> _cursor;
	std::vector<double> _marginUpper;
	std::vector<double> _marginLower;
};

// Snaps normalized splits to indirection slots (1..31), sorted and without repeats.
std::vector<uint32_t> snapSplits(const std::vector<slug_t>& splits);

} // namespace slughorn
