#pragma once

// Base64 (RFC 4648, standard alphabet, '=' padding), for the buffers of .slug files.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace slughorn {

// Appends the base64 of `bytes` to `text`.
void base64Append(std::span<const uint8_t> bytes, std::string& text);

// The decoded bytes, or nothing when `text` is not canonical padded base64 (wrong length,
// a character outside the alphabet, misplaced padding).
std::optional<std::vector<uint8_t>> base64Decode(std::string_view text);

} // namespace slughorn
