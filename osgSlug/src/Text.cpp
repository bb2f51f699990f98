#include "osgSlug/Text.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include <osg/Notify>
#include <slughorn/utf8.hpp>

namespace osgSlug {

Text::PixelAlign Text::pixelAlignFromEnvironment() {
	const char* value = std::getenv("OSGSLUG_TEXT_PIXEL_ALIGN");
	const std::string_view mode = value ? value : "";

	if(mode == "1" || mode == "true") return PixelAlign::Round;
	if(mode == "2") return PixelAlign::HalfPixel;

	return PixelAlign::None;
}

Text::Text(): _pixelAlign(pixelAlignFromEnvironment()) {}

Text::Text(Font* font): Text() {
	setFont(font);
}

Text::Text(const Text& other, const osg::CopyOp& copyop):
ShapeDrawable(other, copyop), _font(other._font), _text(other._text), _fontSize(other._fontSize), _color(other._color),
_colorRanges(other._colorRanges), _alignment(other._alignment), _anchor(other._anchor), _kerning(other._kerning),
_direction(other._direction), _maximumWidth(other._maximumWidth), _pixelAlign(other._pixelAlign), _lineAdvances(other._lineAdvances) {}

void Text::setFont(Font* font) {
	_font = font;
	setAtlas(font ? font->getAtlas() : nullptr);
	layout();
}

void Text::setFontSize(slughorn::slug_t size) {
	if(!std::isfinite(size) || !(size > 0)) throw std::invalid_argument("osgSlug::Text::setFontSize: " + std::to_string(size) + " must be finite and > 0");

	_fontSize = size;
	layout();
}

void Text::setText(const std::string& utf8) {
	slughorn::Utf8Repair repaired = slughorn::repairUtf8(utf8);

	if(!repaired.replacedAt.empty()) {
		OSG_WARN << "osgSlug::Text::setText: malformed UTF-8 at byte " << repaired.replacedAt.front();

		if(repaired.replacedAt.size() > 1) OSG_WARN << " (and " << repaired.replacedAt.size() - 1 << " more bytes)";

		OSG_WARN << " replaced by U+FFFD" << std::endl;
	}

	_text = std::move(repaired.text);
	layout();
}

void Text::setColor(const slughorn::Color& color) {
	_color = color;
	layout();
}

void Text::addColorRange(std::size_t begin, std::size_t end, const slughorn::Color& color) {
	_colorRanges.push_back({begin, end, color});
	layout();
}

void Text::clearColorRanges() {
	_colorRanges.clear();
	layout();
}

void Text::setAlignment(slughorn::canvas::TextAlignX alignment) {
	_alignment = alignment;
	layout();
}

void Text::setAnchor(slughorn::canvas::TextAnchorY anchor) {
	_anchor = anchor;
	layout();
}

void Text::setMaximumWidth(float maximumWidth) {
	if(std::isnan(maximumWidth)) throw std::invalid_argument("osgSlug::Text::setMaximumWidth: NaN");

	_maximumWidth = maximumWidth;
	layout();
}

void Text::setKerning(bool kerning) {
	_kerning = kerning;
	layout();
}

void Text::setDirection(Font::Direction direction) {
	_direction = direction;
	layout();
}

void Text::setPixelAlign(PixelAlign mode) {
	_pixelAlign = mode;
	layout();
}

slughorn::Color Text::colorOf(std::size_t cluster) const {
	for(auto range = _colorRanges.rbegin(); range != _colorRanges.rend(); ++range) {
		if(cluster >= range->begin && cluster < range->end) return range->color;
	}

	return _color;
}

double Text::snapped(double x) const {
	switch(_pixelAlign) {
	case PixelAlign::None: return x;
	case PixelAlign::Round: return std::round(x);
	case PixelAlign::HalfPixel: return std::floor(x) + 0.5;
	}

	return x;
}

slughorn::CompositeShape Text::buildComposite() {
	slughorn::CompositeShape composite;
	const Atlas& atlas = *_font->getAtlas();
	const slughorn::FontMetrics& metrics = _font->metrics();
	const double size = double(_fontSize);
	const double rise = -slughorn::canvas::textAnchorRise(metrics, _anchor) * size;
	slughorn::text::LayoutOptions options;

	options.direction = _direction;
	options.maximumWidth = _maximumWidth > 0 ? double(_maximumWidth) / size : 0.0;
	options.lineHeight = double(metrics.lineHeightRatio());
	options.align = _alignment;

	const slughorn::text::Layout laid = _font->layout(_text, options, _kerning);

	// Glyphs on demand: those the layout draws and the atlas lacks load (and, in a packed atlas,
	// pack) now. A full atlas leaves them out, said once per setter call: a frame callback that
	// sets text must not throw.
	try {
		_font->loadGlyphs(laid);
	} catch(const std::exception& error) {
		OSG_WARN << "osgSlug::Text: glyphs of '" << _text << "' could not be loaded: " << error.what() << std::endl;
	}

	_lineAdvances.clear();

	for(const slughorn::text::Line& line : laid.lines) {
		_lineAdvances.push_back(line.advance * size);

		for(const slughorn::text::PlacedGlyph& g : line.glyphs) {
			const slughorn::Key key = _font->glyphKey(g.glyphIndex);
			const double x = snapped(g.x * size) + g.xOffset * size;
			const double y = rise + (g.y + g.yOffset) * size;

			// A color glyph draws its composite's layers; anything else (missing keys included,
			// which compile() reports) one layer.
			if(const slughorn::CompositeShape* glyph = atlas.getComposite(key)) {
				for(slughorn::Layer layer : glyph->layers) {
					layer.transform.x = slughorn::cv(x + double(layer.transform.x) * size);
					layer.transform.y = slughorn::cv(y + double(layer.transform.y) * size);
					layer.scale = slughorn::cv(double(layer.scale) * size);
					composite.layers.push_back(layer);
				}
			} else {
				const slughorn::Shape* shape = atlas.getShape(key);

				// Spaces and other empty glyphs only advance.
				if(!shape || !shape->curves.empty()) {
					slughorn::Layer layer;

					layer.key = key;
					layer.color = colorOf(g.cluster);
					layer.transform = {slughorn::cv(x), slughorn::cv(y), 0};
					layer.scale = _fontSize;
					composite.layers.push_back(layer);
				}
			}
		}
	}

	composite.advance = slughorn::cv(_lineAdvances.empty() ? 0.0 : _lineAdvances.front() / size);

	return composite;
}

void Text::layout() {
	if(!_font) return;

	apply(buildComposite());
}

void Text::apply(slughorn::CompositeShape&& composite) {
	const bool packed = getAtlas() && getAtlas()->isPacked();
	const bool sameCount = isCompiled() && composite.layers.size() == _composite.layers.size();
	const bool allPresent = std::all_of(composite.layers.begin(), composite.layers.end(),
		[this](const slughorn::Layer& layer) { return getAtlas()->getShape(layer.key) != nullptr; });

	if(!packed || !sameCount || !allPresent) {
		const bool recompiles = isCompiled();

		_composite = std::move(composite);

		if(!packed) return;

		compile();

		// Changed after it was drawn: frames may overlap the next update (DrawThreadPerContext).
		if(recompiles) markDynamic();
		getOrCreateStateSet()->merge(*getAtlas()->getSharedStateSet());
		dirtyLayers();

		return;
	}

	// Same layer count: rewrite and upload only the layers that differ.
	for(std::size_t i = 0; i < composite.layers.size(); i++) {
		if(composite.layers[i] == _composite.layers[i]) continue;

		_composite.layers[i] = composite.layers[i];
		replaceLayerShape(i, _composite.layers[i].key);
		dirtyLayers(i);
	}

	updateFeatures();

	_composite.advance = composite.advance;
}

} // namespace osgSlug
