#pragma once

#include <string>
#include <vector>

namespace slughorn::cli {

inline constexpr const char* CONVERT_SYNOPSIS = "convert <in> <out.slug|out.slugb>";
inline constexpr const char* CONVERT_HELP =
	"usage: slughorn convert <in> <out.slug|out.slugb>\n"
	"\n"
	"Reads any atlas file this tool reads (.slug, .slugb, slughorn 1.x files) and writes it in\n"
	"the format of the output's extension.\n";

int runConvert(const std::vector<std::string>& args);

} // namespace slughorn::cli
