#pragma once

#include <cstdint>
#include <string>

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
