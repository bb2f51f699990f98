#pragma once

#include <array>
#include <cstdint>
#include <vector>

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

// Bands and their sorted curve lists for one shape.
struct ShapeBands {
	AxisBands x; // vertical bands (cut along x), used by the vertical ray
	AxisBands y; // horizontal bands (cut along y), used by the horizontal ray
	// Curve indices per horizontal band, by descending max control-point x.
	std::vector<std::vector<uint32_t>> horizontal;
	// Curve indices per vertical band, by descending max control-point y.
	std::vector<std::vector<uint32_t>> vertical;
	// (curve, band) pairs skipped because the curve is a line parallel to the band.
	uint32_t axisParallelDropped = 0;
};

// What the caller asked for on one axis: explicit splits (normalized, any order) or a count
// (0 = automatic).
struct AxisRequest {
	std::vector<slug_t> splits;
	uint32_t count = 0;
};

// Overlap added to each side of a band, in local units (the shape's largest side is 1):
// covers the rounding of the band index computation and curves ending on a boundary.
inline constexpr double BAND_OVERLAP = 1.0 / 1024.0;

// Most bands per axis the automatic choice uses.
inline constexpr uint32_t MAX_AUTO_BANDS = 32;

// Slots of an indirection table (Atlas::INDIRECTION_SIZE).
inline constexpr uint32_t INDIRECTION_SLOT_COUNT = 32;

// Curve evaluations per pixel one more band must save to be worth its memory (automatic choice).
inline constexpr double AUTO_BAND_PENALTY = 0.1;

// Builds the bands of a shape whose curves are in local units.
ShapeBands buildBands(const Curves& localCurves, const AxisRequest& requestX, const AxisRequest& requestY);

// Snaps normalized splits to indirection slots (1..31), sorted and without repeats.
std::vector<uint32_t> snapSplits(const std::vector<slug_t>& splits);

} // namespace slughorn
