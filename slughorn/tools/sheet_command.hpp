#pragma once

#include <string>
#include <vector>

#include "progress.hpp"

namespace slughorn::cli {

inline constexpr const char* SHEET_SYNOPSIS = "sheet <atlas> <out.png> [--cell PX] [--columns N] [--progress | --quiet]";
inline constexpr const char* SHEET_HELP =
	"usage: slughorn sheet <atlas> <out.png> [--cell PX] [--columns N] [--progress | --quiet]\n"
	"\n"
	"Draws every shape of a .slug or .slugb atlas, in atlas order, in a grid of labelled cells\n"
	"(dark on white, by the CPU renderer: render::renderComposite). All shapes share one scale:\n"
	"the largest em box spans 90% of a cell; each shape's em box is centered in its cell; the\n"
	"label under it is its key.\n"
	"\n"
	"  --cell PX               cell width and height in pixels (default 64)\n"
	"  --columns N             cells per row (default: about as many as rows)\n"
	SLUGHORN_CLI_PROGRESS_HELP;

int runSheet(const std::vector<std::string>& args);

} // namespace slughorn::cli
