#pragma once

// CSS Color 3 values: the 147 names, transparent, #rgb, #rrggbb (and CSS 4's #rgba, #rrggbbaa,
// which icon editors write), rgb()/rgba() with numbers or percentages, hsl()/hsla().
// currentColor is resolved by the cascade (style_cascade.hpp), not here.

#include <optional>
#include <string_view>

#include "slughorn/color.hpp"

namespace slughorn::svg {

// The straight RGBA color `text` names (case-insensitive keywords), or nothing.
std::optional<Color> parseColor(std::string_view text);

} // namespace slughorn::svg
