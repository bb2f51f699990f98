#pragma once

#include <cstdint>
#include <vector>

#include "atlas.hpp"
#include "color.hpp"
#include "composite_shape.hpp"
#include "gradient.hpp"
#include "grid_frame.hpp"
#include "render.hpp"

// The CPU renderer for color: gradients evaluated as the shaders evaluate them and the layers of
// a CompositeShape composited (source over, in order) from the coverage math of render.hpp.
namespace slughorn::render {

// A row-major image of premultiplied colors; row 0 is the top.
struct ColorGrid {
	uint32_t width = 0;
	uint32_t height = 0;
	std::vector<Color> pixels;

	const Color& at(uint32_t row, uint32_t col) const { return pixels[static_cast<std::size_t>(row) * width + col]; }
	Color& at(uint32_t row, uint32_t col) { return pixels[static_cast<std::size_t>(row) * width + col]; }
};

// The gradient's parameter t at em-space (x, y), before the spread (the formulas of
// gradient.hpp); NaN where a two-circle radial paints nothing.
double gradientParameter(const GradientInfo& gradient, double x, double y);

// The premultiplied color of gradient `gradientId` (1-based) of a built atlas at em-space (x, y):
// its ramp row sampled like GL_LINEAR at u = (t * 255 + 0.5) / 256 (FORMAT.md), t the spread
// parameter; transparent black where gradientParameter() is NaN. Throws
// std::logic_error when the atlas is not built, std::out_of_range for an unknown id.
Color sampleGradient(const Atlas& atlas, uint32_t gradientId, double x, double y);

// The visible layers of `composite` drawn into `frame` (world space): each layer's shape placed
// by its transform and scale, its coverage from the banded sampler at the pixel center (in
// Quality::Exact the area inside the pixel's square), its color flat or from its gradient
// (times color.a), composited source over in layer order onto transparent black. Each layer is evaluated only over the pixels its frame square (and two
// pixels around it) covers, so a page of glyphs costs its glyphs' area, not layers x pixels.
// Throws like decode() and sampleGradient().
ColorGrid renderComposite(const Atlas& atlas, const CompositeShape& composite, const GridFrame& frame, Quality quality = Quality::Rays);

} // namespace slughorn::render
