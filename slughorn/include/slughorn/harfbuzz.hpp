#pragma once

// The HarfBuzz backend: shaping over a FreeType face for slughorn::text::layout (kerning,
// ligatures, Arabic joining, marks). Positions are in ems, from the unhinted outlines in font
// units, so they match the glyphs the FreeType backend loads. HarfBuzz stays out of this header;
// link the slughorn library built with SLUGHORN_HARFBUZZ (src/backends/harfbuzz.cpp).

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "text_layout.hpp"

namespace slughorn::harfbuzz {

class Shaper: public text::Shaper {
public:
	// Shapes with `face`, which must outlive the shaper; sets its character size to one pixel
	// per font unit (what HarfBuzz's FreeType advances are read at). `kerning = false` turns the
	// kern feature off.
	explicit Shaper(FT_Face face, bool kerning = true);
	~Shaper() override;

	Shaper(const Shaper&) = delete;
	Shaper& operator=(const Shaper&) = delete;

	bool getKerning() const noexcept { return _kerning; }

	// OpenType features for every run, as hb-view's --features takes them: a comma-separated
	// list of HarfBuzz feature strings ("liga", "-kern", "smcp=1", "aalt[3:5]=2"), applied after
	// the kerning switch; an empty list clears them. Throws std::invalid_argument naming the
	// first entry HarfBuzz cannot read.
	void setFeatures(std::string_view list);

	// Fonts for the characters this one lacks: each character takes the first of this font and
	// then `fallbacks` that has a glyph for it (marks and format characters stay with the
	// character before them), and each stretch of one font is shaped with that font (its glyphs'
	// ShapedGlyph::font = 1 + its place in `fallbacks`). Characters no font has stay with this one
	// (its .notdef). The shapers must outlive this one.
	void setFallbacks(std::vector<const Shaper*> fallbacks);
	const std::vector<const Shaper*>& getFallbacks() const noexcept { return _fallbacks; }

	// True when the font has a glyph for `codepoint`.
	bool hasGlyph(uint32_t codepoint) const;

	// HarfBuzz's script of `codepoint` (text::SCRIPT_COMMON for spaces, digits, punctuation).
	uint32_t script(uint32_t codepoint) const override;

	// `run` of `context` shaped with its direction and script, in the context of its line.
	std::vector<text::ShapedGlyph> shape(std::string_view context, const text::Run& run) const override;

	// UTF-8 text shaped as one run, its script and (for Auto) direction guessed from its first
	// characters. Throws std::invalid_argument for invalid UTF-8.
	std::vector<text::ShapedGlyph> shapeLine(std::string_view utf8, text::Direction direction = text::Direction::Auto) const;

private:
	struct Font;

	// `run` of `context` shaped with this font alone.
	std::vector<text::ShapedGlyph> shapeOwn(std::string_view context, const text::Run& run) const;

	std::unique_ptr<Font> _font;
	bool _kerning;
	std::vector<const Shaper*> _fallbacks;
};

} // namespace slughorn::harfbuzz
