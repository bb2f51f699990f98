#pragma once

#include <string>
#include <vector>

namespace slughorn::cli {

inline constexpr const char* LIST_SYNOPSIS = "list <atlas> [--shapes | --composites]";
inline constexpr const char* LIST_HELP =
	"usage: slughorn list <atlas> [--shapes | --composites]\n"
	"\n"
	"Prints every key, one per line, in atlas order: \"shape <key>\" then \"composite <key>\";\n"
	"with --shapes or --composites only the keys of that kind, without the prefix.\n";

int runList(const std::vector<std::string>& args);

} // namespace slughorn::cli
