#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "slughorn/render.hpp"
#include "slughorn/scalar.hpp"

namespace slughorn::cli {

// Coverage -> 8-bit ink: clamped to [0, 1], scaled to 255 and rounded (NaN counts as none).
uint8_t coverageToInk(slug_t coverage);

// Writes a coverage grid as an 8-bit grayscale PNG through Cairo (an A8 surface, which Cairo
// writes as gray): dark glyph on white, gray = 255 - coverageToInk(coverage), row 0 on top.
// Throws std::runtime_error naming the path and Cairo's status when it cannot.
void writeCoveragePng(const render::Grid& grid, const std::string& path);

} // namespace slughorn::cli

namespace slughorn::cli {

// Straight RGB in [0, 1] per pixel, row-major, row 0 on top.
struct ColorImage {
	uint32_t width = 0;
	uint32_t height = 0;
	std::vector<slug_t> rgb; // 3 per pixel
};

// Writes an RGB image as a PNG through Cairo; throws std::runtime_error naming the path.
void writeColorPng(const ColorImage& image, const std::string& path);

} // namespace slughorn::cli
