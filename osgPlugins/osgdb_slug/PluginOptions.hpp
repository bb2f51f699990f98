#pragma once

// The options of the osgdb_slug plugin, parsed from an osgDB option string such as
//   composite=ring size=2 path=gl3
//   text="Hello world\nsecond line" grid=16 color=#ff8000 background=0.1,0.1,0.2
// split into words by OptionWords.hpp's quoting rule. osgDB hands every plugin the same string,
// so words that are not this plugin's options are collected for the reader to warn about, not
// refused.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <slughorn/color.hpp>
#include <slughorn/key.hpp>

namespace osgSlugPlugin {

// The drawable class the scene is made of.
enum class DrawPath : uint8_t {
	// osgSlug::ShapeDrawable preferring SSBO: each context draws through the SSBO path when it has
	// GL 4.3, else through GL3, decided at its first draw (the default).
	Auto,
	// osgSlug::SSBOShapeDrawable, for code that looks for that class. It follows the same rule:
	// osgSlug has no SSBO-only drawable (one would draw nothing below GL 4.3).
	SSBO,
	// osgSlug::GL3ShapeDrawable: the GL3 path (GL 3.3) on every context.
	GL3
};

// The format of an atlas written to a stream (a file's format comes from its extension).
enum class StreamFormat : uint8_t { Binary, JSON };

struct PluginOptions {
	// Only this composite (or shape) of the atlas.
	std::optional<slughorn::Key> composite;
	// The codepoints of a text to lay out from the atlas's glyphs ('\n' starts a new line).
	std::optional<std::vector<uint32_t>> text;
	DrawPath path = DrawPath::Auto;
	// Columns of the grid of composites or shapes; nothing = about as many as rows.
	std::optional<uint32_t> gridColumns;
	// World units per em: scales every layer (and its position) of what is shown.
	double size = 1.0;
	// readImage: pixels per em of the picture.
	double pixelsPerEm = 64.0;
	// Multiplies every layer's color (straight RGBA), so the white shapes of a font take it.
	slughorn::Color color{1, 1, 1, 1};
	// The clear color of the scene's render stage (an osg::ClearNode); nothing: the viewer's own.
	std::optional<slughorn::Color> background;
	// osgSlug::setTextMode on the scene's StateSet.
	bool textMode = false;
	// osgSlug::setQualityMode on the scene's StateSet; readImage: the CPU renderer's quality.
	bool exact = false;
	// osgSlug::setDebugMode on the scene's StateSet; nothing: as OSGSLUG_DEBUG leaves it.
	std::optional<int> debugMode;
	// Stand the atlas plane up into the x-z plane (a rotation above the Geode); off: leave it in x-y.
	bool upright = true;
	StreamFormat streamFormat = StreamFormat::Binary;
	// The words that are none of this plugin's options, in the order given.
	std::vector<std::string> unknownWords;
};

// This plugin's options from an option string. Throws std::invalid_argument naming the option,
// its value and what the option takes (a bad key, grid=0, size=-1, path=gl2, color=red,
// debug=7, composite= with text=), or naming a quote that is not closed.
PluginOptions parseOptions(std::string_view options);

} // namespace osgSlugPlugin
