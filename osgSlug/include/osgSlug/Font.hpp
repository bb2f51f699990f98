#pragma once

// A font file whose glyphs live in an osgSlug::Atlas, with HarfBuzz shaping over the same
// FreeType face (unhinted, font units) for osgSlug::Text, which lays text out through
// slughorn::text::layout (bidi, script runs, line breaking) with this font as its shaper.
//
// Keys: the glyph of codepoint c is stored at Key(keyOffset + c), so with keyOffset 0 the atlas
// holds plain codepoint keys (what Canvas::text looks up). Two fonts share one atlas through
// different offsets: 0x110000 * n keeps every Unicode codepoint apart; 0x10000 * n is enough for
// fonts used only within the Basic Multilingual Plane. A glyph no codepoint maps to (ligatures,
// Arabic contextual forms) is stored under the name "gid:<keyOffset>:<glyph index>". The
// outline of a glyph (Text's OUTLINE backdrop) is stored under outlineKey(): a name no glyph
// key takes, shared by every Text of the atlas that draws that glyph with that outline.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <osg/Referenced>
#include <osg/ref_ptr>
#include <slughorn/font_metrics.hpp>
#include <slughorn/freetype_load_config.hpp>
#include <slughorn/text_layout.hpp>

#include "Atlas.hpp"

namespace osgSlug {

class Font: public osg::Referenced {
public:
	// A paragraph's base direction (shape(): the run's); Auto takes it from the first strong
	// character.
	using Direction = slughorn::text::Direction;

	// One glyph of a shaped run; advances and offsets in ems, `cluster` the byte offset of its
	// first character in the shaped UTF-8 text.
	using ShapedGlyph = slughorn::text::ShapedGlyph;

	// Opens face `faceIndex` of the font file; throws std::runtime_error naming the path and
	// FreeType's error when it is missing or not a font, std::invalid_argument for a null atlas.
	Font(const std::string& path, Atlas* atlas, uint32_t keyOffset = 0, unsigned int faceIndex = 0);

	Font(const Font&) = delete;
	Font& operator=(const Font&) = delete;

	// Load glyphs into the atlas; each returns how many it added. Before the atlas is packed they
	// wait for packTextures(); after, each loader that adds glyphs packs them itself (they are
	// drawn from the next frame on). Text loads what it draws on demand (loadGlyphs), so these
	// only preload, and load the same: a color font's glyphs as their COLR layers where they
	// have them, the others as outlines.
	// Printable ASCII, 32..126.
	std::size_t load();
	// Any codepoint set.
	std::size_t load(const std::vector<uint32_t>& codepoints);
	// Exactly the glyphs laying `utf8` out needs, as an unwrapped Text lays it out (ligatures and
	// contextual forms included).
	std::size_t loadText(std::string_view utf8, Direction direction = Direction::Auto);
	// The glyphs of `layout` (a layout() of this font) that the atlas lacks: a color font's glyphs
	// as their COLR layers where they have them, the others as outlines.
	std::size_t loadGlyphs(const slughorn::text::Layout& layout);
	// The outlines `distance` ems wide of the atlas shapes `glyphs` that the atlas lacks (shapes
	// without curves have none): each shape's contours stroked 2 * distance wide with round joins
	// (slughorn::canvas::Path::strokePath, within STROKE_TOLERANCE of that width of the exact
	// offset) and united with the shape itself, so the outline is the glyph grown by `distance`,
	// in the glyph's own em coordinates (drawn with the glyph's transform). Packed as the loaders
	// above pack; returns how many it added. Throws std::invalid_argument unless distance is
	// finite and > 0.
	std::size_t loadOutlines(const std::vector<slughorn::Key>& glyphs, slughorn::slug_t distance);
	// The key of the outline `distance` ems wide of the shape `glyph`.
	static slughorn::Key outlineKey(const slughorn::Key& glyph, slughorn::slug_t distance);
	// Color glyphs (COLRv0/v1) with the font's first palette, stored as atlas composites at the
	// codepoint keys; osgSlug::Text draws their layers.
	std::size_t loadColor(const std::vector<uint32_t>& codepoints);

	// The load options (band strategy, log callback) every loader above uses.
	slughorn::freetype::LoadConfig& loadConfig() { return _config; }
	const slughorn::freetype::LoadConfig& loadConfig() const { return _config; }

	const slughorn::FontMetrics& metrics() const { return _metrics; }
	uint32_t keyOffset() const { return _keyOffset; }
	const std::string& path() const { return _path; }
	unsigned int faceIndex() const { return _faceIndex; }
	Atlas* getAtlas() const { return _atlas.get(); }

	// The key of codepoint `codepoint` (throws std::overflow_error past 32 bits) and of glyph
	// `glyphIndex` (its lowest codepoint's key, else the "gid:" name): slughorn::freetype::GlyphKeys.
	slughorn::Key codepointKey(uint32_t codepoint) const;
	slughorn::Key glyphKey(uint32_t glyphIndex) const;
	// The key of a glyph of layout() (of this font or of a fallback, by PlacedGlyph::font).
	slughorn::Key glyphKey(const slughorn::text::PlacedGlyph& glyph) const;

	// Fonts for the characters this one lacks, tried in the order added: layout() takes each
	// character from the first of this font and its fallbacks that has it, and shapes each
	// stretch of one font with that font (slughorn::harfbuzz::Shaper::setFallbacks); Text and
	// loadGlyphs load each glyph from its own font. A fallback draws into this font's atlas under
	// its own key offset. Throws std::invalid_argument for a null font, this font, another
	// atlas, a key offset this font or a fallback already has, or a font that falls back to
	// this one.
	void addFallback(Font* fallback);
	const std::vector<osg::ref_ptr<Font>>& getFallbacks() const { return _fallbacks; }
	// This font (0) or fallback `font - 1`, as PlacedGlyph::font numbers them.
	Font& fontOf(uint32_t font);
	const Font& fontOf(uint32_t font) const;

	// Shapes one line of UTF-8 text as one run (no '\n' handling, no bidi: its script and
	// direction are guessed from its first characters); `kerning = false` turns the kern feature
	// off. Throws std::invalid_argument for invalid UTF-8.
	std::vector<ShapedGlyph> shape(std::string_view utf8, bool kerning = true, Direction direction = Direction::Auto) const;

	// Lays UTF-8 text out (slughorn::text::layout) with this font's shaping: paragraphs at '\n',
	// bidi reordering, runs itemized by script, wrapping at options.maximumWidth (ems). Throws
	// std::invalid_argument for invalid UTF-8.
	slughorn::text::Layout layout(std::string_view utf8, const slughorn::text::LayoutOptions& options, bool kerning = true) const;

protected:
	~Font() override;

private:
	struct Face;

	// Packs `added` new glyphs when the atlas is already packed; returns `added`.
	std::size_t packed(std::size_t added);
	// Loads glyphs of this font by index under glyphKey() (color layers first for a color
	// font), without packing; returns how many it added.
	std::size_t loadGlyphIndices(const std::vector<uint32_t>& glyphIndices);

	std::string _path;
	unsigned int _faceIndex;
	osg::ref_ptr<Atlas> _atlas;
	uint32_t _keyOffset;
	std::unique_ptr<Face> _face;
	slughorn::FontMetrics _metrics;
	slughorn::freetype::LoadConfig _config;
	std::vector<osg::ref_ptr<Font>> _fallbacks;
};

// The font `name` names: a path; else a file on osgDB's data file path (OSGFILEPATH; also under
// its fonts/ folders, as osgText looks); else one of the fonts shipped with osgSlug
// (DejaVuSans.ttf, DejaVuSansMono.ttf); else a file of that name in the system font folders
// (/usr/share/fonts and its subfolders, /usr/local/share/fonts, ~/.fonts). Each file and face is
// opened once: later calls return the same Font, on its own atlas, packed, so that every Text of
// the font shares it. A name found is not looked up again. Null, with a warning naming what was looked for, when no such font opens.
osg::ref_ptr<Font> readFontFile(const std::string& name, unsigned int faceIndex = 0);

// readFontFile("DejaVuSans.ttf"): what a Text draws with when no font is set (null, warned once,
// when the shipped font is not installed).
Font* getDefaultFont();

} // namespace osgSlug
