#pragma once

// The content digest of a .slugb file (FORMAT.md, "Content digest"): 64 bits over the atlas width
// and every bufferView's length and bytes, in order. It tells a reader that the bytes are the ones
// the writer wrote, so the costly cell-table check may be left out; it is not a signature.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace slughorn::serial::detail {

uint64_t contentDigest(uint32_t width, const std::vector<std::span<const uint8_t>>& views);

// As files store it: 16 lowercase hex digits.
std::string digestText(uint64_t digest);

} // namespace slughorn::serial::detail
