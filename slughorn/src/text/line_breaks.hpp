#pragma once

// Line-breaking opportunities (UAX #14) through libunibreak.

#include <cstdint>
#include <vector>

namespace slughorn::text::detail {

enum class BreakAfter : uint8_t { Must, Allow, Never };

// For each codepoint, whether a line must, may or must not break after it.
std::vector<BreakAfter> lineBreaks(const std::vector<uint32_t>& codepoints);

} // namespace slughorn::text::detail
