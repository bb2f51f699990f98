#pragma once

#include <string>
#include <vector>

namespace slughorn::cli {

// One-line synopsis and full help of `slughorn render`.
inline constexpr const char* RENDER_SYNOPSIS = "render <font.ttf|.otf> <key> <out.png> [--size N] [--margin F] [--reference]";
inline constexpr const char* RENDER_HELP =
	"usage: slughorn render <font.ttf|.otf> <key> <out.png> [options]\n"
	"\n"
	"Loads one glyph with the FreeType backend, builds an atlas and renders the glyph's coverage\n"
	"on the CPU (the shader's math) into a grayscale PNG, dark on white.\n"
	"\n"
	"  <key>          one character (UTF-8), U+XXXX, or a decimal codepoint\n"
	"  --size N       image width and height in pixels (default 256)\n"
	"  --margin F     empty border on each side, as a fraction of the size (default 0.05)\n"
	"  --reference    evaluate every curve per pixel instead of the band lists\n"
	"\n"
	"Prints one line: image size, pixels per em, curve count and curves evaluated per pixel.\n";

// Runs `slughorn render` with the arguments after the subcommand; returns the exit code.
// Throws UsageError for a malformed command line and std::exception for failures.
int runRender(const std::vector<std::string>& args);

} // namespace slughorn::cli
