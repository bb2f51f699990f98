// osgSlug::Text in scene files: every property that has a setter, in osgText's names, and its
// font as the font file, face and key offset with its atlas (written once, shared: the glyphs
// loaded so far), fallbacks included. The layers are not written: the Text lays itself out again
// when read. A font file that does not open where it was saved leaves the Text on the default
// font, with a warning naming it.

#include <algorithm>
#include <exception>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include <osg/Notify>
#include <osg/observer_ptr>
#include <osgDB/InputStream>
#include <osgDB/ObjectWrapper>
#include <osgDB/OutputStream>
#include <osgDB/Serializer>
#include <osgSlug/Text.hpp>

#include "StreamValues.hpp"

namespace {

using osgSlug::Font;
using osgSlug::Text;

// The fonts read so far, by atlas, file, face and key offset: the Texts of one font in a scene
// share one Font again, as they did when saved.
osg::ref_ptr<Font> openFont(const std::string& path, osgSlug::Atlas* atlas, uint32_t keyOffset, unsigned int face) {
	using Id = std::tuple<const osgSlug::Atlas*, std::string, uint32_t, unsigned int>;
	static std::mutex mutex;
	static std::map<Id, osg::observer_ptr<Font>> fonts;
	std::lock_guard<std::mutex> lock(mutex);
	osg::ref_ptr<Font> font;

	if(const auto found = fonts.find(Id(atlas, path, keyOffset, face)); found != fonts.end() && found->second.lock(font)) return font;

	// Fonts no scene holds any more leave the map.
	std::erase_if(fonts, [](const auto& entry) { return !entry.second.valid(); });

	osg::observer_ptr<Font>& known = fonts[Id(atlas, path, keyOffset, face)];

	font = new Font(path, atlas, keyOffset, face);
	known = font;

	return font;
}

void writeFontFile(osgDB::OutputStream& os, const Font& font) {
	os.writeWrappedString(font.path());
	os << font.faceIndex() << font.keyOffset() << std::endl;
}

struct FontFile {
	std::string path;
	unsigned int face = 0;
	uint32_t keyOffset = 0;
};

FontFile readFontFile(osgDB::InputStream& is) {
	FontFile file;

	is.readWrappedString(file.path);
	is >> file.face >> file.keyOffset;

	return file;
}

bool checkFont(const Text& text) {
	return text.getFont() != nullptr;
}

bool writeFont(osgDB::OutputStream& os, const Text& text) {
	const Font& font = *text.getFont();

	writeFontFile(os, font);
	os.writeObject(font.getAtlas());
	os << static_cast<unsigned int>(font.getFallbacks().size()) << os.BEGIN_BRACKET << std::endl;

	for(const osg::ref_ptr<Font>& fallback : font.getFallbacks()) writeFontFile(os, *fallback);

	os << os.END_BRACKET << std::endl;

	return true;
}

bool readFont(osgDB::InputStream& is, Text& text) {
	const FontFile file = readFontFile(is);
	const osg::ref_ptr<osgSlug::Atlas> atlas = is.readObjectOfType<osgSlug::Atlas>();
	unsigned int count = 0;
	std::vector<FontFile> fallbacks;

	is >> count >> is.BEGIN_BRACKET;

	for(unsigned int i = 0; i < count && !is.getException(); i++) fallbacks.push_back(readFontFile(is));

	is >> is.END_BRACKET;

	if(is.getException()) return false;

	if(!atlas) {
		is.throwException("osgSlug::Text '" + text.getName() + "': its font '" + file.path + "' has no atlas");
		return false;
	}

	try {
		const osg::ref_ptr<Font> font = openFont(file.path, atlas.get(), file.keyOffset, file.face);

		for(const FontFile& f : fallbacks) {
			const osg::ref_ptr<Font> fallback = openFont(f.path, atlas.get(), f.keyOffset, f.face);

			if(std::find_if(font->getFallbacks().begin(), font->getFallbacks().end(), [&](const osg::ref_ptr<Font>& known) { return known == fallback; }) ==
				font->getFallbacks().end())
				font->addFallback(fallback.get());
		}

		text.setFont(font.get());
	} catch(const std::exception& error) {
		OSG_WARN << "osgSlug::Text '" << text.getName() << "' in a scene file: " << error.what() << "; the Text draws with the default font" << std::endl;
	}

	return true;
}

bool checkText(const Text& text) {
	return !text.getText().empty();
}

bool writeText(osgDB::OutputStream& os, const Text& text) {
	os.writeWrappedString(text.getText());
	os << std::endl;

	return true;
}

bool readText(osgDB::InputStream& is, Text& text) {
	std::string utf8;

	is.readWrappedString(utf8);

	if(is.getException()) return false;

	text.setText(utf8);

	return true;
}

bool checkCharacterSize(const Text&) {
	return true;
}

bool writeCharacterSize(osgDB::OutputStream& os, const Text& text) {
	os << text.getCharacterHeight() << text.getCharacterAspectRatio() << std::endl;

	return true;
}

bool readCharacterSize(osgDB::InputStream& is, Text& text) {
	float height = 0, aspect = 0;

	is >> height >> aspect;

	if(is.getException()) return false;

	text.setCharacterSize(height, aspect);

	return true;
}

bool checkBackdropOffset(const Text&) {
	return true;
}

bool writeBackdropOffset(osgDB::OutputStream& os, const Text& text) {
	os << text.getBackdropHorizontalOffset() << text.getBackdropVerticalOffset() << std::endl;

	return true;
}

bool readBackdropOffset(osgDB::InputStream& is, Text& text) {
	float horizontal = 0, vertical = 0;

	is >> horizontal >> vertical;

	if(is.getException()) return false;

	text.setBackdropOffset(horizontal, vertical);

	return true;
}

bool checkColorGradientCorners(const Text&) {
	return true;
}

bool writeColorGradientCorners(osgDB::OutputStream& os, const Text& text) {
	os << text.getColorGradientTopLeft() << text.getColorGradientBottomLeft() << text.getColorGradientBottomRight() << text.getColorGradientTopRight()
	   << std::endl;

	return true;
}

bool readColorGradientCorners(osgDB::InputStream& is, Text& text) {
	osg::Vec4 topLeft, bottomLeft, bottomRight, topRight;

	is >> topLeft >> bottomLeft >> bottomRight >> topRight;

	if(is.getException()) return false;

	text.setColorGradientCorners(topLeft, bottomLeft, bottomRight, topRight);

	return true;
}

bool checkColorRanges(const Text& text) {
	return !text.getColorRanges().empty();
}

bool writeColorRanges(osgDB::OutputStream& os, const Text& text) {
	os << static_cast<unsigned int>(text.getColorRanges().size()) << os.BEGIN_BRACKET << std::endl;

	for(const Text::ColorRange& range : text.getColorRanges()) {
		// Byte offsets into the text, which a scene file holds in 32 bits.
		os << static_cast<unsigned int>(range.begin) << static_cast<unsigned int>(range.end);
		osgSlug::serializers::write(os, range.color);
		os << std::endl;
	}

	os << os.END_BRACKET << std::endl;

	return true;
}

bool readColorRanges(osgDB::InputStream& is, Text& text) {
	unsigned int count = 0;

	is >> count >> is.BEGIN_BRACKET;
	text.clearColorRanges();

	for(unsigned int i = 0; i < count && !is.getException(); i++) {
		unsigned int begin = 0, end = 0;

		is >> begin >> end;

		const slughorn::Color c = osgSlug::serializers::readColor(is);

		if(!is.getException()) text.addColorRange(std::size_t(begin), std::size_t(end), osg::Vec4(c.r, c.g, c.b, c.a));
	}

	is >> is.END_BRACKET;

	return !is.getException();
}

// The two enum classes, by name.
const char* const DIRECTIONS[] = {"AUTO", "LEFT_TO_RIGHT", "RIGHT_TO_LEFT"};
const char* const PIXEL_ALIGNS[] = {"NONE", "ROUND", "HALF_PIXEL"};

template<std::size_t N>
bool readName(osgDB::InputStream& is, const char* const (&names)[N], const char* what, unsigned int& index) {
	std::string name;

	is >> name;

	if(is.getException()) return false;

	for(index = 0; index < N; index++)
		if(name == names[index]) return true;

	is.throwException(std::string("osgSlug::Text: '") + name + "' is no " + what);

	return false;
}

bool checkDirection(const Text&) {
	return true;
}

bool writeDirection(osgDB::OutputStream& os, const Text& text) {
	os << std::string(DIRECTIONS[static_cast<unsigned int>(text.getDirection())]) << std::endl;

	return true;
}

bool readDirection(osgDB::InputStream& is, Text& text) {
	unsigned int index = 0;

	if(!readName(is, DIRECTIONS, "direction", index)) return false;

	text.setDirection(Font::Direction(index));

	return true;
}

bool checkPixelAlign(const Text&) {
	return true;
}

bool writePixelAlign(osgDB::OutputStream& os, const Text& text) {
	os << std::string(PIXEL_ALIGNS[static_cast<unsigned int>(text.getPixelAlign())]) << std::endl;

	return true;
}

bool readPixelAlign(osgDB::InputStream& is, Text& text) {
	unsigned int index = 0;

	if(!readName(is, PIXEL_ALIGNS, "pixel alignment", index)) return false;

	text.setPixelAlign(Text::PixelAlign(index));

	return true;
}

} // namespace

// The font first and the text last, so that the properties between lay out once each over the
// right font.
REGISTER_OBJECT_WRAPPER(osgSlug_Text, new osgSlug::Text, osgSlug::Text, "osg::Object osg::Node osg::Drawable osgSlug::Text") {
	ADD_USER_SERIALIZER(Font);
	ADD_VEC4_SERIALIZER(Color, osg::Vec4(1.0f, 1.0f, 1.0f, 1.0f));
	ADD_USER_SERIALIZER(ColorRanges);
	BEGIN_ENUM_SERIALIZER(ColorGradientMode, SOLID);
	ADD_ENUM_VALUE(SOLID);
	ADD_ENUM_VALUE(PER_CHARACTER);
	ADD_ENUM_VALUE(OVERALL);
	END_ENUM_SERIALIZER();
	ADD_USER_SERIALIZER(ColorGradientCorners);
	ADD_VEC3_SERIALIZER(Position, osg::Vec3());
	ADD_QUAT_SERIALIZER(Rotation, osg::Quat());
	BEGIN_ENUM_SERIALIZER(AxisAlignment, XY_PLANE);
	ADD_ENUM_VALUE(XY_PLANE);
	ADD_ENUM_VALUE(REVERSED_XY_PLANE);
	ADD_ENUM_VALUE(XZ_PLANE);
	ADD_ENUM_VALUE(REVERSED_XZ_PLANE);
	ADD_ENUM_VALUE(YZ_PLANE);
	ADD_ENUM_VALUE(REVERSED_YZ_PLANE);
	ADD_ENUM_VALUE(SCREEN);
	ADD_ENUM_VALUE(USER_DEFINED_ROTATION);
	END_ENUM_SERIALIZER();
	ADD_BOOL_SERIALIZER(AutoRotateToScreen, false);
	ADD_USER_SERIALIZER(CharacterSize);
	BEGIN_ENUM_SERIALIZER(CharacterSizeMode, OBJECT_COORDS);
	ADD_ENUM_VALUE(OBJECT_COORDS);
	ADD_ENUM_VALUE(SCREEN_COORDS);
	ADD_ENUM_VALUE(OBJECT_COORDS_WITH_MAXIMUM_SCREEN_SIZE_CAPPED_BY_FONT_HEIGHT);
	END_ENUM_SERIALIZER();
	ADD_FLOAT_SERIALIZER(MaximumScreenCharacterHeight, 32.0f);
	BEGIN_ENUM_SERIALIZER2(Alignment, osgSlug::Text::AlignmentType, BASE_LINE);
	ADD_ENUM_VALUE(LEFT_TOP);
	ADD_ENUM_VALUE(LEFT_CENTER);
	ADD_ENUM_VALUE(LEFT_BOTTOM);
	ADD_ENUM_VALUE(CENTER_TOP);
	ADD_ENUM_VALUE(CENTER_CENTER);
	ADD_ENUM_VALUE(CENTER_BOTTOM);
	ADD_ENUM_VALUE(RIGHT_TOP);
	ADD_ENUM_VALUE(RIGHT_CENTER);
	ADD_ENUM_VALUE(RIGHT_BOTTOM);
	ADD_ENUM_VALUE(LEFT_BASE_LINE);
	ADD_ENUM_VALUE(CENTER_BASE_LINE);
	ADD_ENUM_VALUE(RIGHT_BASE_LINE);
	ADD_ENUM_VALUE(LEFT_BOTTOM_BASE_LINE);
	ADD_ENUM_VALUE(CENTER_BOTTOM_BASE_LINE);
	ADD_ENUM_VALUE(RIGHT_BOTTOM_BASE_LINE);
	END_ENUM_SERIALIZER();
	ADD_FLOAT_SERIALIZER(LineSpacing, 0.0f);
	ADD_FLOAT_SERIALIZER(MaximumWidth, 0.0f);
	ADD_FLOAT_SERIALIZER(MaximumHeight, 0.0f);
	BEGIN_ENUM_SERIALIZER(Layout, LEFT_TO_RIGHT);
	ADD_ENUM_VALUE(LEFT_TO_RIGHT);
	ADD_ENUM_VALUE(RIGHT_TO_LEFT);
	ADD_ENUM_VALUE(VERTICAL);
	END_ENUM_SERIALIZER();
	ADD_USER_SERIALIZER(Direction);
	BEGIN_ENUM_SERIALIZER(BackdropType, NONE);
	ADD_ENUM_VALUE(DROP_SHADOW_BOTTOM_RIGHT);
	ADD_ENUM_VALUE(DROP_SHADOW_CENTER_RIGHT);
	ADD_ENUM_VALUE(DROP_SHADOW_TOP_RIGHT);
	ADD_ENUM_VALUE(DROP_SHADOW_BOTTOM_CENTER);
	ADD_ENUM_VALUE(DROP_SHADOW_TOP_CENTER);
	ADD_ENUM_VALUE(DROP_SHADOW_BOTTOM_LEFT);
	ADD_ENUM_VALUE(DROP_SHADOW_CENTER_LEFT);
	ADD_ENUM_VALUE(DROP_SHADOW_TOP_LEFT);
	ADD_ENUM_VALUE(OUTLINE);
	ADD_ENUM_VALUE(NONE);
	END_ENUM_SERIALIZER();
	ADD_USER_SERIALIZER(BackdropOffset);
	ADD_VEC4_SERIALIZER(BackdropColor, osg::Vec4(0.0f, 0.0f, 0.0f, 1.0f));
	ADD_UINT_SERIALIZER(DrawMode, Text::TEXT);
	ADD_FLOAT_SERIALIZER(BoundingBoxMargin, 0.0f);
	ADD_VEC4_SERIALIZER(BoundingBoxColor, osg::Vec4(0.0f, 0.0f, 0.0f, 0.5f));
	ADD_BOOL_SERIALIZER(Kerning, true);
	ADD_USER_SERIALIZER(PixelAlign);
	ADD_USER_SERIALIZER(Text);
}
