#pragma once

#include <cstdint>
#include <vector>

#include "slughorn/gradient.hpp"

namespace slughorn {

// Texels per gradient row; texel i holds the color at t = i / (GRADIENT_RAMP_WIDTH - 1).
inline constexpr uint32_t GRADIENT_RAMP_WIDTH = 256;

// Appends one RGBA8 row of premultiplied colors for `gradient` (stops sorted by t, stable, so
// equal t values make a hard edge; pad spread outside the end stops).
void appendGradientRamp(const GradientInfo& gradient, std::vector<uint8_t>& bytes);

} // namespace slughorn
