#pragma once

#include <cairo.h>

#include <cstdint>
#include <memory>
#include <string>

#include "slughorn/color.hpp"
#include "slughorn/composite_render.hpp"
#include "slughorn/render.hpp"
#include "slughorn/scalar.hpp"

namespace slughorn::cli {

struct SurfaceRelease {
	void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};

// A Cairo image surface that destroys itself.
using Surface = std::unique_ptr<cairo_surface_t, SurfaceRelease>;

// Coverage -> 8-bit ink: clamped to [0, 1], scaled to 255 and rounded (NaN counts as none).
uint8_t coverageToInk(slug_t coverage);

// Writes a coverage grid as an 8-bit grayscale PNG through Cairo (an A8 surface, which Cairo
// writes as gray): dark glyph on white, gray = 255 - coverageToInk(coverage), row 0 on top.
// Throws std::runtime_error naming the path and Cairo's status when it cannot.
void writeCoveragePng(const render::Grid& grid, const std::string& path);

// A premultiplied image (renderComposite's) over `background` (straight alpha) as an ARGB32
// surface: each channel coverageToInk(image + background premultiplied * (1 - image alpha)).
// Throws std::runtime_error for an empty image or one Cairo cannot hold.
Surface colorSurface(const render::ColorGrid& image, const Color& background);

// Writes a surface as a PNG; throws std::runtime_error naming the path and Cairo's status.
void writePng(cairo_surface_t* surface, const std::string& path);

// Reads a PNG into an image surface; throws std::runtime_error naming the path.
Surface readPng(const std::string& path);

} // namespace slughorn::cli
