#pragma once

#include <string>
#include <vector>

#include "progress.hpp"

namespace slughorn::cli {

inline constexpr const char* FONT_SYNOPSIS =
	"font <font> <out.slug|out.slugb> [--ascii | --range U+XXXX-U+YYYY | --chars STR | --all] [--text STR]... "
	"[--max-rows N] [--progress | --quiet]\n"
	"       slughorn font <font> --append <atlas> [out.slug|out.slugb] [selection] [--text STR]...";
inline constexpr const char* FONT_HELP =
	"usage: slughorn font <font> <out.slug|out.slugb> [selection] [--text STR]... [--max-rows N] [--progress | --quiet]\n"
	"       slughorn font <font> --append <atlas> [out.slug|out.slugb] [selection] [--text STR]...\n"
	"\n"
	"Loads glyphs with the FreeType backend, builds an atlas and writes it (format by extension).\n"
	"\n"
	"  --ascii                 printable ASCII, U+0020..U+007E (the default without --text)\n"
	"  --range U+XXXX-U+YYYY   every codepoint of the range that the font has\n"
	"  --chars STR             the characters of STR (UTF-8)\n"
	"  --all                   every glyph of the font's character map\n"
	"  --text STR              exactly the glyphs that laying STR out takes (HarfBuzz shaping: ligatures,\n"
	"                          contextual forms, bidi), keyed as osgSlug::Font keys them; repeatable,\n"
	"                          and added to the selection above\n"
	"  --append ATLAS          add the glyphs to the atlas file ATLAS (keys it has are skipped); the\n"
	"                          glyphs it has keep their texels, the new ones are packed after them.\n"
	"                          Writes ATLAS back, or the output when one is given\n"
	"  --max-rows N            fail rather than let a texture grow past N rows (the target GPU's\n"
	"                          GL_MAX_TEXTURE_SIZE; 16384 by default)\n"
	SLUGHORN_CLI_PROGRESS_HELP;

int runFont(const std::vector<std::string>& args);

} // namespace slughorn::cli
