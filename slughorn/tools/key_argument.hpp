#pragma once

#include <string_view>

#include "slughorn/key.hpp"

namespace slughorn::cli {

// A key typed on the command line (slughorn::parseKeyText: U+XXXX, one character, or a name);
// throws UsageError naming the argument when it is malformed.
Key parseKeyArgument(std::string_view argument);

} // namespace slughorn::cli
