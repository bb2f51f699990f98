#pragma once

// A run of UTF-8 text drawn from an osgSlug::Font's glyphs, laid out by slughorn::text::layout:
// paragraphs at '\n', the Unicode bidi algorithm (mixed directions in FriBiDi's order), runs
// itemized by script and HarfBuzz-shaped (kerning, ligatures, Arabic joining), wrapped at the
// maximum width at the Unicode line-breaking opportunities, lines spaced by the font's line
// height, aligned and anchored with Canvas::text's arithmetic (slughorn::canvas::textAlignShift,
// textAnchorRise) around the object-space origin. The first line's baseline is the anchored one.
//
// Each glyph is one layer (key Font::glyphKey, transform = pen position, scale = font size); a
// color glyph (Font::loadColor) expands into its composite's layers. setText() and the setters
// rebuild the layout; when the layer count is unchanged only the layers that differ are
// rewritten and uploaded, otherwise the drawable recompiles into buffers of the new size; either
// way the Text becomes DYNAMIC, so OSG finishes drawing it before the next update as
// DrawThreadPerContext needs (set STATIC yourself for text that no longer changes). The atlas
// state is Atlas::getSharedStateSet()'s, merged by reference at each (re)compile: flags
// such as setTextMode() go on a parent or on the Text's own StateSet. Before the atlas is packed
// only the layout is built; the first setter call after packTextures() compiles. A Text draws
// through either drawable path (setDrawPath; SSBO by default, GL3 on contexts without GL 4.3).

#include <string>
#include <vector>

#include <slughorn/canvas.hpp>

#include "Font.hpp"
#include "ShapeDrawable.hpp"

namespace osgSlug {

class Text: public ShapeDrawable {
public:
	// Pen snapping in object units (user guide 16.2.4; object units = pixels in a 2D ortho
	// view): None, Round (round(x)), HalfPixel (floor(x) + 0.5). The default comes from
	// OSGSLUG_TEXT_PIXEL_ALIGN (0, 1 or "true", 2).
	enum class PixelAlign : uint8_t { None = 0, Round = 1, HalfPixel = 2 };

	static PixelAlign pixelAlignFromEnvironment();

	Text();
	explicit Text(Font* font);
	Text(const Text& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);

	META_Object(osgSlug, Text)

	// Each setter re-lays the text out (once the font's atlas is packed, the GPU side too).
	void setFont(Font* font);
	Font* getFont() const { return _font.get(); }

	// The em size in object units; throws std::invalid_argument unless finite and > 0.
	void setFontSize(slughorn::slug_t size);
	slughorn::slug_t getFontSize() const { return _fontSize; }

	// Malformed UTF-8 is drawn as U+FFFD (one per bad byte), with a warning naming the first
	// bad byte's offset; getText() returns the repaired text.
	void setText(const std::string& utf8);
	const std::string& getText() const { return _text; }

	// The color of every glyph without a range color.
	void setColor(const slughorn::Color& color);
	const slughorn::Color& getColor() const { return _color; }
	// Glyphs whose cluster starts in the UTF-8 byte range [begin, end) take `color`; later
	// ranges win.
	void addColorRange(std::size_t begin, std::size_t end, const slughorn::Color& color);
	void clearColorRanges();

	void setAlignment(slughorn::canvas::TextAlignX alignment);
	slughorn::canvas::TextAlignX getAlignment() const { return _alignment; }
	void setAnchor(slughorn::canvas::TextAnchorY anchor);
	slughorn::canvas::TextAnchorY getAnchor() const { return _anchor; }
	// Lines wrap to fit this width in object units (as osgText's); 0 or less: no wrapping.
	// Throws std::invalid_argument for NaN.
	void setMaximumWidth(float maximumWidth);
	float getMaximumWidth() const { return _maximumWidth; }

	void setKerning(bool kerning);
	bool getKerning() const { return _kerning; }
	// The paragraphs' base direction (Auto: from each one's first strong character).
	void setDirection(Font::Direction direction);
	Font::Direction getDirection() const { return _direction; }
	void setPixelAlign(PixelAlign mode);
	PixelAlign getPixelAlign() const { return _pixelAlign; }

	// Each line's total advance in object units, as aligned.
	const std::vector<double>& getLineAdvances() const { return _lineAdvances; }

protected:
	~Text() override = default;

private:
	struct ColorRange {
		std::size_t begin;
		std::size_t end;
		slughorn::Color color;
	};

	void layout();
	slughorn::CompositeShape buildComposite();
	slughorn::Color colorOf(std::size_t cluster) const;
	double snapped(double x) const;
	void apply(slughorn::CompositeShape&& composite);

	osg::ref_ptr<Font> _font;
	std::string _text;
	slughorn::slug_t _fontSize = 1;
	slughorn::Color _color{1, 1, 1, 1};
	std::vector<ColorRange> _colorRanges;
	slughorn::canvas::TextAlignX _alignment = slughorn::canvas::TextAlignX::Left;
	slughorn::canvas::TextAnchorY _anchor = slughorn::canvas::TextAnchorY::Baseline;
	bool _kerning = true;
	Font::Direction _direction = Font::Direction::Auto;
	float _maximumWidth = 0;
	PixelAlign _pixelAlign;
	std::vector<double> _lineAdvances;
};

} // namespace osgSlug
