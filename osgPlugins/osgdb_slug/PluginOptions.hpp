#pragma once

// The options of the osgdb_slug plugin, parsed from an osgDB option string such as
//   composite=ring size=2 path=gl3
//   text="Hello world\nsecond line" grid=16
// Words are separated by spaces; double quotes keep spaces inside a value; \" \\ and \n are a
// quote, a backslash and a line break. Words that are not this plugin's options are left to
// other plugins (osgDB hands every plugin the same string).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <slughorn/key.hpp>

namespace osgSlugPlugin {

// The drawable class the scene is made of.
enum class DrawPath : uint8_t {
	SSBO, // osgSlug::SSBOShapeDrawable, GL 4.3 (the default)
	GL3   // osgSlug::GL3ShapeDrawable, GL 3.3
};

// The format of an atlas written to a stream (a file's format comes from its extension).
enum class StreamFormat : uint8_t { Binary, JSON };

struct PluginOptions {
	// Only this composite (or shape) of the atlas.
	std::optional<slughorn::Key> composite;
	// The codepoints of a text to lay out from the atlas's glyphs ('\n' starts a new line).
	std::optional<std::vector<uint32_t>> text;
	DrawPath path = DrawPath::SSBO;
	// Columns of the grid of composites or shapes; nothing = about as many as rows.
	std::optional<uint32_t> gridColumns;
	// World units per em: scales every layer (and its position) of what is shown.
	double size = 1.0;
	StreamFormat streamFormat = StreamFormat::Binary;
};

// Splits an option string into words by the quoting rule above; throws std::invalid_argument
// for an unterminated quote.
std::vector<std::string> splitOptionWords(std::string_view options);

// This plugin's options from an option string. Throws std::invalid_argument naming the option
// and what is wrong with its value (a bad key, grid=0, size=-1, path=gl2, composite= with text=).
PluginOptions parseOptions(std::string_view options);

} // namespace osgSlugPlugin
