#pragma once

#include <string>
#include <vector>

namespace slughorn::cli {

inline constexpr const char* INFO_SYNOPSIS = "info <atlas> [key]";
inline constexpr const char* INFO_HELP =
	"usage: slughorn info <atlas> [key]\n"
	"\n"
	"Without a key: counts of shapes, composites and gradients, texture sizes and every packing\n"
	"statistic. With a key (U+XXXX, one character, or a name): that shape's metrics, local frame,\n"
	"texture positions and bands, or that composite's layers.\n";

int runInfo(const std::vector<std::string>& args);

} // namespace slughorn::cli
