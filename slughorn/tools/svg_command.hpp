#pragma once

#include <string>
#include <vector>

namespace slughorn::cli {

inline constexpr const char* SVG_SYNOPSIS = "svg <atlas|font> <key> [out.svg] [--size N]";
inline constexpr const char* SVG_HELP =
	"usage: slughorn svg <atlas|font> <key> [out.svg] [--size N]\n"
	"\n"
	"Writes a shape as the GPU sees it: the curves decoded from the band lists (blue), their\n"
	"on-curve points (black dots) and control points (orange squares), the em box (gray) and the\n"
	"band boundaries (red, dashed: horizontal bands split y, vertical bands split x).\n"
	"\n"
	"  out.svg    the SVG (default: <key>.svg)\n"
	"  --size N   the image's larger side in pixels (default 512)\n";

int runSvg(const std::vector<std::string>& args);

} // namespace slughorn::cli
