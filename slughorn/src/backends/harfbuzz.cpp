#include "slughorn/harfbuzz.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <hb-ft.h>
#include <hb.h>

#include "slughorn/utf8.hpp"

namespace slughorn::harfbuzz {

namespace {

// HarfBuzz positions per font unit (26.6 fixed point).
constexpr int POSITION_UNITS_PER_FONT_UNIT = 64;

// A buffer that destroys itself.
struct Buffer {
	hb_buffer_t* buffer = hb_buffer_create();

	Buffer() = default;
	Buffer(const Buffer&) = delete;
	Buffer& operator=(const Buffer&) = delete;
	~Buffer() { hb_buffer_destroy(buffer); }
};

} // namespace

// The HarfBuzz font over the face, scaled to font units.
struct Shaper::Font {
	hb_font_t* font = nullptr;
	// For vertical runs: HarfBuzz's own OpenType functions over the same face, which read vmtx
	// and VORG and, where the font has none, synthesize vertical advances and origins from its
	// ascender and descender (FreeType's synthesized advance, which hb-ft reads, is one em for
	// every glyph).
	hb_font_t* vertical = nullptr;
	double positionsPerEm = 1;
	std::vector<hb_feature_t> features; // setFeatures(), after the kerning switch

	explicit Font(FT_Face face) {
		const auto unitsPerEm = int(face->units_per_EM);

		// One pixel per font unit, unhinted: hb-ft's advances (26.6 pixels) and HarfBuzz's own
		// scaled GPOS values are then both font units times 64, exactly.
		if(FT_IS_SCALABLE(face)) FT_Set_Char_Size(face, 0, FT_F26Dot6(unitsPerEm) * 64, 72, 72);

		font = hb_ft_font_create_referenced(face);
		hb_ft_font_set_load_flags(font, FT_LOAD_DEFAULT | FT_LOAD_NO_HINTING);
		hb_font_set_scale(font, unitsPerEm * POSITION_UNITS_PER_FONT_UNIT, unitsPerEm * POSITION_UNITS_PER_FONT_UNIT);
		positionsPerEm = double(unitsPerEm) * POSITION_UNITS_PER_FONT_UNIT;

		hb_face_t* verticalFace = hb_ft_face_create_referenced(face);

		vertical = hb_font_create(verticalFace);
		hb_face_destroy(verticalFace);
		hb_font_set_scale(vertical, unitsPerEm * POSITION_UNITS_PER_FONT_UNIT, unitsPerEm * POSITION_UNITS_PER_FONT_UNIT);
	}

	~Font() {
		hb_font_destroy(vertical);
		hb_font_destroy(font);
	}

	Font(const Font&) = delete;
	Font& operator=(const Font&) = delete;

	// Shapes `buffer` (its text and segment properties set) and reads the glyphs out in ems.
	std::vector<text::ShapedGlyph> shape(hb_buffer_t* buffer, bool kerning) const {
		std::vector<hb_feature_t> all;
		hb_font_t* shaping = HB_DIRECTION_IS_VERTICAL(hb_buffer_get_direction(buffer)) ? vertical : font;

		if(!kerning) all.push_back({HB_TAG('k', 'e', 'r', 'n'), 0, HB_FEATURE_GLOBAL_START, HB_FEATURE_GLOBAL_END});

		all.insert(all.end(), features.begin(), features.end());
		hb_shape(shaping, buffer, all.data(), unsigned(all.size()));

		unsigned int count = 0;
		const hb_glyph_info_t* infos = hb_buffer_get_glyph_infos(buffer, &count);
		const hb_glyph_position_t* positions = hb_buffer_get_glyph_positions(buffer, &count);
		std::vector<text::ShapedGlyph> glyphs;

		glyphs.reserve(count);

		for(unsigned int i = 0; i < count; i++) {
			const hb_glyph_position_t& p = positions[i];

			glyphs.push_back({infos[i].codepoint, infos[i].cluster, p.x_advance / positionsPerEm, p.y_advance / positionsPerEm,
				p.x_offset / positionsPerEm, p.y_offset / positionsPerEm, 0});
		}

		return glyphs;
	}
};

Shaper::Shaper(FT_Face face, bool kerning): _font(std::make_unique<Font>(face)), _kerning(kerning) {}

Shaper::~Shaper() = default;

uint32_t Shaper::script(uint32_t codepoint) const {
	return uint32_t(hb_unicode_script(hb_unicode_funcs_get_default(), codepoint));
}

void Shaper::setFeatures(std::string_view list) {
	std::vector<hb_feature_t> features;

	for(std::size_t begin = 0; begin < list.size();) {
		const std::size_t comma = std::min(list.find(',', begin), list.size());
		const std::string_view entry = list.substr(begin, comma - begin);
		hb_feature_t feature{};

		if(!hb_feature_from_string(entry.data(), int(entry.size()), &feature))
			throw std::invalid_argument("harfbuzz::Shaper: '" + std::string(entry) + "' is no OpenType feature (liga, -kern, smcp=1, ...)");

		features.push_back(feature);
		begin = comma + 1;
	}

	_font->features = std::move(features);
}

void Shaper::setFallbacks(std::vector<const Shaper*> fallbacks) {
	_fallbacks = std::move(fallbacks);
}

bool Shaper::hasGlyph(uint32_t codepoint) const {
	hb_codepoint_t glyph = 0;

	return hb_font_get_nominal_glyph(_font->font, codepoint, &glyph) && glyph != 0;
}

std::vector<text::ShapedGlyph> Shaper::shape(std::string_view context, const text::Run& run) const {
	if(_fallbacks.empty()) return shapeOwn(context, run);

	// Each character's font: the first that has it (0 this one, k the k-th fallback).
	const std::vector<uint32_t> codepoints = decodeUtf8(context.substr(run.begin, run.end - run.begin));
	std::vector<uint32_t> fontOf(codepoints.size(), 0);

	for(std::size_t i = 0; i < codepoints.size(); i++) {
		const auto category = hb_unicode_general_category(hb_unicode_funcs_get_default(), codepoints[i]);
		const bool joins = category == HB_UNICODE_GENERAL_CATEGORY_NON_SPACING_MARK || category == HB_UNICODE_GENERAL_CATEGORY_ENCLOSING_MARK ||
			category == HB_UNICODE_GENERAL_CATEGORY_SPACING_MARK || category == HB_UNICODE_GENERAL_CATEGORY_FORMAT;

		if(joins && i > 0) {
			fontOf[i] = fontOf[i - 1];
			continue;
		}

		for(std::size_t f = 0; f <= _fallbacks.size(); f++) {
			if((f == 0 ? this : _fallbacks[f - 1])->hasGlyph(codepoints[i])) {
				fontOf[i] = uint32_t(f);
				break;
			}
		}
	}

	// Stretches of one font, shaped by it, in visual order (a right-to-left run's last first).
	std::vector<std::vector<text::ShapedGlyph>> stretches;
	std::size_t byte = run.begin;

	for(std::size_t i = 0; i < codepoints.size();) {
		std::size_t end = i;
		std::size_t endByte = byte;

		while(end < codepoints.size() && fontOf[end] == fontOf[i]) endByte += utf8Length(codepoints[end++]);

		const Shaper& shaper = fontOf[i] == 0 ? *this : *_fallbacks[fontOf[i] - 1];
		std::vector<text::ShapedGlyph> glyphs = shaper.shapeOwn(context, {byte, endByte, run.direction, run.script, run.vertical});

		for(text::ShapedGlyph& g : glyphs) g.font = fontOf[i];

		stretches.push_back(std::move(glyphs));
		i = end;
		byte = endByte;
	}

	if(run.direction == text::Direction::RightToLeft && !run.vertical) std::reverse(stretches.begin(), stretches.end());

	std::vector<text::ShapedGlyph> glyphs;

	for(std::vector<text::ShapedGlyph>& stretch : stretches) glyphs.insert(glyphs.end(), stretch.begin(), stretch.end());

	return glyphs;
}

std::vector<text::ShapedGlyph> Shaper::shapeOwn(std::string_view context, const text::Run& run) const {
	Buffer b;

	hb_buffer_add_utf8(b.buffer, context.data(), int(context.size()), unsigned(run.begin), int(run.end - run.begin));
	// Vertical: HarfBuzz's vertical advances and origins (the font's vmtx / VORG, or synthesized
	// from its ascender and descender where it has none).
	hb_buffer_set_direction(b.buffer, run.vertical ? HB_DIRECTION_TTB : run.direction == text::Direction::RightToLeft ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
	hb_buffer_set_script(b.buffer, hb_script_t(run.script));
	hb_buffer_guess_segment_properties(b.buffer);

	return _font->shape(b.buffer, _kerning);
}

std::vector<text::ShapedGlyph> Shaper::shapeLine(std::string_view utf8, text::Direction direction) const {
	decodeUtf8(utf8);

	Buffer b;

	hb_buffer_add_utf8(b.buffer, utf8.data(), int(utf8.size()), 0, int(utf8.size()));
	hb_buffer_guess_segment_properties(b.buffer);

	if(direction == text::Direction::LeftToRight) hb_buffer_set_direction(b.buffer, HB_DIRECTION_LTR);
	else if(direction == text::Direction::RightToLeft) hb_buffer_set_direction(b.buffer, HB_DIRECTION_RTL);

	return _font->shape(b.buffer, _kerning);
}

} // namespace slughorn::harfbuzz
