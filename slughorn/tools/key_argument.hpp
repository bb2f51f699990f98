#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace slughorn::cli {

// The largest Unicode scalar value.
inline constexpr uint32_t MAX_CODEPOINT = 0x10FFFF;

// A key argument as a codepoint: one UTF-8 character ("g", "é", "☃"; a single digit is that
// digit), "U+XXXX" (1 to 6 hex digits, "u+" too) or a decimal codepoint ("103"). Throws
// UsageError naming the argument when it is none of these or not a Unicode scalar value
// (above U+10FFFF, or a surrogate).
uint32_t parseKeyArgument(std::string_view argument);

// The codepoint when `text` is exactly one well-formed UTF-8 character (no overlong forms,
// surrogates or values above U+10FFFF); nothing otherwise.
std::optional<uint32_t> decodeSingleUtf8(std::string_view text);

} // namespace slughorn::cli
