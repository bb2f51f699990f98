#pragma once

// How a key is typed (command lines, plugin options, demo arguments): one rule everywhere.

#include <cstdint>
#include <string_view>
#include <vector>

#include "key.hpp"

namespace slughorn {

// The largest Unicode scalar value.
inline constexpr uint32_t MAX_UNICODE = 0x10FFFF;

// A typed key: "U+XXXX" (1 to 6 hex digits, "u+" too) is that codepoint; a single UTF-8
// character ("g", "é", "5") is its codepoint; anything else that is valid UTF-8 is a name
// ("ring", "65"). Throws std::invalid_argument quoting the text when it is empty, not valid
// UTF-8, or a U+ form that is not a Unicode scalar value (above U+10FFFF, or a surrogate).
Key parseKeyText(std::string_view text);

// The codepoints of UTF-8 text; throws std::invalid_argument at the first malformed sequence
// (overlong forms, surrogates, values above U+10FFFF, truncated sequences).
std::vector<uint32_t> decodeUtf8(std::string_view text);

} // namespace slughorn
