#pragma once

// A reader of the OpenType COLR table's version 1 paint graph (BaseGlyphList, LayerList,
// ClipList and the Paint tables), from the table's raw bytes. The FreeType backend uses it
// because FreeType's own COLRv1 API cannot be relied on: Debian's FreeType 2.12.1 disables it
// (debian/patches/disable_COLRv1.patch), so FT_Get_Color_Glyph_Paint always fails there.
// Every read is bounds-checked; malformed data throws std::runtime_error saying what and where.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace slughorn::colr {

// An affine map in double: x' = xx x + xy y + dx, y' = yx x + yy y + dy.
struct Affine {
	double xx = 1;
	double xy = 0;
	double dx = 0;
	double yx = 0;
	double yy = 1;
	double dy = 0;

	struct Point {
		double x, y;
	};

	Point apply(Point p) const { return {xx * p.x + xy * p.y + dx, yx * p.x + yy * p.y + dy}; }

	// The inverse, or nothing when singular or not finite.
	std::optional<Affine> inverse() const;

	static Affine translation(double x, double y) { return {1, 0, x, 0, 1, y}; }
	static Affine scaling(double sx, double sy) { return {sx, 0, 0, 0, sy, 0}; }

	friend bool operator==(const Affine&, const Affine&) = default;
};

// a * b applies b first.
Affine operator*(const Affine& a, const Affine& b);

// How a color line continues beyond its first and last stops.
enum class Extend : uint8_t { Pad = 0, Repeat = 1, Reflect = 2 };

struct ColorStop {
	double offset = 0;
	uint16_t paletteIndex = 0;
	double alpha = 1;
};

struct ColorLine {
	Extend extend = Extend::Pad;
	std::vector<ColorStop> stops;
};

// The composite modes, numbered as in the font.
enum class CompositeMode : uint8_t {
	Clear, Src, Dest, SrcOver, DestOver, SrcIn, DestIn, SrcOut, DestOut, SrcAtop, DestAtop, Xor, Plus, Screen,
	Overlay, Darken, Lighten, ColorDodge, ColorBurn, HardLight, SoftLight, Difference, Exclusion, Multiply,
	HslHue, HslSaturation, HslColor, HslLuminosity
};

// The mode's name as the spec spells it ("SRC_OVER", "MULTIPLY"; "unknown" beyond the list).
const char* compositeModeName(CompositeMode mode);

// One paint table, normalized: variable formats read at the default instance (their deltas are
// not applied), and every transform format (transform, translate, scale, rotate, skew and their
// around-center/uniform variants) as one Transform with its affine (child space -> parent space).
// Angles are radians, counter-clockwise in the y-up font space; lengths are font units.
struct Paint {
	enum class Type : uint8_t { ColrLayers, Solid, LinearGradient, RadialGradient, SweepGradient, Glyph, ColrGlyph, Transform, Composite };

	Type type = Type::Solid;
	// The font's format number (1..32).
	uint8_t format = 0;

	// ColrLayers: the LayerList slice.
	uint32_t firstLayer = 0;
	uint32_t numLayers = 0;

	// Solid: the color (also ColorStop's fields).
	uint16_t paletteIndex = 0;
	double alpha = 1;

	// Gradients: their color line, and
	//   linear: p0 (x0, y0), p1 (x1, y1), p2 (x2, y2);
	//   radial: circles (x0, y0, r0) and (x1, y1, r1);
	//   sweep:  center (x0, y0), startAngle, endAngle.
	ColorLine colorLine;
	double x0 = 0, y0 = 0, x1 = 0, y1 = 0, x2 = 0, y2 = 0;
	double r0 = 0, r1 = 0;
	double startAngle = 0, endAngle = 0;

	// Glyph and ColrGlyph: the glyph id.
	uint16_t glyph = 0;

	// Transform: the child's placement in the parent.
	Affine transform;

	// Glyph and Transform: the child paint; Composite: the source paint (table offsets).
	uint32_t child = 0;
	// Composite: the backdrop paint and the mode.
	uint32_t backdrop = 0;
	CompositeMode compositeMode = CompositeMode::SrcOver;
};

// A ClipList box in font units.
struct ClipBox {
	double xMin = 0, yMin = 0, xMax = 0, yMax = 0;
};

class Table {
public:
	// Reads the header of a raw COLR table; throws std::runtime_error when it is malformed.
	explicit Table(std::vector<uint8_t> bytes);

	uint16_t version() const noexcept { return _version; }

	// The root paint's offset for a version 1 base glyph, or nothing.
	std::optional<uint32_t> rootPaint(uint16_t glyph) const;

	// The glyph's clip box, or nothing.
	std::optional<ClipBox> clipBox(uint16_t glyph) const;

	// The paint table at `offset` (from rootPaint, layerPaint or a Paint's child fields).
	Paint paint(uint32_t offset) const;

	// The offset of LayerList entry `index`.
	uint32_t layerPaint(uint32_t index) const;

private:
	std::vector<uint8_t> _bytes;
	uint16_t _version = 0;
	uint32_t _baseGlyphList = 0;
	uint32_t _layerList = 0;
	uint32_t _clipList = 0;
};

} // namespace slughorn::colr
