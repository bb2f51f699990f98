#pragma once

#include <string>
#include <vector>

namespace slughorn::cli {

inline constexpr const char* SVG_IMPORT_SYNOPSIS = "svg-import <icon.svg> [more.svg ...] <out.slug|out.slugb>";
inline constexpr const char* SVG_IMPORT_HELP =
	"usage: slughorn svg-import <icon.svg> [more.svg ...] <out.slug|out.slugb>\n"
	"\n"
	"Imports SVG files into one new atlas: each file becomes a composite keyed by its stem\n"
	"(stem_2, ... when a stem repeats), each element with an id also '<stem>#<id>'. 1 em is the\n"
	"viewport's width, y up, so 'slughorn render out.slugb <stem> --em-box 0 0 1 H/W' frames\n"
	"what an SVG viewer shows. Warnings (malformed path data, unsupported features) go to\n"
	"stderr; malformed XML fails the command.\n";

int runSvgImport(const std::vector<std::string>& args);

} // namespace slughorn::cli
