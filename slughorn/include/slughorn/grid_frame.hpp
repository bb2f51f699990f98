#pragma once

#include <cstdint>

namespace slughorn {

// Maps a pixel grid onto em-space: pixel (row, col) covers
//   x in [left + col / pixelsPerEm, left + (col + 1) / pixelsPerEm]
//   y in [top - (row + 1) / pixelsPerEm, top - row / pixelsPerEm]
// (row 0 is the top row), so its center is at (left + (col + 0.5) / ppem, top - (row + 0.5) / ppem).
// Double precision: a grid far from the origin keeps exact pixel positions.
struct GridFrame {
	double left = 0;
	double top = 0;
	double pixelsPerEm = 1;
	uint32_t width = 0;
	uint32_t height = 0;
};

} // namespace slughorn
