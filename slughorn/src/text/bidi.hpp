#pragma once

// The Unicode bidirectional algorithm (UAX #9) over one paragraph, through FriBiDi: each
// character's resolved embedding level, and the visual order of runs on a line.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "slughorn/text_layout.hpp"

namespace slughorn::text::detail {

struct Bidi {
	std::vector<uint8_t> levels;       // per codepoint, rules P2 to I2 and L1 parts 1-3
	std::vector<bool> trailingSpaces;  // per codepoint: whitespace or isolates, reset at a line end (L1 part 4)
	uint8_t baseLevel = 0;             // 0 left to right, 1 right to left
};

// Throws std::runtime_error when FriBiDi fails (it allocates).
Bidi resolveBidi(const std::vector<uint32_t>& codepoints, Direction base);

// The levels of codepoints [first, last) as one line: `bidi.levels` with the whitespace at the
// line's end reset to the paragraph level (L1 part 4).
std::vector<uint8_t> lineLevels(const Bidi& bidi, std::size_t first, std::size_t last);

// The visual order (left to right) of runs at `levels` in logical order (rule L2).
std::vector<std::size_t> visualOrder(const std::vector<uint8_t>& levels);

} // namespace slughorn::text::detail
