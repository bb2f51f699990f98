#pragma once

#include <string>
#include <vector>

namespace slughorn::cli {

inline constexpr const char* RENDER_SYNOPSIS =
	"render <atlas|font> <key> [out.png] [--size N] [--margin M] [--reference] [--quality rays|exact] [--raw out.f32] [--em-box x0 y0 x1 y1]";
inline constexpr const char* RENDER_HELP =
	"usage: slughorn render <atlas|font> <key> [out.png] [options]\n"
	"\n"
	"Renders a shape's coverage on the CPU (the shader's math, through the band lists) into a\n"
	"grayscale PNG, dark on white; a composite renders all its visible layers in their colors and\n"
	"gradients (render::renderComposite), composited over white.\n"
	"<atlas> is a .slug or .slugb file; any other path is a font whose glyph for <key> is loaded:\n"
	"its color layers (COLRv1 or COLRv0, first palette) where it has them, else its outline.\n"
	"\n"
	"  <key>              U+XXXX, one character (its codepoint), or a name\n"
	"  out.png            the PNG (default: <key>.png; none when only --raw is given)\n"
	"  --size N           image width and height in pixels (default 256)\n"
	"  --margin M         empty border on each side, as a fraction of the size (default 0.05)\n"
	"  --reference        evaluate every curve per pixel instead of the band lists (shapes only)\n"
	"  --quality Q        rays (default: two rays through each pixel's center, the shader's) or\n"
	"                     exact (the area of the outline inside each pixel's square)\n"
	"  --raw out.f32      also write the coverage as little-endian float32, row-major, top row first\n"
	"  --em-box x0 y0 x1 y1  the N x N grid covers exactly this em-space window: pixel (i, j) is\n"
	"                     centered at (x0 + (j + 0.5)(x1 - x0)/N, y1 - (i + 0.5)(y1 - y0)/N);\n"
	"                     a composite keeps the window's aspect on square pixels, its longer\n"
	"                     side N pixels (--em-box 0 0 1 H/W frames an imported SVG's viewport)\n"
	"\n"
	"Prints one line: image size, pixels per em, and for a shape its curve count and the curves\n"
	"evaluated per pixel, for a composite its layer and curve counts. --raw holds a composite's\n"
	"alpha.\n";

// Runs `slughorn render` with the arguments after the subcommand; returns the exit code.
// Throws UsageError for a malformed command line and std::exception for failures.
int runRender(const std::vector<std::string>& args);

} // namespace slughorn::cli
