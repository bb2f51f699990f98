#pragma once

#include <string>
#include <vector>

namespace slughorn::cli {

inline constexpr const char* FONT_SYNOPSIS =
	"font <font> <out.slug|out.slugb> [--ascii | --range U+XXXX-U+YYYY | --chars STR | --all] [--progress]";
inline constexpr const char* FONT_HELP =
	"usage: slughorn font <font> <out.slug|out.slugb> [selection] [--progress]\n"
	"\n"
	"Loads glyphs with the FreeType backend, builds an atlas and writes it (format by extension).\n"
	"\n"
	"  --ascii                 printable ASCII, U+0020..U+007E (the default)\n"
	"  --range U+XXXX-U+YYYY   every codepoint of the range that the font has\n"
	"  --chars STR             the characters of STR (UTF-8)\n"
	"  --all                   every glyph of the font's character map\n"
	"  --progress              a progress bar on stderr (shown anyway when stderr is a terminal)\n";

int runFont(const std::vector<std::string>& args);

} // namespace slughorn::cli
