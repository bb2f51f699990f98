#pragma once

// A run of UTF-8 text drawn from an osgSlug::Font's glyphs, a drop-in for osgText::Text: the
// names, enum values and defaults of osgText 3.6's TextBase for placement (position, rotation,
// axis alignment, SCREEN and auto-rotation), size (character height = the em, as osgText maps
// it; OBJECT_COORDS, SCREEN_COORDS, capped screen size), alignment (the 15 AlignmentType
// values), line spacing, maximum width and height, layout (directions and VERTICAL columns),
// color and color gradients (bilinear per pixel, a shader variant only such Texts compile),
// backdrop (drop shadows in the 8 directions and an outline stroked from the glyphs' curves)
// and draw modes (bounding box, filled bounding box, alignment cross, all drawn with curves).
//
// Layout is slughorn::text::layout's: paragraphs at '\n', the Unicode bidi algorithm (mixed
// directions in FriBiDi's order), runs itemized by script and HarfBuzz-shaped (kerning,
// ligatures, Arabic joining), wrapped at the maximum width at the Unicode line-breaking
// opportunities. As in osgText, baselines lie characterHeight * (1 + lineSpacing) apart, each
// line is aligned horizontally by its own advance, and TOP/CENTER/BOTTOM align the text box
// (getTextBoundingBox) of all lines. Glyphs are laid out in the text's local plane (x right,
// y up, units of object space at aspect ratio 1); computeMatrix() places that plane: the aspect
// ratio, the rotation, for SCREEN_COORDS and the capped mode a scale measured in the viewing
// camera's pixels, the rotation to the screen, then the position. Placement that depends on the
// view is computed per camera when drawn (two views of one Text each get their own): a matrix
// per draw, never a change of the layers. Picking (accept(PrimitiveFunctor)) sees a cell per
// glyph, spaces included, through the placement that depends on no view, and a pick in window
// coordinates below a Camera through that camera's placement (accept(NodeVisitor&));
// getCharacterIndex() turns a LineSegmentIntersector hit into the string index of the glyph's
// first character.
//
// Each glyph is one layer (key Font::glyphKey, transform = pen position, scale = character
// height); a color glyph (Font::loadColor) expands into its composite's layers. Under the glyph
// layers lie the backdrop's (a shadow: the glyph layers shifted; OUTLINE: Font::outlineKey
// shapes, loaded on demand as glyphs are) and under those the draw mode's box, frame and cross
// (atlas shapes keyed by their dimensions). setText also takes osgText's encodings, wide
// characters and osgText::String; getCharacterIndex() answers which character a pick hit. Setters that
// change the layout rebuild it; when the layer count is unchanged only the layers that differ
// are rewritten and uploaded, otherwise the drawable recompiles into buffers of the new size;
// either way the Text becomes DYNAMIC, so OSG finishes drawing it before the next update as
// DrawThreadPerContext needs (set STATIC yourself for text that no longer changes). Placement
// setters change no layer. The atlas state is Atlas::getSharedStateSet()'s, merged by reference
// at each (re)compile: flags such as setTextMode() go on a parent or on the Text's own StateSet.
// A layout packs the font's atlas when nobody has yet (Atlas::packTextures()), so a Text draws
// from its first setText() on. A Text draws through either drawable path (setDrawPath; SSBO by
// default, GL3 on contexts without GL 4.3).

#include <array>
#include <string>
#include <vector>

#include <osg/BoundingBox>
#include <osg/Quat>
#include <osg/State>
#include <osg/Vec4>
#include <osgText/String>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include "Font.hpp"
#include "ShapeDrawable.hpp"

namespace osgSlug {

class Text: public ShapeDrawable {
public:
	// Pen snapping in local units (user guide 16.2.4; local units = pixels in a 2D ortho view
	// and in SCREEN_COORDS): None, Round (round(x)), HalfPixel (floor(x) + 0.5). The default
	// comes from OSGSLUG_TEXT_PIXEL_ALIGN (0, 1 or "true", 2).
	enum class PixelAlign : uint8_t { None = 0, Round = 1, HalfPixel = 2 };

	// osgText::TextBase's enums, same names and values.
	enum AlignmentType {
		LEFT_TOP,
		LEFT_CENTER,
		LEFT_BOTTOM,
		CENTER_TOP,
		CENTER_CENTER,
		CENTER_BOTTOM,
		RIGHT_TOP,
		RIGHT_CENTER,
		RIGHT_BOTTOM,
		LEFT_BASE_LINE,
		CENTER_BASE_LINE,
		RIGHT_BASE_LINE,
		LEFT_BOTTOM_BASE_LINE,
		CENTER_BOTTOM_BASE_LINE,
		RIGHT_BOTTOM_BASE_LINE,
		BASE_LINE = LEFT_BASE_LINE // the default
	};

	enum AxisAlignment {
		XY_PLANE, // the default
		REVERSED_XY_PLANE,
		XZ_PLANE,
		REVERSED_XZ_PLANE,
		YZ_PLANE,
		REVERSED_YZ_PLANE,
		SCREEN,
		USER_DEFINED_ROTATION
	};

	enum CharacterSizeMode {
		OBJECT_COORDS, // the default: the character height in object units
		SCREEN_COORDS, // the character height in pixels of each viewing camera, at any distance
		OBJECT_COORDS_WITH_MAXIMUM_SCREEN_SIZE_CAPPED_BY_FONT_HEIGHT // object units, at most getMaximumScreenCharacterHeight() pixels
	};

	enum Layout {
		LEFT_TO_RIGHT, // the paragraphs' base direction is left to right
		RIGHT_TO_LEFT, // right to left
		VERTICAL       // each paragraph a column set top to bottom by HarfBuzz's vertical metrics, columns going right
	};

	// osgText::Text's, same names and values: a copy of the glyphs under them, shifted by the
	// backdrop offset in that direction, or OUTLINE, the glyphs grown by the horizontal offset.
	enum BackdropType {
		DROP_SHADOW_BOTTOM_RIGHT = 0,
		DROP_SHADOW_CENTER_RIGHT,
		DROP_SHADOW_TOP_RIGHT,
		DROP_SHADOW_BOTTOM_CENTER,
		DROP_SHADOW_TOP_CENTER,
		DROP_SHADOW_BOTTOM_LEFT,
		DROP_SHADOW_CENTER_LEFT,
		DROP_SHADOW_TOP_LEFT,
		OUTLINE,
		NONE // the default
	};

	// osgText::Text's, same names and values: SOLID draws the glyphs in their color; the others
	// in the bilinear interpolation of the four corner colors over the box of all glyphs
	// (OVERALL) or of each glyph (PER_CHARACTER).
	enum ColorGradientMode {
		SOLID = 0, // the default
		PER_CHARACTER,
		OVERALL
	};

	// osgText::TextBase's DrawModeMask, same values: the bits of setDrawMode().
	enum DrawModeMask {
		TEXT = 1, // the default
		BOUNDINGBOX = 2,
		FILLEDBOUNDINGBOX = 4,
		ALIGNMENT = 8
	};

	// Width of the frame and cross lines in ems: a pixel at osgText's default 32 px character
	// height.
	static constexpr float BOUNDING_BOX_LINE_WIDTH = 1.0f / 32;

	static PixelAlign pixelAlignFromEnvironment();

	Text();
	explicit Text(Font* font);
	Text(const Text& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);

	META_Object(osgSlug, Text)

	// Setters of layout and looks re-lay the text out (once the font's atlas is packed, the GPU
	// side too); placement setters change the matrix only.
	// Null: the default font (getDefaultFont()).
	void setFont(Font* font);
	// The font readFontFile(fontFile) finds; the default font, with a warning, when none opens.
	void setFont(const std::string& fontFile);
	Font* getFont() const { return _font.get(); }
	// The font the Text draws with: its own, else the default font (null when that is missing).
	Font* getActiveFont() const;

	// Malformed UTF-8 is drawn as U+FFFD (one per bad byte), with a warning naming the first
	// bad byte's offset; getText() returns the repaired text.
	void setText(const std::string& utf8);
	// osgText's input forms: bytes in an osgText encoding (decoded by osgText::String;
	// ENCODING_UTF8 repairs as above), wide characters (as osgText::String takes them: one
	// codepoint per wchar_t; null is empty) and osgText's codepoints. A value that is no Unicode
	// scalar value (a surrogate, past U+10FFFF) is drawn as U+FFFD, with a warning naming the
	// first one's index (what osgText::String cannot decode, such as a lone UTF-16 surrogate or a
	// UTF-32 value past U+10FFFF, it leaves out); none of them throws.
	void setText(const std::string& text, osgText::String::Encoding encoding);
	void setText(const wchar_t* text);
	void setText(const osgText::String& text);
	// The text as UTF-8.
	const std::string& getText() const { return _text; }

	// The color of every glyph without a range color (default opaque white, as osgText's).
	void setColor(const osg::Vec4& color);
	const osg::Vec4& getColor() const { return _color; }
	// Glyphs whose cluster starts in the UTF-8 byte range [begin, end) take `color`; later
	// ranges win.
	void addColorRange(std::size_t begin, std::size_t end, const osg::Vec4& color);
	void clearColorRanges();

	struct ColorRange {
		std::size_t begin;
		std::size_t end;
		slughorn::Color color;
	};

	// In the order added.
	const std::vector<ColorRange>& getColorRanges() const { return _colorRanges; }

	// Not SOLID: each glyph is drawn in the bilinear interpolation of the corner colors over the
	// union of all glyphs' ink boxes (OVERALL) or over its own ink box (PER_CHARACTER; a color
	// glyph's box holds all its layers), evaluated at every pixel. As in osgText the gradient
	// takes the place of setColor(); a range color (addColorRange) and a color glyph's own colors
	// are multiplied by it (osgText has neither); the backdrop and the draw mode's boxes keep
	// their colors, as in osgText. Only Texts with a gradient compile its shader code.
	void setColorGradientMode(ColorGradientMode mode);
	ColorGradientMode getColorGradientMode() const { return _colorGradientMode; }
	// osgText's argument order and defaults (red, green, blue, white); straight RGBA.
	void setColorGradientCorners(const osg::Vec4& topLeft, const osg::Vec4& bottomLeft, const osg::Vec4& bottomRight, const osg::Vec4& topRight);
	const osg::Vec4& getColorGradientTopLeft() const { return _colorGradientCorners[0]; }
	const osg::Vec4& getColorGradientBottomLeft() const { return _colorGradientCorners[1]; }
	const osg::Vec4& getColorGradientBottomRight() const { return _colorGradientCorners[2]; }
	const osg::Vec4& getColorGradientTopRight() const { return _colorGradientCorners[3]; }

	// Where the alignment point lies in object space (default the origin).
	void setPosition(const osg::Vec3& position);
	const osg::Vec3& getPosition() const { return _position; }
	// The local plane's rotation; setAxisAlignment() sets it as osgText does (identity for
	// SCREEN; USER_DEFINED_ROTATION keeps it).
	void setRotation(const osg::Quat& rotation);
	const osg::Quat& getRotation() const { return _rotation; }
	// SCREEN turns auto-rotation on, the planes turn it off, USER_DEFINED_ROTATION leaves it.
	void setAxisAlignment(AxisAlignment axis);
	AxisAlignment getAxisAlignment() const { return _axisAlignment; }
	// After the rotation, turn the text to face each viewing camera (its local axes along the
	// eye's x and y).
	void setAutoRotateToScreen(bool autoRotateToScreen);
	bool getAutoRotateToScreen() const { return _autoRotateToScreen; }

	// The em size (osgText's character height, default 32) and height / width of a character
	// (default 1); throws std::invalid_argument unless both are finite and > 0.
	void setCharacterSize(float height);
	void setCharacterSize(float height, float aspectRatio);
	float getCharacterHeight() const { return _characterHeight; }
	float getCharacterAspectRatio() const { return _aspectRatio; }
	void setCharacterSizeMode(CharacterSizeMode mode);
	CharacterSizeMode getCharacterSizeMode() const { return _characterSizeMode; }
	// The cap of the capped mode in pixels (osgText caps at its glyph texture's height, 32 by
	// default); throws std::invalid_argument unless finite and > 0.
	void setMaximumScreenCharacterHeight(float pixels);
	float getMaximumScreenCharacterHeight() const { return _maximumScreenCharacterHeight; }

	void setAlignment(AlignmentType alignment);
	AlignmentType getAlignment() const { return _alignment; }
	// Extra space between lines as a fraction of the character height (osgText's, default 0).
	// Throws std::invalid_argument unless finite.
	void setLineSpacing(float lineSpacing);
	float getLineSpacing() const { return _lineSpacing; }
	// Lines wrap to fit this width in object units at aspect ratio 1 (as osgText's); 0 or
	// less: no wrapping. Throws std::invalid_argument for NaN.
	void setMaximumWidth(float maximumWidth);
	float getMaximumWidth() const { return _maximumWidth; }
	// Lines below this height (from the first line's top, characterHeight above its baseline,
	// to a line's bottom, its baseline) are left out; VERTICAL: columns wrap at this length (as
	// osgText's). 0 or less: no limit. Throws std::invalid_argument for NaN.
	void setMaximumHeight(float maximumHeight);
	float getMaximumHeight() const { return _maximumHeight; }
	// LEFT_TO_RIGHT and RIGHT_TO_LEFT: the paragraphs' base direction, as setDirection(LeftToRight
	// or RightToLeft) sets it (getLayout() says RIGHT_TO_LEFT only for that). VERTICAL (osgText's):
	// each paragraph is a column, shaped top to bottom by HarfBuzz (HB_DIRECTION_TTB: the font's
	// vertical advances and origins, synthesized from its ascender and descender where it has
	// none), its glyphs' vertical origins on the column's center line going down from the first
	// column's top at y = 0; columns lie characterHeight * (1 + lineSpacing) apart to the right
	// and wrap at the maximum height at the line-breaking opportunities (the maximum width is
	// unused). Each column is aligned along its length (TOP and the base lines: its top at the
	// alignment point, CENTER: its middle, BOTTOM and the bottom base lines: its end), then the
	// text box as for lines. getLineCount() counts columns, getLineAdvances() their lengths.
	void setLayout(Layout layout);
	Layout getLayout() const;
	// The same base direction with Auto (the default): each paragraph's from its first strong
	// character.
	void setDirection(Font::Direction direction);
	Font::Direction getDirection() const { return _direction; }

	// Drawn under all glyphs in the backdrop color (osgText 3.6's semantics): a drop shadow is
	// every glyph layer again, shifted by the horizontal offset times the character width and the
	// vertical offset times the character height in the type's direction; OUTLINE is every glyph
	// grown by the horizontal offset times the character height (osgText's outline takes only the
	// horizontal offset), drawn from outline shapes that Font::loadOutlines strokes from the
	// glyphs' curves on demand and shares between Texts.
	void setBackdropType(BackdropType type);
	BackdropType getBackdropType() const { return _backdropType; }
	// Fractions of the character size (default 0.07, as osgText's); throws std::invalid_argument
	// unless finite.
	void setBackdropOffset(float offset = 0.07f);
	void setBackdropOffset(float horizontal, float vertical);
	float getBackdropHorizontalOffset() const { return _backdropHorizontalOffset; }
	float getBackdropVerticalOffset() const { return _backdropVerticalOffset; }
	// Default opaque black, as osgText's.
	void setBackdropColor(const osg::Vec4& color);
	const osg::Vec4& getBackdropColor() const { return _backdropColor; }

	// What is drawn, DrawModeMask bits (osgText's): TEXT the glyphs and their backdrop;
	// FILLEDBOUNDINGBOX a rectangle in the bounding-box color, BOUNDINGBOX its frame and ALIGNMENT
	// a cross one character height wide at the alignment point, both white and
	// BOUNDING_BOX_LINE_WIDTH ems wide, as osgText draws its lines. All are curve shapes of the
	// atlas under the glyphs; the box is the text box grown by the margin and by the backdrop's
	// reach (the outline's in every direction).
	void setDrawMode(unsigned int mode);
	unsigned int getDrawMode() const { return _drawMode; }
	// In object units (default 0, as osgText's); throws std::invalid_argument unless finite.
	void setBoundingBoxMargin(float margin);
	float getBoundingBoxMargin() const { return _boundingBoxMargin; }
	// Default (0, 0, 0, 0.5), as osgText's.
	void setBoundingBoxColor(const osg::Vec4& color);
	const osg::Vec4& getBoundingBoxColor() const { return _boundingBoxColor; }

	void setKerning(bool kerning);
	bool getKerning() const { return _kerning; }
	void setPixelAlign(PixelAlign mode);
	PixelAlign getPixelAlign() const { return _pixelAlign; }

	// Lines laid out (after wrapping and the maximum height).
	unsigned int getLineCount() const { return unsigned(_lineAdvances.size()); }
	// Each line's total advance in local units, as aligned.
	const std::vector<double>& getLineAdvances() const { return _lineAdvances; }
	// The UTF-8 byte index of the first character of the glyph that `hit` (an intersection of
	// this Text, osgUtil::LineSegmentIntersector's) picked, or std::string::npos for a hit of
	// another drawable. Picking sees one cell per glyph, spaces included: its advance wide (to the
	// next glyph's pen) and its line's slot high (from the descender up by the line pitch), within
	// the text box; so a ligature answers its first character and a color glyph one index for all
	// its layers. For a Text whose placement depends on the view, the cells are where the picking
	// camera's placement draws them (accept(NodeVisitor&)).
	std::size_t getCharacterIndex(const osgUtil::LineSegmentIntersector::Intersection& hit) const;

	// osgText's text box in local units, aligned: the glyphs' ink boxes, the pen of each blank
	// glyph and the alignment point (the origin).
	const osg::BoundingBox& getTextBoundingBox() const { return _textBox; }

	// The matrix from local units to object space, for the view of `state` (its model-view
	// matrix, projection and viewport) or, without one, the part that depends on no view
	// (osgText's); returns whether the placement depends on the view.
	bool computeMatrix(osg::Matrix& matrix, osg::State* state = nullptr) const;

	// The text box through the placement; for SCREEN_COORDS, which has no bound in object space,
	// the position only: such a Text culls itself per camera (with culling inactive on it).
	osg::BoundingBox computeBoundingBox() const override;
	// Draws with the view's placement applied to the model-view matrix.
	void drawImplementation(osg::RenderInfo& renderInfo) const override;
	// For SCREEN_COORDS, a cull traversal culls it and widens the near/far range with its box
	// in that camera's placement. When the placement depends on the view (SCREEN, auto-rotation,
	// the screen size modes), an IntersectionVisitor with a LineSegmentIntersector below a Camera
	// with a viewport (a pick in window coordinates) intersects the glyph cells where that
	// camera's placement draws them. OSG 3.6.5's IntersectionVisitor reaches this only for a Text
	// that is a child of a Group (osg::Drawable is a Node): under an osg::Geode it intersects the
	// drawables itself, through accept(PrimitiveFunctor) and the bound, which have no camera.
	void accept(osg::NodeVisitor& visitor) override;
	// Two triangles per glyph cell (getCharacterIndex) in object space, through the placement
	// that depends on no view: what intersectors pick.
	void accept(osg::PrimitiveFunctor& functor) const override;
	using ShapeDrawable::accept;

protected:
	~Text() override = default;

private:
	void layout();
	// The layers and, with a color gradient, each layer's gradient box (ShapeDrawable::setColorGradient).
	slughorn::CompositeShape buildComposite(std::vector<osg::Vec4>& gradientBoxes);
	slughorn::Color colorOf(std::size_t cluster) const;
	double snapped(double x) const;
	// Puts the backdrop's layers under the glyph layers of `composite`.
	void addBackdrop(slughorn::CompositeShape& composite);
	// Puts the draw mode's box, frame and cross under the layers of `composite` (and, without
	// TEXT, removes those).
	void addDecorations(slughorn::CompositeShape& composite);
	// Recompiles when the layer count, the atlas or whether there is a color gradient changed,
	// else rewrites the layers that differ.
	void apply(slughorn::CompositeShape&& composite, std::vector<osg::Vec4>&& gradientBoxes, bool newAtlas);
	struct CameraView;

	// Where picking finds a glyph (local units) and the byte index of its first character.
	struct Cell {
		osg::Vec2 min;
		osg::Vec2 max;
		std::size_t cluster;
	};

	// The placement for a camera, or without one the part that depends on no view.
	osg::Matrix placement(const CameraView* view) const;
	bool dependsOnView() const { return _autoRotateToScreen || _characterSizeMode != OBJECT_COORDS; }
	// The local box that bounds what is drawn: the text box and the glyphs' quads.
	osg::BoundingBox localBounds() const;
	// Placement changes move the bound only.
	void placementChanged();
	// accept(NodeVisitor&)'s pick in the view of the visitor's camera; false (nothing done) when
	// the visitor has no camera view or no line segment.
	bool pickInView(osgUtil::IntersectionVisitor& visitor);

	osg::ref_ptr<Font> _font;
	std::string _text;
	osg::Vec4 _color{1, 1, 1, 1};
	std::vector<ColorRange> _colorRanges;
	ColorGradientMode _colorGradientMode = SOLID;
	// Top left, bottom left, bottom right, top right.
	std::array<osg::Vec4, 4> _colorGradientCorners{osg::Vec4(1, 0, 0, 1), osg::Vec4(0, 1, 0, 1), osg::Vec4(0, 0, 1, 1), osg::Vec4(1, 1, 1, 1)};
	osg::Vec3 _position;
	osg::Quat _rotation;
	AxisAlignment _axisAlignment = XY_PLANE;
	bool _autoRotateToScreen = false;
	float _characterHeight = 32;
	float _aspectRatio = 1;
	CharacterSizeMode _characterSizeMode = OBJECT_COORDS;
	float _maximumScreenCharacterHeight = 32;
	AlignmentType _alignment = BASE_LINE;
	float _lineSpacing = 0;
	float _maximumWidth = 0;
	float _maximumHeight = 0;
	Font::Direction _direction = Font::Direction::Auto;
	bool _vertical = false;
	bool _kerning = true;
	BackdropType _backdropType = NONE;
	float _backdropHorizontalOffset = 0.07f;
	float _backdropVerticalOffset = 0.07f;
	osg::Vec4 _backdropColor{0, 0, 0, 1};
	unsigned int _drawMode = TEXT;
	float _boundingBoxMargin = 0;
	osg::Vec4 _boundingBoxColor{0, 0, 0, 0.5f};
	PixelAlign _pixelAlign;
	std::vector<double> _lineAdvances;
	osg::BoundingBox _textBox;
	std::vector<Cell> _cells;
};

} // namespace osgSlug
