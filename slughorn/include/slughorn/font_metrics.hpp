#pragma once

#include <cstdint>

#include "scalar.hpp"

namespace slughorn {

// Font-wide metrics as fractions of the em square, so they scale to any font size.
// Heights are positive distances (descender below the baseline included).
struct FontMetrics {
	slug_t ascenderRatio = 0;
	slug_t descenderRatio = 0;
	slug_t lineGapRatio = 0;
	slug_t capHeightRatio = 0;
	slug_t xHeightRatio = 0;
	slug_t underlinePositionRatio = 0;
	slug_t underlineThicknessRatio = 0;
	// The raw units-per-em of the font's head table.
	uint32_t unitsPerEM = 0;

	// Baseline-to-baseline distance in ems.
	slug_t lineHeightRatio() const { return ascenderRatio + descenderRatio + lineGapRatio; }
};

} // namespace slughorn
