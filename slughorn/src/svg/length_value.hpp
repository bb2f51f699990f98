#pragma once

// SVG lengths: a number with an optional unit (px, pt, pc, mm, cm, in, em, ex, %), in user units.

#include <optional>
#include <string_view>

namespace slughorn::svg {

// User units per unit; em and ex take the CSS default font size (16 px), % takes `percentBase`
// (the viewport's width, height or normalized diagonal). Nothing for a malformed length.
std::optional<double> parseLength(std::string_view text, double percentBase);

// A plain number (no unit), or nothing.
std::optional<double> parseNumber(std::string_view text);

// A number or percentage as a fraction (gradient offsets, opacities): "50%" -> 0.5.
std::optional<double> parseFraction(std::string_view text);

} // namespace slughorn::svg
