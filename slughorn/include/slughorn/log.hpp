#pragma once

#include <functional>
#include <string>

namespace slughorn {

// Diagnostic levels passed to a LogCallback.
inline constexpr int LOG_INFO = 0;
inline constexpr int LOG_NOTICE = 1;
inline constexpr int LOG_WARN = 2;

// Receives diagnostics (level, message); an empty callback discards them.
using LogCallback = std::function<void(int level, const std::string& message)>;

} // namespace slughorn
