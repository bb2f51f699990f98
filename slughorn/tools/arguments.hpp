#pragma once

// Command-line parsing shared by the subcommands; malformed input throws UsageError.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "slughorn/color.hpp"
#include "slughorn/render.hpp"

namespace slughorn::cli {

// --name VALUE or --name=VALUE at args[i]; `i` moves past what was consumed.
std::optional<std::string> optionValue(const std::vector<std::string>& args, std::size_t& i, std::string_view name);

// An integer in [min, max] given to `option`.
uint32_t parseInteger(const std::string& text, std::string_view option, uint32_t min, uint32_t max);

// A finite number given to `option`.
double parseNumber(const std::string& text, std::string_view option);

// A color given to `option` as RRGGBB or RRGGBBAA (hex, '#' allowed before it), straight alpha.
Color parseColor(const std::string& text, std::string_view option);

// The value of --quality: "rays" (two rays per pixel) or "exact" (the area inside each pixel).
render::Quality parseQuality(const std::string& text);

// True for an argument that looks like an option ("-x", "--x"; "-" alone is not one).
bool isOption(const std::string& arg);

// An option that the command does not take: -h and --help ask for its help (HelpRequested; where
// an option takes a value, "--help" is that value), anything else is a UsageError.
[[noreturn]] void rejectOption(const std::string& arg);

// Checks the positional argument count: between `min` and `max`, else a UsageError naming `expected`.
void expectPositional(const std::vector<std::string>& positional, std::size_t min, std::size_t max, std::string_view expected);

} // namespace slughorn::cli
