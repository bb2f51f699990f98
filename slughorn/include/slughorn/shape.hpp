#pragma once

#include <cstdint>
#include <vector>

#include "curve.hpp"
#include "key.hpp"
#include "layer.hpp"
#include "scalar.hpp"
#include "quad.hpp"
#include "transform.hpp"

namespace slughorn {

// Where a shape's local origin goes when a backend shifts its curves (autoMetrics = true).
struct Origin {
	enum class Type : uint8_t {
		Corner,   // bottom-left of the bounding box (the default)
		Centered, // center of the bounding box: a rotation pivot
		Explicit  // the point (x, y) given in authoring space
	};

	Type type = Type::Corner;
	slug_t x = 0;
	slug_t y = 0;

	Origin() = default;
	Origin(Type originType): type(originType) {}
	Origin(slug_t pivotX, slug_t pivotY): type(Type::Explicit), x(pivotX), y(pivotY) {}

	// The point of curves with this extent that becomes (0, 0), rounded once to slug_t: what
	// Atlas::addShape subtracts and returns when autoMetrics is true.
	Transform resolve(const CurveExtent& extent) const;

	friend bool operator==(const Origin&, const Origin&) = default;
};

// How overlapping contours combine.
enum class FillRule : uint8_t { NonZero, EvenOdd };

// One baked outline: its metrics (em-space), its curves, and (after Atlas::build()) where its
// data lives in the atlas textures. Layout of the GPU fields: slughorn/FORMAT.md.
struct Shape {
	Key key;

	// Metrics in em-space: left edge, top edge, extent, and layout advance.
	slug_t bearingX = 0;
	slug_t bearingY = 0;
	slug_t width = 0;
	slug_t height = 0;
	slug_t advance = 0;

	// The authoring-space offset subtracted from the curves (the Transform addShape returned).
	slug_t originX = 0;
	slug_t originY = 0;

	FillRule fillRule = FillRule::NonZero;

	// Em-space curves as stored (after the local-origin shift).
	Curves curves;

	// The shape-local frame the textures use: local = (em - (frameX, frameY)) / frameSize.
	// It is the exact curve extent with its largest side scaled to 1, so authoring scale and
	// position never reach the coverage math.
	slug_t frameX = 0;
	slug_t frameY = 0;
	slug_t frameSize = 1;

	// 0-based position in the atlas (the shape buffer index); valid after build().
	uint32_t index = 0;

	// First texel of this shape's curves in the curve texture (after build()).
	uint32_t curveTexX = 0;
	uint32_t curveTexY = 0;

	// First texel of this shape's band block in the band texture (after build()).
	uint32_t bandTexX = 0;
	uint32_t bandTexY = 0;

	// Band count - 1 on each axis: X = vertical bands (split along x), Y = horizontal bands.
	uint32_t bandMaxX = 0;
	uint32_t bandMaxY = 0;

	// Maps a local coordinate to a band index (direct mode) or to an indirection slot
	// (indirect mode): index = clamp(int(local * scale + offset), 0, max).
	slug_t bandScaleX = 0;
	slug_t bandScaleY = 0;
	slug_t bandOffsetX = 0;
	slug_t bandOffsetY = 0;

	// True when that axis goes through a 32-slot indirection table (non-uniform splits).
	bool bandIndirectX = false;
	bool bandIndirectY = false;

	// True when some region of the shape has a winding number other than 0 and one common +-1
	// (contours that cross or overlap, or nested same-direction contours): coverage then applies
	// the fill rule to each crossing inside the pixel, which costs more per curve. Set by
	// build() from the shape-local curves; atlas files store it.
	bool windingOverlaps = false;

	// True when the band block has a cell table: the coverage of each cell of the band grid
	// that no curve reaches (0 or 1), so a pixel inside one evaluates no curve.
	bool bandCells = false;

	// The band boundaries in use, normalized to [0, 1] of the extent (empty = one band).
	std::vector<slug_t> splitsX;
	std::vector<slug_t> splitsY;

	// True when the shape has no curves: it has metrics but draws nothing.
	bool empty() const noexcept { return curves.empty(); }

	// World-space quad of a layer drawing this shape: the em box grown by `expand` (em units)
	// on every side, scaled by `scale` and offset by `transform`.
	Quad computeQuad(const Transform& transform, slug_t scale = 1, slug_t expand = DEFAULT_EXPAND) const;

	// Em-space -> shape-local coordinates (computed in double, rounded once).
	void toLocal(double emX, double emY, slug_t& localX, slug_t& localY) const;

	// `curves` in shape-local units, every point through toLocal (what the curve texture holds).
	void toLocal(Curves& localCurves) const;

	friend bool operator==(const Shape&, const Shape&) = default;
};

// Shape::windingOverlaps of shape-local curves (false for none).
bool windingOverlaps(const Curves& localCurves);

} // namespace slughorn
