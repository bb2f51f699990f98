#pragma once

#include <cstdint>
#include <vector>

#include "atlas.hpp"
#include "curve.hpp"
#include "grid_frame.hpp"
#include "key.hpp"
#include "ray_walk.hpp"
#include "scalar.hpp"
#include "shape.hpp"

// The CPU renderer: the fragment shader's coverage math (same numerics, same band decode, same
// bytes) on the CPU, for tests, tools and debugging.
namespace slughorn::render {

// Pixels per em assumed by the single-sample calls when none is given.
inline constexpr slug_t DEFAULT_PIXELS_PER_EM = 64;

// How a pixel's coverage is found; osgSlug::setQualityMode() picks the same on the GPU.
enum class Quality : uint8_t {
	Rays,  // two rays through the pixel's center, each filtering the pixel's span along it
	Exact, // the area of the outline inside the pixel's square (a box filter); a shape whose
	       // windings overlap (Shape::windingOverlaps) gets Rays, as its fill rule needs them
};

// Coverage at one point, with the intermediate values of both rays.
struct Sample {
	slug_t fill = 0; // final coverage in [0, 1]
	slug_t xcov = 0; // horizontal ray: covered fraction of the pixel's span under the fill rule
	slug_t ycov = 0; // vertical ray
	slug_t xwgt = 0; // horizontal ray: closeness weight of the nearest crossing
	slug_t ywgt = 0;
	uint32_t iters = 0; // curves evaluated
};

// A row-major coverage image; row 0 is the top.
struct Grid {
	uint32_t width = 0;
	uint32_t height = 0;
	std::vector<slug_t> pixels;

	slug_t at(uint32_t row, uint32_t col) const { return pixels[static_cast<std::size_t>(row) * width + col]; }
	slug_t& at(uint32_t row, uint32_t col) { return pixels[static_cast<std::size_t>(row) * width + col]; }
};

// Per-shape decoding context: a copy of the shape's band block, and its band lists resolved to
// the curve values the shader reads from the curve texels.
class Sampler {
public:
	const Shape& shape() const noexcept { return _shape; }

	// The curves referenced by the band lists, in shape-local units (what the GPU evaluates).
	const Curves& curves() const noexcept { return _curves; }

	// Which way its rays walk the band lists (from those curves).
	const RayWalk& walk() const noexcept { return _walk; }

	// Coverage at em-space (x, y), evaluating every curve (the reference path).
	Sample renderSample(slug_t x, slug_t y, slug_t pixelsPerEm = DEFAULT_PIXELS_PER_EM) const;

	// Coverage at em-space (x, y) through the band lists, exactly as the shader does.
	Sample renderSampleBanded(slug_t x, slug_t y, slug_t pixelsPerEm = DEFAULT_PIXELS_PER_EM) const;

	// The same two, at a point already in shape-local units with pixels per local unit.
	Sample renderLocal(slug_t localX, slug_t localY, slug_t pixelsPerUnit) const;
	Sample renderLocalBanded(slug_t localX, slug_t localY, slug_t pixelsPerUnit) const;

	// Quality::Exact at a shape-local point: the area of the outline inside the pixel square
	// around it, 1 / pixelsPerUnit local units on a side, through the band lists as the shader
	// sums it, or `banded` false from every curve (the reference path). The coverage is in fill
	// (and xcov, ycov), the curves visited in iters; the weights stay 0.
	Sample renderLocalExact(slug_t localX, slug_t localY, slug_t pixelsPerUnit, bool banded = true) const;

	// The same at em-space (x, y).
	Sample renderSampleExact(slug_t x, slug_t y, slug_t pixelsPerEm = DEFAULT_PIXELS_PER_EM) const;

	// The shape's em box fitted (aspect kept, centered) into width x height pixels.
	Grid renderGrid(uint32_t width, uint32_t height, bool banded = true, Quality quality = Quality::Rays) const;

	// Any region of em-space (pixel centers computed in double, so far translations stay exact).
	Grid renderFrame(const GridFrame& frame, bool banded = true, Quality quality = Quality::Rays) const;

	// The frame renderGrid() uses.
	GridFrame fitFrame(uint32_t width, uint32_t height) const;

private:
	friend Sampler decode(const Shape&, const Atlas::TextureData&, const Atlas::TextureData&);

	// One band header: how many curves, and the texel (from the block start) of their list.
	struct BandHeader {
		uint32_t count;
		uint32_t offset;
	};

	// What the samples on one ray line share: a row's local y (its horizontal band) or a column's
	// local x (its vertical band). The band, whether a filter window stays in it (for the cell
	// test), and in a frame the band list's curves solved across the line.
	struct Line;

	Line line(slug_t local, slug_t pixelsPerUnit, bool vertical) const;

	// renderLocalBanded() for a sample on `row` and `column`.
	Sample bandedSample(slug_t localX, slug_t localY, slug_t pixelsPerUnit, const Line& row, const Line& column) const;

	// The band of a local coordinate on one axis, as the shader finds it.
	uint32_t bandIndex(slug_t local, slug_t scale, slug_t offset, uint32_t max, bool indirect, uint32_t tableTexel) const;
	// The horizontal band of slot (or, without an indirection table, band) `slot`.
	uint32_t rowBand(uint32_t slot) const;
	// The band of an indirection slot, from the table at `tableTexel`.
	uint32_t slotBand(uint32_t slot, uint32_t tableTexel) const;
	BandHeader header(uint32_t index) const;
	// The coverage of cell (bandX, bandY) when it is constant, else -1.
	slug_t constantCell(uint32_t bandX, uint32_t bandY) const;
	uint32_t curveRef(uint32_t listTexel, uint32_t i) const;

	Shape _shape;
	std::vector<uint16_t> _bands;    // the band block, 4 channels per texel
	Curves _curves;
	// Every band's list resolved to its curves, in list order (horizontal bands, then vertical):
	// the banded path reads one contiguous run instead of a reference and two texels per curve.
	Curves _listCurves;
	std::vector<slug_t> _listReach;   // each one's max(x1, x2, x3) in a horizontal list, of y in a vertical
	std::vector<uint32_t> _listStart; // band h's curves are [_listStart[h], _listStart[h + 1])
	uint32_t _headerBase = 0;        // first header texel in the block
	uint32_t _bandsY = 1;            // horizontal bands
	uint32_t _tableX = 0;            // texel of the X indirection table
	uint32_t _cellBase = 0;          // texel of the cell table, 0 when there is none
	RayWalk _walk;
};

// The sampler for `key` of a built atlas; throws std::out_of_range for an unknown key and
// std::logic_error when the atlas is not built.
Sampler decode(const Atlas& atlas, const Key& key);

// The sampler for a shape read from raw textures (a deserialized atlas, say). Every offset is
// checked; bad data throws std::runtime_error naming the shape and the field.
Sampler decode(const Shape& shape, const Atlas::TextureData& curveTexture, const Atlas::TextureData& bandTexture);

} // namespace slughorn::render
