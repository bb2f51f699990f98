#pragma once

#include <string>
#include <vector>

#include "progress.hpp"

namespace slughorn::cli {

inline constexpr const char* TEXT_SYNOPSIS =
	"text <font> <string> <out.png|out.svg> [--size PX] [--width PX] [--color RRGGBB[AA]] [--background RRGGBB[AA]] "
	"[--features LIST] [--quality rays|exact] [--svg] [--progress | --quiet]";
inline constexpr const char* TEXT_HELP =
	"usage: slughorn text <font> <string> <out.png|out.svg> [options]\n"
	"\n"
	"Lays a UTF-8 string out as hb-view does and renders it with the CPU renderer into a PNG:\n"
	"shaped by HarfBuzz (kerning, ligatures, contextual forms, marks), bidi and line breaks by\n"
	"slughorn::text::layout ('\\n' in the string, UAX #14 opportunities at --width). Glyphs with\n"
	"COLRv1/COLRv0 layers draw in their colors (first palette). Lines are the font's line height\n"
	"apart (ascender + descender + line gap); the image is the lines' box with a margin of a\n"
	"quarter em (rounded up to whole pixels) on every side: the first baseline lies that margin\n"
	"plus the ascender below the top edge, lines start that margin from the left edge.\n"
	"\n"
	"  --size PX               pixels per em (default 48)\n"
	"  --width PX              wrap lines longer than PX pixels; the image is PX wide plus margins\n"
	"  --color RRGGBB[AA]      the text's color (default 000000)\n"
	"  --background RRGGBB[AA] what the text is drawn over (default ffffff; alpha 00: transparent)\n"
	"  --features LIST         OpenType features, as hb-view's: liga,-kern,smcp=1,...\n"
	"  --quality Q             rays (default: two rays through each pixel's center) or exact\n"
	"                          (the area of the outline inside each pixel's square)\n"
	"  --svg                   write the glyphs' curves as filled SVG paths in pixel units instead\n"
	"                          of rendering them (a gradient layer takes its gradient's color at\n"
	"                          the middle of its shape)\n"
	SLUGHORN_CLI_PROGRESS_HELP
	"\n"
	"Prints one line: image size, pixels per em, line and glyph counts.\n";

int runText(const std::vector<std::string>& args);

} // namespace slughorn::cli
