#pragma once

// The FreeType backend: TrueType/OpenType glyph outlines and font metrics into an Atlas; color
// glyphs (COLRv0/COLRv1) are in slughorn/freetype_color.hpp, which this header includes.
//
// Declarations only; the implementation is in slughorn/impl/freetype.hpp and
// impl/freetype_color.hpp. Either link the slughorn library built with SLUGHORN_FREETYPE (it
// compiles src/backends/freetype.cpp), or, in exactly one of your own .cpp files,
//   #define SLUGHORN_FREETYPE_IMPLEMENTATION
//   #include <slughorn/freetype.hpp>
// (before any other inclusion of this header in that file), never both.
//
// Glyphs are loaded unhinted in font units and converted to em-space once (double math, one
// rounding to slug_t): lines become quadratics with the control point at the midpoint, TrueType
// conics are kept, cubics (CFF) become quadratics within DEFAULT_CUBIC_TOLERANCE em. Each contour
// ends exactly (same floats) where it starts. A shape's key is its codepoint; its curves stay in
// the glyph's em-space relative to the glyph origin (autoMetrics = false), with the font's
// metrics: bearingX/bearingY = left/top edge, width/height, advance.
//
// Every loader returns the number of glyphs it added and skips, with a log line: codepoints
// already in the atlas (LOG_INFO; incremental loading is safe), codepoints the font lacks
// (LOG_NOTICE) and FreeType failures (LOG_WARN, with FreeType's error text). Glyphs loaded into a
// built atlas wait for its next build(); a strategy's bad splits throw std::invalid_argument
// naming the key.
//
// A large batch (hundreds of glyphs, e.g. a charmap) is read on several threads, each with an
// FT_Library and face of its own over the font's bytes (when the face reads from memory, as
// FreeType's Unix build does for files, and has no transform or variation coordinates set). The
// log, the strategy and the atlas are called on the calling thread in request order: the atlas
// and the log lines are those of a load on one thread.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "atlas.hpp"
#include "font_metrics.hpp"
#include "freetype_load_config.hpp"

namespace slughorn::freetype {

// Caps on what a font declares, checked before anything is sized by it. A face with more glyphs
// than MAX_FONT_GLYPHS (num_glyphs; OpenType's glyph ids are 16-bit, other formats FreeType reads
// may declare more) is refused: every function here that takes an FT_Face (GlyphKeys too) throws
// std::runtime_error naming the font and the field, e.g.
//   "slughorn::freetype: font 'X' declares 70000 glyphs (num_glyphs), more than MAX_FONT_GLYPHS (65536)".
// A glyph outline with more points (n_points) or contours (n_contours) than below is skipped with
// a LOG_WARN line naming the font, the glyph and the field. DejaVu Sans's largest glyph has 852
// points and 43 contours; a shape cannot hold 65536 curve texels (Atlas::MAX_SHAPE_CURVE_TEXELS).
inline constexpr long MAX_FONT_GLYPHS = 65536;
inline constexpr int MAX_GLYPH_POINTS = 16384;
inline constexpr int MAX_GLYPH_CONTOURS = 2048;

// The font's metrics as em ratios: ascender/descender/lineGap from the OS/2 typo metrics
// (hhea when OS/2 has none), capHeight/xHeight from OS/2 version 2+ (else measured from the
// 'H' and 'x' glyph boxes, which loads those glyphs into face->glyph), underline position and
// thickness from the post table (position negative below the baseline). The descender is a
// positive ratio. Throws std::invalid_argument for a null face.
FontMetrics readFontMetrics(FT_Face face);

// readFontMetrics() of a font file. Throws std::runtime_error naming the path and FreeType's
// error when the file is missing or not a font, e.g.
//   "slughorn::freetype: cannot open font '/x/y.ttf': cannot open resource".
FontMetrics loadFontMetrics(const std::string& path);

// Adds the glyph for `codepoint`; true when it was added (false when skipped, see above).
// Throws std::invalid_argument for a null face (as do all FT_Face loaders).
bool loadGlyph(FT_Face face, uint32_t codepoint, Atlas& atlas, const LoadConfig& config = {});

// Adds the glyphs first..last (inclusive; none when first > last).
std::size_t loadGlyphRange(FT_Face face, uint32_t first, uint32_t last, Atlas& atlas, const LoadConfig& config = {});

// Adds the glyphs of an explicit list (duplicates are loaded once).
std::size_t loadGlyphs(FT_Face face, const std::vector<uint32_t>& codepoints, Atlas& atlas, const LoadConfig& config = {});

// Adds every glyph of the face's charmap.
std::size_t loadAllGlyphs(FT_Face face, Atlas& atlas, const LoadConfig& config = {});

// A glyph of the face by glyph index and the key it is stored under: shaped text reaches glyphs
// no codepoint maps to (ligatures, contextual forms), and a font can keep its glyphs in its own
// key range of a shared atlas.
struct IndexedGlyph {
	uint32_t glyphIndex;
	Key key;
};

// Adds the glyphs of an explicit list by index (keys already in the atlas or repeated are
// skipped, as above).
std::size_t loadGlyphIndices(FT_Face face, const std::vector<IndexedGlyph>& glyphs, Atlas& atlas, const LoadConfig& config = {});

// The keys a font's glyphs are stored under (osgSlug::Font's and the slughorn CLI's): the glyph
// of codepoint c at Key(keyOffset + c); a glyph by index (shaped text) at its lowest codepoint's
// key, else, for a glyph no codepoint maps to (ligatures, contextual forms), at the name
// "gid:<keyOffset>:<glyph index>". Two fonts share an atlas through different key offsets.
class GlyphKeys {
public:
	// Reads the face's charmap (the face may be closed afterwards). Throws std::invalid_argument
	// for a null face.
	explicit GlyphKeys(FT_Face face, uint32_t keyOffset = 0);

	// Throws std::overflow_error when keyOffset + codepoint exceeds 32 bits.
	Key codepointKey(uint32_t codepoint) const;
	Key glyphKey(uint32_t glyphIndex) const;

	uint32_t keyOffset() const noexcept { return _keyOffset; }

private:
	// Per glyph index, its lowest codepoint (UINT32_MAX where none maps to it).
	std::vector<uint32_t> _lowestCodepoint;
	uint32_t _keyOffset;
};

// File-based loaders: they open and close FreeType themselves and throw std::runtime_error
// naming the path and FreeType's error when the font file is missing or corrupt.

// Printable ASCII, codepoints 32..126.
std::size_t loadAsciiFont(const std::string& path, Atlas& atlas, const LoadConfig& config = {});

// An explicit list of codepoints.
std::size_t loadFontGlyphs(
	const std::string& path, const std::vector<uint32_t>& codepoints, Atlas& atlas, const LoadConfig& config = {});

// Every glyph of the font's charmap (thousands for large fonts).
std::size_t loadAllFontGlyphs(const std::string& path, Atlas& atlas, const LoadConfig& config = {});

} // namespace slughorn::freetype

// The color-glyph loaders (COLRv0/COLRv1), and with SLUGHORN_FREETYPE_IMPLEMENTATION both
// implementations (the color one uses the outline helpers of the plain one).
#include "freetype_color.hpp"
