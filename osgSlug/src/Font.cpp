#include "osgSlug/Font.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <unordered_set>

#include <slughorn/exact_coverage.hpp>
#include <slughorn/freetype.hpp>
#include <slughorn/harfbuzz.hpp>
#include <slughorn/path.hpp>

namespace osgSlug {

namespace {

constexpr uint32_t ASCII_FIRST = 32;
constexpr uint32_t ASCII_LAST = 126;

// The glyphs of `codepoints` under the font's keys (codepoints the face lacks are logged, skipped).
std::vector<slughorn::freetype::IndexedGlyph> glyphsOf(const Font& font, FT_Face face, const std::vector<uint32_t>& codepoints) {
	const slughorn::LogCallback& log = font.loadConfig().log;
	std::vector<slughorn::freetype::IndexedGlyph> glyphs;

	for(const uint32_t c : codepoints) {
		const FT_UInt index = FT_Get_Char_Index(face, c);

		if(index == 0) {
			if(log) log(slughorn::LOG_NOTICE, "osgSlug::Font: '" + font.path() + "' has no glyph for " + slughorn::Key(c).str() + "; skipped");
			continue;
		}

		glyphs.push_back({index, font.codepointKey(c)});
	}

	return glyphs;
}

// Loads `glyphs` of `face` without packing: a color font's as their color layers (first palette,
// `palette`) where they have them, the others as outlines, as Text draws them; returns how many
// it added.
std::size_t loadColoredOrOutlines(FT_Face face, const FT_Color* palette, std::vector<slughorn::freetype::IndexedGlyph> glyphs, Atlas& atlas,
	const slughorn::freetype::LoadConfig& config) {
	std::size_t added = 0;

	if(FT_HAS_COLOR(face)) {
		std::vector<slughorn::freetype::IndexedGlyph> outlines;

		added += slughorn::freetype::loadColorGlyphIndices(face, glyphs, palette, atlas, &outlines, config);
		glyphs = std::move(outlines);
	}

	return added + slughorn::freetype::loadGlyphIndices(face, glyphs, atlas, config);
}

// `shape` grown by `distance` ems: its contours' stroke 2 * distance wide (round joins: the
// exact offset, to the stroker's tolerance) and the shape itself, all wound as its outer
// contours are, so that the nonzero rule fills their union. Empty when the stroke draws nothing.
slughorn::Curves outlineOf(const slughorn::Atlas& atlas, const slughorn::Shape& shape, slughorn::slug_t distance) {
	slughorn::canvas::Path path;

	for(const slughorn::Curves& contour : atlas.getShapeContours(shape.key)) {
		path.moveTo(contour.front().x1, contour.front().y1);

		for(const slughorn::Curve& c : contour) path.quadTo(c.x2, c.y2, c.x3, c.y3);

		path.closePath();
	}

	path.setLineJoin(slughorn::canvas::LineJoin::Round);

	// The stroke winds counter-clockwise unless told otherwise; a clockwise glyph (TrueType's
	// outer contours) needs clockwise strokes, or they would cancel its fill.
	if(!path.strokePath(slughorn::cv(2.0 * double(distance)), slughorn::exact::signedArea(shape.curves) < 0)) return {};

	slughorn::Curves curves = path.toCurves();

	curves.insert(curves.end(), shape.curves.begin(), shape.curves.end());

	return curves;
}

} // namespace

// The FreeType face, its shapers (kerning on, off) and its glyphs' keys.
struct Font::Face {
	FT_Library library = nullptr;
	FT_Face face = nullptr;
	std::optional<slughorn::freetype::GlyphKeys> keys; // set once the face is open
	std::unique_ptr<slughorn::harfbuzz::Shaper> kerned;
	std::unique_ptr<slughorn::harfbuzz::Shaper> unkerned;

	Face(const std::string& path, unsigned int faceIndex, uint32_t keyOffset) {
		if(FT_Init_FreeType(&library)) throw std::runtime_error("osgSlug::Font: cannot initialize FreeType");

		if(const FT_Error error = FT_New_Face(library, path.c_str(), FT_Long(faceIndex), &face)) {
			FT_Done_FreeType(library);

			throw std::runtime_error("osgSlug::Font: cannot open font '" + path + "': FreeType error " + std::to_string(error));
		}

		keys.emplace(face, keyOffset);
		kerned = std::make_unique<slughorn::harfbuzz::Shaper>(face, true);
		unkerned = std::make_unique<slughorn::harfbuzz::Shaper>(face, false);
	}

	~Face() {
		kerned.reset();
		unkerned.reset();
		FT_Done_Face(face);
		FT_Done_FreeType(library);
	}

	Face(const Face&) = delete;
	Face& operator=(const Face&) = delete;

	const slughorn::harfbuzz::Shaper& shaper(bool kerning) const { return kerning ? *kerned : *unkerned; }
	slughorn::harfbuzz::Shaper& shaper(bool kerning) { return kerning ? *kerned : *unkerned; }

	// The first palette (null: none, every palette color white).
	const FT_Color* palette() const {
		FT_Color* colors = nullptr;

		return FT_Palette_Select(face, 0, &colors) == 0 ? colors : nullptr;
	}
};

Font::Font(const std::string& path, Atlas* atlas, uint32_t keyOffset, unsigned int faceIndex):
_path(path), _faceIndex(faceIndex), _atlas(atlas), _keyOffset(keyOffset) {
	if(!atlas) throw std::invalid_argument("osgSlug::Font: null atlas for '" + path + "'");

	_face = std::make_unique<Face>(path, faceIndex, keyOffset);
	_metrics = slughorn::freetype::readFontMetrics(_face->face);
}

Font::~Font() = default;

slughorn::Key Font::codepointKey(uint32_t codepoint) const {
	return _face->keys->codepointKey(codepoint);
}

slughorn::Key Font::glyphKey(uint32_t glyphIndex) const {
	return _face->keys->glyphKey(glyphIndex);
}

std::size_t Font::load() {
	std::vector<uint32_t> ascii;

	for(uint32_t c = ASCII_FIRST; c <= ASCII_LAST; c++) ascii.push_back(c);

	return load(ascii);
}

std::size_t Font::packed(std::size_t added) {
	// A packed atlas is being drawn: its contexts upload the new glyphs at their next draw.
	if(added > 0 && _atlas->isPacked()) _atlas->packTextures();

	return added;
}

std::size_t Font::load(const std::vector<uint32_t>& codepoints) {
	return packed(loadColoredOrOutlines(_face->face, _face->palette(), glyphsOf(*this, _face->face, codepoints), *_atlas, _config));
}

std::size_t Font::loadText(std::string_view utf8, Direction direction) {
	slughorn::text::LayoutOptions options;

	options.direction = direction;

	// As Text lays it out; both kerning settings select the same glyphs.
	return loadGlyphs(layout(utf8, options));
}

std::size_t Font::loadGlyphs(const slughorn::text::Layout& laid) {
	// The glyphs the atlas lacks, per font (this one, then each fallback).
	std::vector<std::vector<uint32_t>> missing(1 + _fallbacks.size());
	std::unordered_set<slughorn::Key> seen;

	for(const slughorn::text::Line& line : laid.lines) {
		for(const slughorn::text::PlacedGlyph& g : line.glyphs) {
			const slughorn::Key key = glyphKey(g);

			if(seen.insert(key).second && !_atlas->getShape(key) && !_atlas->getComposite(key)) missing.at(g.font).push_back(g.glyphIndex);
		}
	}

	std::size_t added = 0;

	for(std::size_t f = 0; f < missing.size(); f++) {
		if(!missing[f].empty()) added += fontOf(uint32_t(f)).loadGlyphIndices(missing[f]);
	}

	return packed(added);
}

std::size_t Font::loadGlyphIndices(const std::vector<uint32_t>& glyphIndices) {
	std::vector<slughorn::freetype::IndexedGlyph> glyphs;

	for(const uint32_t index : glyphIndices) glyphs.push_back({index, glyphKey(index)});

	return loadColoredOrOutlines(_face->face, _face->palette(), std::move(glyphs), *_atlas, _config);
}

void Font::addFallback(Font* fallback) {
	const auto fail = [&](const std::string& why) { throw std::invalid_argument("osgSlug::Font::addFallback: '" + _path + "': " + why); };

	if(!fallback) fail("null fallback");
	if(fallback == this) fail("a font cannot be its own fallback");
	if(fallback->_atlas != _atlas) fail("fallback '" + fallback->_path + "' draws into another atlas; fallbacks share the font's atlas");

	for(const osg::ref_ptr<Font>& other : fallback->_fallbacks) {
		if(other == this) fail("'" + fallback->_path + "' already falls back to this font");
	}

	if(fallback->_keyOffset == _keyOffset) fail("fallback '" + fallback->_path + "' has this font's key offset " + std::to_string(_keyOffset));

	for(const osg::ref_ptr<Font>& other : _fallbacks) {
		if(other == fallback) fail("'" + fallback->_path + "' is already a fallback");
		if(other->_keyOffset == fallback->_keyOffset)
			fail("fallback '" + fallback->_path + "' has the key offset " + std::to_string(fallback->_keyOffset) + " of fallback '" + other->_path + "'");
	}

	_fallbacks.push_back(fallback);

	for(const bool kerning : {true, false}) {
		std::vector<const slughorn::harfbuzz::Shaper*> shapers;

		for(const osg::ref_ptr<Font>& f : _fallbacks) shapers.push_back(&f->_face->shaper(kerning));

		_face->shaper(kerning).setFallbacks(std::move(shapers));
	}
}

Font& Font::fontOf(uint32_t font) {
	return font == 0 ? *this : *_fallbacks.at(font - 1);
}

const Font& Font::fontOf(uint32_t font) const {
	return font == 0 ? *this : *_fallbacks.at(font - 1);
}

slughorn::Key Font::glyphKey(const slughorn::text::PlacedGlyph& glyph) const {
	return fontOf(glyph.font).glyphKey(glyph.glyphIndex);
}

slughorn::Key Font::outlineKey(const slughorn::Key& glyph, slughorn::slug_t distance) {
	char digits[32];
	const std::to_chars_result written = std::to_chars(digits, digits + sizeof(digits), distance);

	return slughorn::Key("outline:" + std::string(digits, written.ptr) + ":" + glyph.str());
}

std::size_t Font::loadOutlines(const std::vector<slughorn::Key>& glyphs, slughorn::slug_t distance) {
	if(!std::isfinite(distance) || !(distance > 0)) throw std::invalid_argument("osgSlug::Font::loadOutlines: the distance " + std::to_string(distance) + " must be finite and > 0");

	std::vector<std::pair<slughorn::Key, slughorn::Atlas::ShapeInfo>> outlines;
	std::unordered_set<slughorn::Key> seen;

	for(const slughorn::Key& glyph : glyphs) {
		const slughorn::Key key = outlineKey(glyph, distance);
		const slughorn::Shape* shape = _atlas->getShape(glyph);

		if(!shape || shape->curves.empty() || _atlas->getShape(key) || !seen.insert(key).second) continue;

		slughorn::Atlas::ShapeInfo info;

		// The glyph's em coordinates as they are (the metrics from the outline's extent): the
		// outline takes the glyph's layer transform.
		info.autoMetrics = false;
		info.curves = outlineOf(*_atlas, *shape, distance);

		if(_config.strategy) std::tie(info.splitsX, info.splitsY) = _config.strategy(info.curves);
		if(!info.curves.empty()) outlines.emplace_back(key, std::move(info));
	}

	std::size_t added = 0;

	for(const std::optional<slughorn::Transform>& transform : _atlas->addShapes(std::move(outlines))) added += transform.has_value();

	return packed(added);
}

std::size_t Font::loadColor(const std::vector<uint32_t>& codepoints) {
	std::vector<slughorn::freetype::IndexedGlyph> uncolored;
	const std::size_t added = slughorn::freetype::loadColorGlyphIndices(_face->face, glyphsOf(*this, _face->face, codepoints), _face->palette(), *_atlas, &uncolored, _config);

	for(const slughorn::freetype::IndexedGlyph& glyph : uncolored) {
		if(_config.log) _config.log(slughorn::LOG_NOTICE, "osgSlug::Font: '" + _path + "' has no color glyph for " + glyph.key.str() + "; skipped");
	}

	return packed(added);
}

std::vector<Font::ShapedGlyph> Font::shape(std::string_view utf8, bool kerning, Direction direction) const {
	return _face->shaper(kerning).shapeLine(utf8, direction);
}

slughorn::text::Layout Font::layout(std::string_view utf8, const slughorn::text::LayoutOptions& options, bool kerning) const {
	return slughorn::text::layout(utf8, _face->shaper(kerning), options);
}

} // namespace osgSlug
