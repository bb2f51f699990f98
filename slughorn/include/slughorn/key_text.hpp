#pragma once

// How a key is typed (command lines, plugin options, demo arguments): one rule everywhere.

#include <string_view>

#include "key.hpp"

namespace slughorn {

// A typed key: "U+XXXX" (1 to 6 hex digits, "u+" too) is that codepoint; a single UTF-8
// character ("g", "é", "5") is its codepoint; anything else that is valid UTF-8 is a name
// ("ring", "65"). Throws std::invalid_argument quoting the text when it is empty, not valid
// UTF-8, or a U+ form that is not a Unicode scalar value (above U+10FFFF, or a surrogate).
Key parseKeyText(std::string_view text);

} // namespace slughorn
