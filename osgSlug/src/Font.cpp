#include "osgSlug/Font.hpp"

#include <limits>
#include <map>
#include <stdexcept>

#include <hb-ft.h>
#include <hb.h>
#include <slughorn/freetype.hpp>
#include <slughorn/utf8.hpp>

namespace osgSlug {

namespace {

constexpr uint32_t NO_CODEPOINT = std::numeric_limits<uint32_t>::max();

constexpr uint32_t ASCII_FIRST = 32;
constexpr uint32_t ASCII_LAST = 126;

// HarfBuzz positions per font unit (26.6 fixed point).
constexpr int POSITION_UNITS_PER_FONT_UNIT = 64;

// Shapes `buffer` (its text and segment properties set) and reads the glyphs out in ems.
std::vector<Font::ShapedGlyph> shapeBuffer(hb_font_t* font, FT_Face face, hb_buffer_t* buffer, bool kerning) {
	const hb_feature_t noKerning{HB_TAG('k', 'e', 'r', 'n'), 0, HB_FEATURE_GLOBAL_START, HB_FEATURE_GLOBAL_END};

	hb_shape(font, buffer, kerning ? nullptr : &noKerning, kerning ? 0 : 1);

	unsigned int count = 0;
	const hb_glyph_info_t* infos = hb_buffer_get_glyph_infos(buffer, &count);
	const hb_glyph_position_t* positions = hb_buffer_get_glyph_positions(buffer, &count);
	const double unitsPerEm = double(face->units_per_EM) * POSITION_UNITS_PER_FONT_UNIT;
	std::vector<Font::ShapedGlyph> glyphs;

	glyphs.reserve(count);

	for(unsigned int i = 0; i < count; i++) {
		const hb_glyph_position_t& p = positions[i];

		glyphs.push_back({infos[i].codepoint, infos[i].cluster, p.x_advance / unitsPerEm, p.y_advance / unitsPerEm, p.x_offset / unitsPerEm,
			p.y_offset / unitsPerEm});
	}

	return glyphs;
}

// A buffer that destroys itself.
struct Buffer {
	hb_buffer_t* buffer = hb_buffer_create();

	Buffer() = default;
	Buffer(const Buffer&) = delete;
	Buffer& operator=(const Buffer&) = delete;
	~Buffer() { hb_buffer_destroy(buffer); }
};

} // namespace

// The FreeType face, its HarfBuzz font, and each glyph's lowest codepoint.
struct Font::Face {
	FT_Library library = nullptr;
	FT_Face face = nullptr;
	hb_font_t* font = nullptr;
	std::vector<uint32_t> codepointOfGlyph;

	explicit Face(const std::string& path) {
		if(FT_Init_FreeType(&library)) throw std::runtime_error("osgSlug::Font: cannot initialize FreeType");

		if(const FT_Error error = FT_New_Face(library, path.c_str(), 0, &face)) {
			FT_Done_FreeType(library);

			throw std::runtime_error("osgSlug::Font: cannot open font '" + path + "': FreeType error " + std::to_string(error));
		}

		codepointOfGlyph.assign(std::size_t(face->num_glyphs), NO_CODEPOINT);

		FT_UInt index = 0;

		for(FT_ULong c = FT_Get_First_Char(face, &index); index != 0; c = FT_Get_Next_Char(face, c, &index)) {
			if(index < codepointOfGlyph.size() && c < codepointOfGlyph[index]) codepointOfGlyph[index] = uint32_t(c);
		}

		// One pixel per font unit, unhinted: hb-ft's advances (26.6 pixels) and HarfBuzz's own
		// scaled GPOS values are then both font units times 64, exactly.
		const auto unitsPerEm = int(face->units_per_EM);

		if(FT_IS_SCALABLE(face)) FT_Set_Char_Size(face, 0, FT_F26Dot6(unitsPerEm) * 64, 72, 72);

		font = hb_ft_font_create_referenced(face);
		hb_ft_font_set_load_flags(font, FT_LOAD_DEFAULT | FT_LOAD_NO_HINTING);
		hb_font_set_scale(font, unitsPerEm * POSITION_UNITS_PER_FONT_UNIT, unitsPerEm * POSITION_UNITS_PER_FONT_UNIT);
	}

	~Face() {
		hb_font_destroy(font);
		FT_Done_Face(face);
		FT_Done_FreeType(library);
	}

	Face(const Face&) = delete;
	Face& operator=(const Face&) = delete;
};

Font::Font(const std::string& path, Atlas* atlas, uint32_t keyOffset): _path(path), _atlas(atlas), _keyOffset(keyOffset) {
	if(!atlas) throw std::invalid_argument("osgSlug::Font: null atlas for '" + path + "'");

	_face = std::make_unique<Face>(path);
	_metrics = slughorn::freetype::readFontMetrics(_face->face);
}

Font::~Font() = default;

slughorn::Key Font::codepointKey(uint32_t codepoint) const {
	if(codepoint > std::numeric_limits<uint32_t>::max() - _keyOffset)
		throw std::overflow_error("osgSlug::Font: key offset " + std::to_string(_keyOffset) + " + codepoint " + std::to_string(codepoint) + " exceeds 32 bits");

	return slughorn::Key(_keyOffset + codepoint);
}

slughorn::Key Font::glyphKey(uint32_t glyphIndex) const {
	const std::vector<uint32_t>& codepoints = _face->codepointOfGlyph;

	if(glyphIndex < codepoints.size() && codepoints[glyphIndex] != NO_CODEPOINT) return codepointKey(codepoints[glyphIndex]);

	return slughorn::Key("gid:" + std::to_string(_keyOffset) + ":" + std::to_string(glyphIndex));
}

std::size_t Font::load() {
	std::vector<uint32_t> ascii;

	for(uint32_t c = ASCII_FIRST; c <= ASCII_LAST; c++) ascii.push_back(c);

	return load(ascii);
}

std::size_t Font::load(const std::vector<uint32_t>& codepoints) {
	std::vector<slughorn::freetype::IndexedGlyph> glyphs;

	for(const uint32_t c : codepoints) {
		const FT_UInt index = FT_Get_Char_Index(_face->face, c);

		if(index == 0) {
			if(_config.log) _config.log(slughorn::LOG_NOTICE, "osgSlug::Font: '" + _path + "' has no glyph for " + slughorn::Key(c).str() + "; skipped");
			continue;
		}

		glyphs.push_back({index, codepointKey(c)});
	}

	return slughorn::freetype::loadGlyphIndices(_face->face, glyphs, *_atlas, _config);
}

std::size_t Font::loadText(std::string_view utf8, Direction direction) {
	std::vector<slughorn::freetype::IndexedGlyph> glyphs;
	slughorn::text::LayoutOptions options;

	options.direction = direction;

	// As Text lays it out; both kerning settings select the same glyphs.
	for(const slughorn::text::Line& line : layout(utf8, options).lines) {
		for(const slughorn::text::PlacedGlyph& g : line.glyphs) glyphs.push_back({g.glyphIndex, glyphKey(g.glyphIndex)});
	}

	return slughorn::freetype::loadGlyphIndices(_face->face, glyphs, *_atlas, _config);
}

std::size_t Font::loadColor(const std::vector<uint32_t>& codepoints) {
	if(_keyOffset != 0)
		throw std::logic_error("osgSlug::Font::loadColor: '" + _path + "' has key offset " + std::to_string(_keyOffset) + "; color glyphs need offset 0");

	std::map<uint32_t, slughorn::CompositeShape> composites;
	FT_Color* palette = nullptr;

	if(FT_Palette_Select(_face->face, 0, &palette) != 0) palette = nullptr;

	return slughorn::freetype::loadColorGlyphs(_face->face, codepoints, palette, *_atlas, composites, _config);
}

std::vector<Font::ShapedGlyph> Font::shape(std::string_view utf8, bool kerning, Direction direction) const {
	slughorn::decodeUtf8(utf8);

	Buffer b;

	hb_buffer_add_utf8(b.buffer, utf8.data(), int(utf8.size()), 0, int(utf8.size()));
	hb_buffer_guess_segment_properties(b.buffer);

	if(direction == Direction::LeftToRight) hb_buffer_set_direction(b.buffer, HB_DIRECTION_LTR);
	else if(direction == Direction::RightToLeft) hb_buffer_set_direction(b.buffer, HB_DIRECTION_RTL);

	return shapeBuffer(_face->font, _face->face, b.buffer, kerning);
}

namespace {

// The layout's shaper: each run shaped by HarfBuzz with its direction and script, in its
// line's context (so Arabic joins across run boundaries within the line).
class HarfBuzzShaper: public slughorn::text::Shaper {
public:
	HarfBuzzShaper(hb_font_t* font, FT_Face face, bool kerning): _font(font), _face(face), _kerning(kerning) {}

	uint32_t script(uint32_t codepoint) const override {
		return uint32_t(hb_unicode_script(hb_unicode_funcs_get_default(), codepoint));
	}

	std::vector<slughorn::text::ShapedGlyph> shape(std::string_view context, const slughorn::text::Run& run) const override {
		Buffer b;

		hb_buffer_add_utf8(b.buffer, context.data(), int(context.size()), unsigned(run.begin), int(run.end - run.begin));
		hb_buffer_set_direction(b.buffer, run.direction == slughorn::text::Direction::RightToLeft ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
		hb_buffer_set_script(b.buffer, hb_script_t(run.script));
		hb_buffer_guess_segment_properties(b.buffer);

		return shapeBuffer(_font, _face, b.buffer, _kerning);
	}

private:
	hb_font_t* _font;
	FT_Face _face;
	bool _kerning;
};

} // namespace

slughorn::text::Layout Font::layout(std::string_view utf8, const slughorn::text::LayoutOptions& options, bool kerning) const {
	return slughorn::text::layout(utf8, HarfBuzzShaper(_face->font, _face->face, kerning), options);
}

} // namespace osgSlug
