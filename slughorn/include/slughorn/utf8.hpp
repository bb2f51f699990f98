#pragma once

// UTF-8 decoding: one decoder for keys, Canvas text, osgSlug text and plugin options.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace slughorn {

// The largest Unicode scalar value.
inline constexpr uint32_t MAX_UNICODE = 0x10FFFF;

// True for a Unicode scalar value: at most U+10FFFF and not a UTF-16 surrogate.
bool isUnicodeScalarValue(uint32_t codepoint);

// The bytes of a Unicode scalar value's UTF-8 form (1 to 4).
std::size_t utf8Length(uint32_t codepoint);

// The codepoints of UTF-8 text up to its first malformed sequence (overlong forms, surrogates,
// values above U+10FFFF, truncated sequences), and that sequence's byte offset when there is one.
struct Utf8Decoding {
	std::vector<uint32_t> codepoints;
	std::optional<std::size_t> malformedAt;
};
Utf8Decoding tryDecodeUtf8(std::string_view text);

// `text` with every byte that starts no well-formed sequence (as tryDecodeUtf8 decodes them)
// replaced by U+FFFD, and the offsets of the replaced bytes, for a warning: for text from users,
// where a frame must not throw.
struct Utf8Repair {
	std::string text;
	std::vector<std::size_t> replacedAt;
};
Utf8Repair repairUtf8(std::string_view text);

// The UTF-8 form of `codepoints` (UTF-32 text from users), every value that is no Unicode scalar
// value replaced by U+FFFD; replacedAt holds the indices of the replaced values.
Utf8Repair encodeUtf8(const std::vector<uint32_t>& codepoints);

// The codepoints of UTF-8 text; throws std::invalid_argument at the first malformed sequence,
// naming its byte offset and quoting the text.
std::vector<uint32_t> decodeUtf8(std::string_view text);

} // namespace slughorn
