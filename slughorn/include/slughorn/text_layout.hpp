#pragma once

// Paragraph layout of UTF-8 text: lines split at '\n'; in each, the Unicode bidirectional
// algorithm (UAX #9, through FriBiDi) with runs itemized by script and direction, line breaking
// at a maximum width at the Unicode line-breaking opportunities (UAX #14, through libunibreak)
// over shaped runs, runs reordered into visual order, and each line aligned. Shaping is the
// caller's (HarfBuzz in osgSlug::Font): layout() asks a Shaper for each run. osgSlug::Text lays
// out through this.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "canvas.hpp"

namespace slughorn::text {

// A paragraph's base direction (or a run's); Auto takes it from the first strong character.
enum class Direction : uint8_t { Auto, LeftToRight, RightToLeft };

// An ISO 15924 script tag packed as HarfBuzz's hb_script_t is ('Latn' = 'L' << 24 | ...).
constexpr uint32_t scriptTag(char a, char b, char c, char d) {
	return uint32_t(uint8_t(a)) << 24 | uint32_t(uint8_t(b)) << 16 | uint32_t(uint8_t(c)) << 8 | uint32_t(uint8_t(d));
}

// Characters of these scripts (spaces, digits, punctuation; combining marks) take the script of
// the run they stand in, so they do not split it.
inline constexpr uint32_t SCRIPT_COMMON = scriptTag('Z', 'y', 'y', 'y');
inline constexpr uint32_t SCRIPT_INHERITED = scriptTag('Z', 'i', 'n', 'h');
inline constexpr uint32_t SCRIPT_UNKNOWN = scriptTag('Z', 'z', 'z', 'z');

// A run to shape: bytes [begin, end) of a context text, one direction (never Auto) and one
// script; `vertical`: set top to bottom (HarfBuzz's HB_DIRECTION_TTB), direction then unused.
struct Run {
	std::size_t begin;
	std::size_t end;
	Direction direction;
	uint32_t script;
	bool vertical = false;
};

// One glyph of a shaped run; advances and offsets in ems, `cluster` the byte offset (in the
// context text) of the first character it draws, `font` the font its index is of (0: the
// shaper's own font, k: its k-th fallback).
struct ShapedGlyph {
	uint32_t glyphIndex;
	uint32_t cluster;
	double xAdvance;
	double yAdvance;
	double xOffset;
	double yOffset;
	uint32_t font;
};

class Shaper {
public:
	virtual ~Shaper() = default;

	// The script of a codepoint (SCRIPT_COMMON and SCRIPT_INHERITED join their neighbours).
	virtual uint32_t script(uint32_t codepoint) const = 0;

	// The glyphs of `run` of `context` (the line it lies in, for contextual forms), in visual
	// order (a right-to-left run's last character first), as HarfBuzz gives them.
	virtual std::vector<ShapedGlyph> shape(std::string_view context, const Run& run) const = 0;
};

// `vertical`: each line is a column set top to bottom (runs shaped with Run::vertical, in logical
// order, no bidi reordering), its glyphs' pens going down from y = 0 by the shaper's vertical
// advances, columns lineHeight apart going right (osgText's VERTICAL); maximumWidth is then the
// column's length at which it wraps, and `align` aligns each column along its length: Left its
// start at the origin, Center its middle, Right its end.
struct LayoutOptions {
	Direction direction = Direction::Auto; // each paragraph's base direction
	double maximumWidth = 0;               // in ems; lines wrap beyond it; 0 (or less): no wrapping
	double lineHeight = 1.2;               // ems from one baseline to the next
	canvas::TextAlignX align = canvas::TextAlignX::Left;
	bool vertical = false;
};

// A glyph placed on its line, in ems from the layout origin (where the first line's baseline
// meets its aligned start): the pen at (x, y), the glyph's origin at (x + xOffset, y + yOffset).
struct PlacedGlyph {
	uint32_t glyphIndex;
	uint32_t cluster; // byte offset in the whole text of the first character it draws
	double x;
	double y;
	double xOffset;
	double yOffset;
	uint32_t font;    // as ShapedGlyph::font
};

struct Line {
	std::vector<PlacedGlyph> glyphs; // in visual order, left to right (vertical: top to bottom)
	std::size_t begin;               // bytes [begin, end) of the text; with a width, its end spaces are not in it
	std::size_t end;
	double advance;                  // total advance in ems (vertical: the column's length, > 0)
	double baseline;                 // y of its baseline: -index * lineHeight (vertical: x of the column, index * lineHeight)
};

struct Layout {
	std::vector<Line> lines;
	Direction direction = Direction::LeftToRight; // the first paragraph's resolved base direction
};

// Lays `utf8` out. Throws std::invalid_argument for invalid UTF-8 (naming the byte offset) and
// for a line height that is not finite.
Layout layout(std::string_view utf8, const Shaper& shaper, const LayoutOptions& options = {});

} // namespace slughorn::text
