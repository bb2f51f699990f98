#include "osgSlug/Text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include <osg/Notify>
#include <osgUtil/CullVisitor>
#include <osgUtil/IntersectionVisitor>
#include <slughorn/path.hpp>
#include <slughorn/utf8.hpp>

namespace osgSlug {

namespace {

// Where each drop shadow goes, right and up +1 (osgText's, in the order of BackdropType).
constexpr int SHADOW_DIRECTIONS[8][2] = {{1, -1}, {1, 0}, {1, 1}, {0, -1}, {0, 1}, {-1, -1}, {-1, 0}, {-1, 1}};

slughorn::Color colorOf(const osg::Vec4& c) {
	return {c.r(), c.g(), c.b(), c.a()};
}

// The rotation taking local x and y to `x` and `y` (unit, orthogonal).
osg::Quat planeRotation(const osg::Vec3d& x, const osg::Vec3d& y) {
	const osg::Vec3d z = x ^ y;
	osg::Quat q;

	q.set(osg::Matrixd(x.x(), x.y(), x.z(), 0, y.x(), y.y(), y.z(), 0, z.x(), z.y(), z.z(), 0, 0, 0, 0, 1));

	return q;
}

osg::BoundingBox transformed(const osg::BoundingBox& box, const osg::Matrix& matrix) {
	osg::BoundingBox out;

	if(!box.valid()) return out;

	for(unsigned int i = 0; i < 8; i++) out.expandBy(box.corner(i) * matrix);

	return out;
}

slughorn::canvas::TextAlignX horizontalOf(Text::AlignmentType alignment) {
	switch(alignment) {
	case Text::CENTER_TOP:
	case Text::CENTER_CENTER:
	case Text::CENTER_BOTTOM:
	case Text::CENTER_BASE_LINE:
	case Text::CENTER_BOTTOM_BASE_LINE: return slughorn::canvas::TextAlignX::Center;
	case Text::RIGHT_TOP:
	case Text::RIGHT_CENTER:
	case Text::RIGHT_BOTTOM:
	case Text::RIGHT_BASE_LINE:
	case Text::RIGHT_BOTTOM_BASE_LINE: return slughorn::canvas::TextAlignX::Right;
	default: return slughorn::canvas::TextAlignX::Left;
	}
}

// Where a VERTICAL column is aligned along its length (osgText aligns each column): TOP and the
// base lines its start (the first glyph's top) at the origin, CENTER its middle, BOTTOM and the
// bottom base lines its end.
slughorn::canvas::TextAlignX columnOf(Text::AlignmentType alignment) {
	switch(alignment) {
	case Text::LEFT_CENTER:
	case Text::CENTER_CENTER:
	case Text::RIGHT_CENTER: return slughorn::canvas::TextAlignX::Center;
	case Text::LEFT_BOTTOM:
	case Text::CENTER_BOTTOM:
	case Text::RIGHT_BOTTOM:
	case Text::LEFT_BOTTOM_BASE_LINE:
	case Text::CENTER_BOTTOM_BASE_LINE:
	case Text::RIGHT_BOTTOM_BASE_LINE: return slughorn::canvas::TextAlignX::Right;
	default: return slughorn::canvas::TextAlignX::Left;
	}
}

void requirePositive(const char* what, float value) {
	if(!std::isfinite(value) || !(value > 0)) throw std::invalid_argument(std::string("osgSlug::Text::") + what + ": " + std::to_string(value) + " must be finite and > 0");
}

void requireNumber(const char* what, float value) {
	if(std::isnan(value)) throw std::invalid_argument(std::string("osgSlug::Text::") + what + ": NaN");
}

// The shape `key` of the atlas: `path` filled, in ems as given; added (and packed into a packed
// atlas, as Font loads glyphs) when the atlas lacks it. Shared by every Text of the atlas.
slughorn::Key decorationShape(Atlas& atlas, const slughorn::Key& key, const slughorn::canvas::Path& path) {
	if(atlas.getShape(key)) return key;

	slughorn::Atlas::ShapeInfo info;

	info.autoMetrics = false;
	info.curves = path.toCurves();

	if(atlas.addShape(key, std::move(info)) && atlas.isPacked()) atlas.packTextures();

	return key;
}

std::string decimal(float value) {
	char digits[32];

	return std::string(digits, std::to_chars(digits, digits + sizeof(digits), value).ptr);
}

// Says where setText replaced input by U+FFFD: `what` and the first offset, how many more.
void warnReplaced(const char* what, const std::vector<std::size_t>& replacedAt, const char* units) {
	if(replacedAt.empty()) return;

	OSG_WARN << "osgSlug::Text::setText: " << what << " " << replacedAt.front();

	if(replacedAt.size() > 1) OSG_WARN << " (and " << replacedAt.size() - 1 << " more " << units << ")";

	OSG_WARN << " replaced by U+FFFD" << std::endl;
}

} // namespace

// What placement needs of a camera.
struct Text::CameraView {
	osg::Matrix modelView;
	osg::Matrix projection;
	double viewportHeight;
};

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
ShapeDrawable(other, copyop), _font(other._font), _text(other._text), _color(other._color), _colorRanges(other._colorRanges),
_colorGradientMode(other._colorGradientMode), _colorGradientCorners(other._colorGradientCorners),
_position(other._position), _rotation(other._rotation), _axisAlignment(other._axisAlignment), _autoRotateToScreen(other._autoRotateToScreen),
_characterHeight(other._characterHeight), _aspectRatio(other._aspectRatio), _characterSizeMode(other._characterSizeMode),
_maximumScreenCharacterHeight(other._maximumScreenCharacterHeight), _alignment(other._alignment), _lineSpacing(other._lineSpacing),
_maximumWidth(other._maximumWidth), _maximumHeight(other._maximumHeight), _direction(other._direction), _vertical(other._vertical), _kerning(other._kerning),
_backdropType(other._backdropType), _backdropHorizontalOffset(other._backdropHorizontalOffset), _backdropVerticalOffset(other._backdropVerticalOffset),
_backdropColor(other._backdropColor), _drawMode(other._drawMode), _boundingBoxMargin(other._boundingBoxMargin),
_boundingBoxColor(other._boundingBoxColor), _pixelAlign(other._pixelAlign), _lineAdvances(other._lineAdvances), _textBox(other._textBox), _cells(other._cells) {}

void Text::setFont(Font* font) {
	_font = font;
	layout();
}

void Text::setFont(const std::string& fontFile) {
	osg::ref_ptr<Font> font = readFontFile(fontFile);

	if(!font) OSG_WARN << "osgSlug::Text::setFont: '" << fontFile << "' not found; the Text draws with the default font" << std::endl;

	setFont(font.get());
}

Font* Text::getActiveFont() const {
	return _font ? _font.get() : getDefaultFont();
}

void Text::setText(const std::string& utf8) {
	slughorn::Utf8Repair repaired = slughorn::repairUtf8(utf8);

	warnReplaced("malformed UTF-8 at byte", repaired.replacedAt, "bytes");
	_text = std::move(repaired.text);
	layout();
}

void Text::setText(const std::string& text, osgText::String::Encoding encoding) {
	if(encoding == osgText::String::ENCODING_UTF8) setText(text);
	else setText(osgText::String(text, encoding));
}

void Text::setText(const wchar_t* text) {
	setText(osgText::String(text ? text : L""));
}

void Text::setText(const osgText::String& text) {
	slughorn::Utf8Repair encoded = slughorn::encodeUtf8(std::vector<uint32_t>(text.begin(), text.end()));

	warnReplaced("no Unicode scalar value at index", encoded.replacedAt, "values");
	_text = std::move(encoded.text);
	layout();
}

void Text::setColor(const osg::Vec4& color) {
	_color = color;
	layout();
}

void Text::addColorRange(std::size_t begin, std::size_t end, const osg::Vec4& color) {
	_colorRanges.push_back({begin, end, osgSlug::colorOf(color)});
	layout();
}

void Text::clearColorRanges() {
	_colorRanges.clear();
	layout();
}

void Text::setColorGradientMode(ColorGradientMode mode) {
	_colorGradientMode = mode;
	layout();
}

void Text::setColorGradientCorners(const osg::Vec4& topLeft, const osg::Vec4& bottomLeft, const osg::Vec4& bottomRight, const osg::Vec4& topRight) {
	_colorGradientCorners = {topLeft, bottomLeft, bottomRight, topRight};
	layout();
}

void Text::setPosition(const osg::Vec3& position) {
	_position = position;
	placementChanged();
}

void Text::setRotation(const osg::Quat& rotation) {
	_rotation = rotation;
	placementChanged();
}

void Text::setAxisAlignment(AxisAlignment axis) {
	_axisAlignment = axis;

	// Local x and y of each plane; the reversed planes are read from behind.
	switch(axis) {
	case XY_PLANE: _rotation = osg::Quat(); break;
	case REVERSED_XY_PLANE: _rotation = planeRotation({-1, 0, 0}, {0, 1, 0}); break;
	case XZ_PLANE: _rotation = planeRotation({1, 0, 0}, {0, 0, 1}); break;
	case REVERSED_XZ_PLANE: _rotation = planeRotation({-1, 0, 0}, {0, 0, 1}); break;
	case YZ_PLANE: _rotation = planeRotation({0, 1, 0}, {0, 0, 1}); break;
	case REVERSED_YZ_PLANE: _rotation = planeRotation({0, -1, 0}, {0, 0, 1}); break;
	case SCREEN: _rotation = osg::Quat(); break;
	case USER_DEFINED_ROTATION: placementChanged(); return;
	}

	_autoRotateToScreen = axis == SCREEN;
	placementChanged();
}

void Text::setAutoRotateToScreen(bool autoRotateToScreen) {
	_autoRotateToScreen = autoRotateToScreen;
	placementChanged();
}

void Text::setCharacterSize(float height) {
	setCharacterSize(height, _aspectRatio);
}

void Text::setCharacterSize(float height, float aspectRatio) {
	requirePositive("setCharacterSize", height);
	requirePositive("setCharacterSize (aspect ratio)", aspectRatio);

	_characterHeight = height;
	_aspectRatio = aspectRatio;
	layout();
	placementChanged();
}

void Text::setCharacterSizeMode(CharacterSizeMode mode) {
	_characterSizeMode = mode;
	// No bound in object space: it culls itself per camera (accept).
	setCullingActive(mode != SCREEN_COORDS);
	placementChanged();
}

void Text::setMaximumScreenCharacterHeight(float pixels) {
	requirePositive("setMaximumScreenCharacterHeight", pixels);

	_maximumScreenCharacterHeight = pixels;
}

void Text::setAlignment(AlignmentType alignment) {
	_alignment = alignment;
	layout();
}

void Text::setLineSpacing(float lineSpacing) {
	if(!std::isfinite(lineSpacing)) throw std::invalid_argument("osgSlug::Text::setLineSpacing: " + std::to_string(lineSpacing) + " is not finite");

	_lineSpacing = lineSpacing;
	layout();
}

void Text::setMaximumWidth(float maximumWidth) {
	requireNumber("setMaximumWidth", maximumWidth);

	_maximumWidth = maximumWidth;
	layout();
}

void Text::setMaximumHeight(float maximumHeight) {
	requireNumber("setMaximumHeight", maximumHeight);

	_maximumHeight = maximumHeight;
	layout();
}

void Text::setLayout(Layout layout) {
	_vertical = layout == VERTICAL;

	// A column has no base direction of its own: VERTICAL keeps the one there is.
	if(_vertical) this->layout();
	else setDirection(layout == RIGHT_TO_LEFT ? Font::Direction::RightToLeft : Font::Direction::LeftToRight);
}

Text::Layout Text::getLayout() const {
	if(_vertical) return VERTICAL;

	return _direction == Font::Direction::RightToLeft ? RIGHT_TO_LEFT : LEFT_TO_RIGHT;
}

void Text::setDirection(Font::Direction direction) {
	_direction = direction;
	layout();
}

void Text::setBackdropType(BackdropType type) {
	_backdropType = type;
	layout();
}

void Text::setBackdropOffset(float offset) {
	setBackdropOffset(offset, offset);
}

void Text::setBackdropOffset(float horizontal, float vertical) {
	if(!std::isfinite(horizontal) || !std::isfinite(vertical))
		throw std::invalid_argument("osgSlug::Text::setBackdropOffset: (" + std::to_string(horizontal) + ", " + std::to_string(vertical) + ") is not finite");

	_backdropHorizontalOffset = horizontal;
	_backdropVerticalOffset = vertical;
	layout();
}

void Text::setBackdropColor(const osg::Vec4& color) {
	_backdropColor = color;
	layout();
}

void Text::setDrawMode(unsigned int mode) {
	_drawMode = mode;
	layout();
}

void Text::setBoundingBoxMargin(float margin) {
	if(!std::isfinite(margin)) throw std::invalid_argument("osgSlug::Text::setBoundingBoxMargin: " + std::to_string(margin) + " is not finite");

	_boundingBoxMargin = margin;
	layout();
}

void Text::setBoundingBoxColor(const osg::Vec4& color) {
	_boundingBoxColor = color;
	layout();
}

void Text::setKerning(bool kerning) {
	_kerning = kerning;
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

	// The gradient takes the place of the text's color (osgText's).
	return _colorGradientMode == SOLID ? osgSlug::colorOf(_color) : slughorn::Color{1, 1, 1, 1};
}

double Text::snapped(double x) const {
	switch(_pixelAlign) {
	case PixelAlign::None: return x;
	case PixelAlign::Round: return std::round(x);
	case PixelAlign::HalfPixel: return std::floor(x) + 0.5;
	}

	return x;
}

slughorn::CompositeShape Text::buildComposite(std::vector<osg::Vec4>& gradientBoxes) {
	slughorn::CompositeShape composite;
	Font& font = *getActiveFont();
	const Atlas& atlas = *font.getAtlas();
	const double size = double(_characterHeight);
	// Baselines lie a character height (the em) plus the spacing apart, as osgText's.
	const double pitch = 1.0 + double(_lineSpacing);
	slughorn::text::LayoutOptions options;

	options.direction = _direction;
	// Columns wrap at the maximum height, as osgText's VERTICAL does (and ignores the width).
	if(_vertical) options.maximumWidth = _maximumHeight > 0 ? double(_maximumHeight) / size : 0.0;
	else options.maximumWidth = _maximumWidth > 0 ? double(_maximumWidth) * double(_aspectRatio) / size : 0.0;
	options.lineHeight = pitch;
	options.align = _vertical ? columnOf(_alignment) : horizontalOf(_alignment);
	options.vertical = _vertical;

	const slughorn::text::Layout laid = font.layout(_text, options, _kerning);

	// Glyphs on demand: those the layout draws and the atlas lacks load (and, in a packed atlas,
	// pack) now; an atlas nobody has packed yet is packed here, so that a Text draws from its first
	// layout on. A full atlas leaves them out, said once per setter call: a frame callback that
	// sets text must not throw.
	try {
		font.loadGlyphs(laid);

		if(!font.getAtlas()->isPacked()) font.getAtlas()->packTextures();
	} catch(const std::exception& error) {
		OSG_WARN << "osgSlug::Text: glyphs of '" << _text << "' could not be loaded: " << error.what() << std::endl;
	}

	// Each layer's place before the alignment of the text box, rounded once when that is known:
	// the pen (snapped then) and the offset from it.
	std::vector<osg::Vec3d> places;
	osg::BoundingBoxd box;
	// Each glyph's cell before the alignment: pen to the next pen, the line's slot from the
	// descender up by the pitch.
	std::vector<std::pair<osg::BoundingBoxd, std::size_t>> cells;
	// The glyph each layer belongs to (a color glyph has several layers).
	std::vector<std::size_t> glyphOfLayer;
	const double descender = double(getActiveFont()->metrics().descenderRatio) * size;

	// osgText's text box holds the alignment point.
	box.expandBy(osg::Vec3d(0, 0, 0));
	_lineAdvances.clear();

	for(const slughorn::text::Line& line : laid.lines) {
		// A line reaching below the maximum height is left out, and so are the ones after it.
		// (Columns wrapped at it instead.)
		if(!_vertical && _maximumHeight > 0 && (1.0 + double(_lineAdvances.size()) * pitch) * size > double(_maximumHeight)) break;

		_lineAdvances.push_back(line.advance * size);

		for(std::size_t i = 0; i < line.glyphs.size(); i++) {
			if(_vertical) {
				// The column's slot, a pitch wide about its center line, from this pen down to the next.
				const double end = i + 1 < line.glyphs.size() ? line.glyphs[i + 1].y : line.glyphs.front().y - line.advance;
				const double left = (line.baseline - 0.5 * pitch) * size;

				cells.push_back({osg::BoundingBoxd(left, end * size, 0, left + pitch * size, line.glyphs[i].y * size, 0), line.glyphs[i].cluster});
				continue;
			}

			const double end = i + 1 < line.glyphs.size() ? line.glyphs[i + 1].x : line.glyphs.front().x + line.advance;
			const double bottom = line.baseline * size - descender;

			cells.push_back({osg::BoundingBoxd(line.glyphs[i].x * size, bottom, 0, end * size, bottom + pitch * size, 0), line.glyphs[i].cluster});
		}

		// The cells of this line's glyphs were just added: the glyph's index is its cell's.
		std::size_t glyphIndex = cells.size() - line.glyphs.size();

		for(const slughorn::text::PlacedGlyph& g : line.glyphs) {
			const slughorn::Key key = font.glyphKey(g);
			const double pen = g.x * size;
			const double y = (g.y + g.yOffset) * size;
			// Adds a layer at pen + (dx, dy), its ink to the box.
			const auto place = [&](const slughorn::Layer& layer, const slughorn::Shape* shape, double dx, double dy) {
				places.push_back({pen, dx, dy});
				glyphOfLayer.push_back(glyphIndex);
				composite.layers.push_back(layer);

				if(!shape) return;

				const slughorn::Quad q = shape->computeQuad({}, layer.scale, 0);

				box.expandBy(osg::Vec3d(pen + dx + double(q.x0), dy + double(q.y0), 0));
				box.expandBy(osg::Vec3d(pen + dx + double(q.x1), dy + double(q.y1), 0));
			};

			// A color glyph draws its composite's layers; anything else (missing keys included,
			// which compile() reports) one layer.
			if(const slughorn::CompositeShape* glyph = atlas.getComposite(key)) {
				for(slughorn::Layer layer : glyph->layers) {
					layer.scale = slughorn::cv(double(layer.scale) * size);
					place(layer, atlas.getShape(layer.key), (g.xOffset + double(layer.transform.x)) * size, y + double(layer.transform.y) * size);
				}
			} else {
				const slughorn::Shape* shape = atlas.getShape(key);

				// Spaces and other empty glyphs only advance (and count in the box at their pen).
				if(!shape || !shape->curves.empty()) {
					slughorn::Layer layer;

					layer.key = key;
					layer.color = colorOf(g.cluster);
					layer.scale = _characterHeight;
					place(layer, shape, g.xOffset * size, y);
				}

				if(!shape || shape->curves.empty()) box.expandBy(osg::Vec3d(pen, y, 0));
			}

			glyphIndex++;
		}
	}

	// The text box's left, center or right (each line is aligned within it) and its top,
	// center or bottom, the first baseline or the last one go to the alignment point.
	double shift = 0;
	double rise = 0;

	switch(horizontalOf(_alignment)) {
	case slughorn::canvas::TextAlignX::Left: shift = -box.xMin(); break;
	case slughorn::canvas::TextAlignX::Center: shift = -0.5 * (box.xMin() + box.xMax()); break;
	case slughorn::canvas::TextAlignX::Right: shift = -box.xMax(); break;
	}

	switch(_alignment) {
	case LEFT_TOP:
	case CENTER_TOP:
	case RIGHT_TOP: rise = -box.yMax(); break;
	case LEFT_CENTER:
	case CENTER_CENTER:
	case RIGHT_CENTER: rise = -0.5 * (box.yMin() + box.yMax()); break;
	case LEFT_BOTTOM:
	case CENTER_BOTTOM:
	case RIGHT_BOTTOM: rise = -box.yMin(); break;
	case LEFT_BOTTOM_BASE_LINE:
	case CENTER_BOTTOM_BASE_LINE:
	case RIGHT_BOTTOM_BASE_LINE:
		// Columns already end at the origin (columnOf).
		if(!_vertical) rise = pitch * size * double(std::max<std::size_t>(_lineAdvances.size(), 1) - 1);
		break;
	default: break;
	}

	for(std::size_t i = 0; i < composite.layers.size(); i++) {
		slughorn::Transform& t = composite.layers[i].transform;

		t.x = slughorn::cv(snapped(places[i].x() + shift) + places[i].y());
		t.y = slughorn::cv(places[i].z() + rise);
	}

	_cells.clear();

	// Within the text box, so that the drawable's bound (osgText's) holds what picking sees.
	for(const auto& [cell, cluster] : cells) {
		const osg::BoundingBoxd inside = cell.intersect(box);

		_cells.push_back({osg::Vec2(slughorn::cv(inside.xMin() + shift), slughorn::cv(inside.yMin() + rise)), osg::Vec2(slughorn::cv(inside.xMax() + shift), slughorn::cv(inside.yMax() + rise)), cluster});
	}

	_textBox.set(osg::Vec3(slughorn::cv(box.xMin() + shift), slughorn::cv(box.yMin() + rise), 0), osg::Vec3(slughorn::cv(box.xMax() + shift), slughorn::cv(box.yMax() + rise), 0));
	composite.advance = slughorn::cv(_lineAdvances.empty() ? 0.0 : _lineAdvances.front() / size);

	// The gradient's box of each glyph layer: its glyph's ink (PER_CHARACTER) or all glyphs' ink.
	std::vector<osg::BoundingBox> glyphInk(cells.size());
	osg::BoundingBox allInk;

	for(std::size_t i = 0; i < composite.layers.size() && _colorGradientMode != SOLID; i++) {
		const slughorn::Layer& layer = composite.layers[i];
		const slughorn::Shape* shape = atlas.getShape(layer.key);

		if(!shape || shape->empty()) continue;

		const slughorn::Quad q = shape->computeQuad(layer.transform, layer.scale, 0);

		for(osg::BoundingBox* ink : {&glyphInk[glyphOfLayer[i]], &allInk}) {
			ink->expandBy(osg::Vec3(q.x0, q.y0, 0));
			ink->expandBy(osg::Vec3(q.x1, q.y1, 0));
		}
	}

	const std::size_t glyphLayers = composite.layers.size();

	addBackdrop(composite);
	addDecorations(composite);
	gradientBoxes.clear();

	// Without TEXT no glyph is left, and the gradient's code is not needed.
	const std::size_t shown = _drawMode & TEXT ? glyphLayers : 0;

	if(_colorGradientMode != SOLID && shown > 0) {
		// Backdrop and decorations come first and take no gradient.
		const osg::Vec4 none(0, 0, -1, -1);

		gradientBoxes.assign(composite.layers.size() - shown, none);

		for(std::size_t i = 0; i < shown; i++) {
			const osg::BoundingBox& ink = _colorGradientMode == OVERALL ? allInk : glyphInk[glyphOfLayer[i]];

			gradientBoxes.push_back(ink.valid() ? osg::Vec4(ink.xMin(), ink.yMin(), ink.xMax(), ink.yMax()) : none);
		}
	}

	return composite;
}

void Text::addBackdrop(slughorn::CompositeShape& composite) {
	if(_backdropType == NONE || (_backdropType == OUTLINE && !(_backdropHorizontalOffset > 0))) return;

	const slughorn::Color color = osgSlug::colorOf(_backdropColor);
	const Atlas& atlas = *getActiveFont()->getAtlas();
	std::vector<slughorn::Layer> backdrop;

	if(_backdropType == OUTLINE) {
		std::vector<slughorn::Key> glyphs;

		for(const slughorn::Layer& layer : composite.layers) glyphs.push_back(layer.key);

		// On demand, as the glyphs: a frame callback that sets text must not throw.
		try {
			getActiveFont()->loadOutlines(glyphs, _backdropHorizontalOffset);
		} catch(const std::exception& error) {
			OSG_WARN << "osgSlug::Text: outlines of '" << _text << "' could not be loaded: " << error.what() << std::endl;
		}

		for(const slughorn::Layer& layer : composite.layers) {
			slughorn::Layer outline = layer;

			outline.key = Font::outlineKey(layer.key, _backdropHorizontalOffset);

			// Glyphs without curves have no outline.
			if(!atlas.getShape(outline.key)) continue;

			outline.color = color;
			outline.gradientId = 0;
			backdrop.push_back(outline);
		}
	} else {
		const double size = double(_characterHeight);
		const double dx = double(SHADOW_DIRECTIONS[_backdropType][0]) * double(_backdropHorizontalOffset) * size;
		const double dy = double(SHADOW_DIRECTIONS[_backdropType][1]) * double(_backdropVerticalOffset) * size;

		for(const slughorn::Layer& layer : composite.layers) {
			slughorn::Layer shadow = layer;

			shadow.transform.x = slughorn::cv(double(layer.transform.x) + dx);
			shadow.transform.y = slughorn::cv(double(layer.transform.y) + dy);
			shadow.color = color;
			shadow.gradientId = 0;
			backdrop.push_back(shadow);
		}
	}

	// osgText draws the backdrop of all glyphs before any glyph.
	composite.layers.insert(composite.layers.begin(), backdrop.begin(), backdrop.end());
}

void Text::addDecorations(slughorn::CompositeShape& composite) {
	if(!(_drawMode & TEXT)) composite.layers.clear();
	if(!(_drawMode & (BOUNDINGBOX | FILLEDBOUNDINGBOX | ALIGNMENT))) return;

	Atlas& atlas = *getActiveFont()->getAtlas();
	const double size = double(_characterHeight);
	const float line = BOUNDING_BOX_LINE_WIDTH;
	std::vector<slughorn::Layer> decorations;
	slughorn::Layer layer;

	layer.scale = _characterHeight;

	if(_drawMode & (BOUNDINGBOX | FILLEDBOUNDINGBOX)) {
		// The margin is in object units: local x is narrowed by the aspect ratio.
		const double marginX = double(_boundingBoxMargin) * double(_aspectRatio);
		const double marginY = double(_boundingBoxMargin);
		double x0 = double(_textBox.xMin()) - marginX, x1 = double(_textBox.xMax()) + marginX;
		double y0 = double(_textBox.yMin()) - marginY, y1 = double(_textBox.yMax()) + marginY;

		// The backdrop's reach: a shadow's side, the outline's all around.
		if(_backdropType == OUTLINE) {
			const double reach = std::max(0.0, double(_backdropHorizontalOffset) * size);

			x0 -= reach;
			x1 += reach;
			y0 -= reach;
			y1 += reach;
		} else if(_backdropType != NONE) {
			const double dx = double(SHADOW_DIRECTIONS[_backdropType][0]) * double(_backdropHorizontalOffset) * size;
			const double dy = double(SHADOW_DIRECTIONS[_backdropType][1]) * double(_backdropVerticalOffset) * size;

			x0 += std::min(dx, 0.0);
			x1 += std::max(dx, 0.0);
			y0 += std::min(dy, 0.0);
			y1 += std::max(dy, 0.0);
		}

		const slughorn::slug_t w = slughorn::cv((x1 - x0) / size);
		const slughorn::slug_t h = slughorn::cv((y1 - y0) / size);
		const std::string dimensions = decimal(w) + "x" + decimal(h);
		slughorn::canvas::Path box;

		box.rect(0, 0, w, h);
		layer.transform = {slughorn::cv(x0), slughorn::cv(y0), 0};

		if((_drawMode & FILLEDBOUNDINGBOX) && w > 0 && h > 0) {
			layer.key = decorationShape(atlas, "osgSlug:box:" + dimensions, box);
			layer.color = osgSlug::colorOf(_boundingBoxColor);
			decorations.push_back(layer);
		}

		// The frame's lines are centered on the box's edges, as GL lines are.
		if((_drawMode & BOUNDINGBOX) && box.strokePath(line)) {
			layer.key = decorationShape(atlas, "osgSlug:frame:" + dimensions + ":" + decimal(line), box);
			layer.color = {1, 1, 1, 1};
			decorations.push_back(layer);
		}
	}

	if(_drawMode & ALIGNMENT) {
		slughorn::canvas::Path cross;
		slughorn::canvas::Path bar;

		cross.rect(-0.5f, -0.5f * line, 1, line);
		bar.rect(-0.5f * line, -0.5f, line, 1);
		cross.addPath(bar);
		// The alignment point is the local origin.
		layer.transform = {};
		layer.key = decorationShape(atlas, "osgSlug:alignment:" + decimal(line), cross);
		layer.color = {1, 1, 1, 1};
		decorations.push_back(layer);
	}

	composite.layers.insert(composite.layers.begin(), decorations.begin(), decorations.end());
}

void Text::layout() {
	Font* font = getActiveFont();

	if(!font) return;

	// Another font's atlas: the layers recompile into its buffers.
	const bool newAtlas = getAtlas() != font->getAtlas();

	std::vector<osg::Vec4> gradientBoxes;

	setAtlas(font->getAtlas());

	slughorn::CompositeShape composite = buildComposite(gradientBoxes);

	apply(std::move(composite), std::move(gradientBoxes), newAtlas);
	dirtyBound();
}

void Text::placementChanged() {
	dirtyBound();
}

void Text::apply(slughorn::CompositeShape&& composite, std::vector<osg::Vec4>&& gradientBoxes, bool newAtlas) {
	const bool packed = getAtlas() && getAtlas()->isPacked();
	const bool sameCount = isCompiled() && composite.layers.size() == _composite.layers.size();
	const bool allPresent = std::all_of(composite.layers.begin(), composite.layers.end(),
		[this](const slughorn::Layer& layer) { return getAtlas()->getShape(layer.key) != nullptr; });
	// In place only when the layer count is the same (false: a gradient came or went).
	const bool gradientInPlace = setColorGradient(std::move(gradientBoxes), _colorGradientCorners) && sameCount;
	// A glyph gradient (color glyphs) where none was needs the gradient attributes compile() makes.
	const bool gradientsFit = !namesGradient(composite) || namesGradient(_composite);

	if(!packed || newAtlas || !sameCount || !allPresent || !gradientInPlace || !gradientsFit) {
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

osg::Matrix Text::placement(const CameraView* view) const {
	// Aspect ratio and rotation in the local plane, then what the view asks, then the position.
	osg::Matrix matrix = osg::Matrix::scale(1.0 / double(_aspectRatio), 1.0, 1.0) * osg::Matrix::rotate(_rotation);

	if(view) {
		osg::Matrix toScreen;

		if(_autoRotateToScreen) {
			// The inverse of the model-view's rotation (its scale kept out): local axes along the eye's.
			osg::Matrix eye = osg::Matrix::orthoNormal(view->modelView);

			eye.setTrans(0, 0, 0);
			toScreen = osg::Matrix::inverse(eye);
		}

		if(_characterSizeMode != OBJECT_COORDS && view->viewportHeight > 0) {
			// Pixels per object unit along the text's vertical at its position: the eye length of
			// that unit over the clip w there, through the projection's vertical scale.
			const osg::Vec3d up = osg::Matrix::transform3x3(osg::Vec3d(0, 1, 0), osg::Matrix::rotate(_rotation) * toScreen);
			const double eyeLength = osg::Matrix::transform3x3(up, view->modelView).length();
			const osg::Vec3d eye = osg::Vec3d(_position) * view->modelView;
			const osg::Matrix& p = view->projection;
			const double w = std::abs(eye.x() * p(0, 3) + eye.y() * p(1, 3) + eye.z() * p(2, 3) + p(3, 3));
			const double pixelsPerUnit = eyeLength * std::abs(p(1, 1)) * 0.5 * view->viewportHeight / w;

			if(std::isfinite(pixelsPerUnit) && pixelsPerUnit > 0) {
				const double pixels = double(_characterHeight) * pixelsPerUnit;
				double scale = 1;

				if(_characterSizeMode == SCREEN_COORDS) scale = 1.0 / pixelsPerUnit;
				else if(pixels > double(_maximumScreenCharacterHeight)) scale = double(_maximumScreenCharacterHeight) / pixels;

				matrix.postMultScale(osg::Vec3d(scale, scale, scale));
			}
		}

		matrix.postMult(toScreen);
	}

	matrix.postMultTranslate(osg::Vec3d(_position));

	return matrix;
}

bool Text::computeMatrix(osg::Matrix& matrix, osg::State* state) const {
	if(!state || !dependsOnView()) {
		matrix = placement(nullptr);

		return dependsOnView();
	}

	const osg::Viewport* viewport = state->getCurrentViewport();
	const CameraView view{state->getModelViewMatrix(), state->getProjectionMatrix(), viewport ? viewport->height() : 0.0};

	matrix = placement(&view);

	return true;
}

osg::BoundingBox Text::localBounds() const {
	osg::BoundingBox box = ShapeDrawable::computeBoundingBox();

	box.expandBy(_textBox);

	return box;
}

osg::BoundingBox Text::computeBoundingBox() const {
	if(_characterSizeMode == SCREEN_COORDS) return osg::BoundingBox(_position, _position);

	const osg::BoundingBox local = localBounds();

	if(!_autoRotateToScreen) return transformed(local, placement(nullptr));

	// Facing any camera: within the sphere about the position through the farthest corner (the
	// capped mode only shrinks the text about the position).
	const osg::Matrix aspect = osg::Matrix::scale(1.0 / double(_aspectRatio), 1.0, 1.0);
	float radius = 0;

	for(unsigned int i = 0; i < 8 && local.valid(); i++) radius = std::max(radius, (local.corner(i) * aspect).length());

	const osg::Vec3 reach(radius, radius, radius);

	return osg::BoundingBox(_position - reach, _position + reach);
}

void Text::drawImplementation(osg::RenderInfo& renderInfo) const {
	osg::State& state = *renderInfo.getState();
	const osg::Matrix modelView = state.getModelViewMatrix();
	osg::Matrix matrix;

	computeMatrix(matrix, &state);
	state.applyModelViewMatrix(matrix * modelView);
	state.applyModelViewAndProjectionUniformsIfRequired();
	ShapeDrawable::drawImplementation(renderInfo);
	state.applyModelViewMatrix(modelView);
	state.applyModelViewAndProjectionUniformsIfRequired();
}

bool Text::pickInView(osgUtil::IntersectionVisitor& visitor) {
	auto* segment = dynamic_cast<osgUtil::LineSegmentIntersector*>(visitor.getIntersector());
	const osg::RefMatrix* window = visitor.getWindowMatrix();

	// The camera's view is only known below a Camera with a viewport (a window-coordinates pick).
	if(!segment || !window || !visitor.getViewMatrix() || !visitor.getProjectionMatrix()) return false;
	if(visitor.getDoDummyTraversal()) return true;

	const osg::Matrix model = visitor.getModelMatrix() ? *visitor.getModelMatrix() : osg::Matrix();
	// The window matrix scales clip y by half the viewport's height.
	const CameraView view{model * *visitor.getViewMatrix(), *visitor.getProjectionMatrix(), 2.0 * (*window)(1, 1)};
	// accept(PrimitiveFunctor) places the cells without the view; this matrix moves them to where
	// this camera's placement puts them.
	const osg::Matrix toView = osg::Matrix::inverse(placement(nullptr)) * placement(&view);

	visitor.pushOntoNodePath(this);
	visitor.pushModelMatrix(new osg::RefMatrix(toView * model));

	// A clone in the cells' coordinates (it records into the visitor's intersector); the whole
	// segment, as the bound of a SCREEN_COORDS Text is its position only.
	osg::ref_ptr<osgUtil::Intersector> local = segment->clone(visitor);
	auto* localSegment = static_cast<osgUtil::LineSegmentIntersector*>(local.get());

	localSegment->intersect(visitor, this, localSegment->getStart(), localSegment->getEnd());
	visitor.popModelMatrix();
	visitor.popFromNodePath();

	return true;
}

void Text::accept(osg::NodeVisitor& visitor) {
	if(dependsOnView() && visitor.validNodeMask(*this)) {
		if(auto* intersection = dynamic_cast<osgUtil::IntersectionVisitor*>(&visitor); intersection && pickInView(*intersection)) return;
	}

	osgUtil::CullVisitor* cull = _characterSizeMode == SCREEN_COORDS && visitor.validNodeMask(*this) ? visitor.asCullVisitor() : nullptr;

	if(cull) {
		const osg::Viewport* viewport = cull->getViewport();
		const CameraView view{*cull->getModelViewMatrix(), *cull->getProjectionMatrix(), viewport ? viewport->height() : 0.0};
		const osg::BoundingBox box = transformed(localBounds(), placement(&view));

		if(cull->isCulled(box)) return;

		cull->updateCalculatedNearFar(view.modelView, box);
	}

	ShapeDrawable::accept(visitor);
}

void Text::accept(osg::PrimitiveFunctor& functor) const {
	const osg::Matrix matrix = placement(nullptr);
	std::vector<osg::Vec3> corners;
	std::vector<GLuint> triangles;

	for(const Cell& cell : _cells) {
		const auto base = GLuint(corners.size());

		for(const osg::Vec2& corner : {cell.min, osg::Vec2(cell.max.x(), cell.min.y()), cell.max, osg::Vec2(cell.min.x(), cell.max.y())}) corners.push_back(osg::Vec3(corner, 0) * matrix);
		for(const GLuint i : {0u, 1u, 2u, 0u, 2u, 3u}) triangles.push_back(base + i);
	}

	if(corners.empty()) return;

	functor.setVertexArray(unsigned(corners.size()), corners.data());
	functor.drawElements(GL_TRIANGLES, GLsizei(triangles.size()), triangles.data());
}

std::size_t Text::getCharacterIndex(const osgUtil::LineSegmentIntersector::Intersection& hit) const {
	const std::size_t cell = hit.primitiveIndex / 2;

	return hit.drawable.get() == this && cell < _cells.size() ? _cells[cell].cluster : std::string::npos;
}

} // namespace osgSlug
