#include "key_argument.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <string>

#include "usage_error.hpp"

namespace slughorn::cli {

namespace {

// UTF-16 surrogates: code points, but never characters.
constexpr uint32_t SURROGATE_FIRST = 0xD800;
constexpr uint32_t SURROGATE_LAST = 0xDFFF;

// Most hex digits after "U+" (U+10FFFF).
constexpr std::size_t MAX_HEX_DIGITS = 6;

bool isScalarValue(uint32_t codepoint) {
	return codepoint <= MAX_CODEPOINT && (codepoint < SURROGATE_FIRST || codepoint > SURROGATE_LAST);
}

// Parses all of `digits` in `base`; nothing on any stray character or overflow.
std::optional<uint32_t> parseNumber(std::string_view digits, int base) {
	uint32_t value = 0;
	const char* end = digits.data() + digits.size();
	const auto [stop, error] = std::from_chars(digits.data(), end, value, base);

	if(digits.empty() || error != std::errc() || stop != end) return std::nullopt;

	return value;
}

uint32_t checkedScalar(std::string_view argument, std::optional<uint32_t> codepoint) {
	if(!codepoint || !isScalarValue(*codepoint))
		throw UsageError("key '" + std::string(argument) + "' is not a Unicode scalar value (U+0000..U+10FFFF, no surrogates)");

	return *codepoint;
}

} // namespace

std::optional<uint32_t> decodeSingleUtf8(std::string_view text) {
	if(text.empty()) return std::nullopt;

	const auto lead = static_cast<unsigned char>(text[0]);
	std::size_t length = 0;
	uint32_t codepoint = 0;
	uint32_t smallest = 0;

	if(lead < 0x80) {
		length = 1;
		codepoint = lead;
	} else if((lead & 0xE0) == 0xC0) {
		length = 2;
		codepoint = lead & 0x1Fu;
		smallest = 0x80;
	} else if((lead & 0xF0) == 0xE0) {
		length = 3;
		codepoint = lead & 0x0Fu;
		smallest = 0x800;
	} else if((lead & 0xF8) == 0xF0) {
		length = 4;
		codepoint = lead & 0x07u;
		smallest = 0x10000;
	} else {
		return std::nullopt;
	}

	if(text.size() != length) return std::nullopt;

	for(std::size_t i = 1; i < length; i++) {
		const auto next = static_cast<unsigned char>(text[i]);

		if((next & 0xC0) != 0x80) return std::nullopt;

		codepoint = (codepoint << 6) | (next & 0x3Fu);
	}

	// Overlong encodings spell a smaller value in more bytes.
	if(codepoint < smallest || !isScalarValue(codepoint)) return std::nullopt;

	return codepoint;
}

uint32_t parseKeyArgument(std::string_view argument) {
	if(const std::optional<uint32_t> character = decodeSingleUtf8(argument)) return *character;

	const bool hexForm = argument.size() > 2 && (argument[0] == 'U' || argument[0] == 'u') && argument[1] == '+';

	if(hexForm) {
		const std::string_view digits = argument.substr(2);
		const bool allHex = std::all_of(digits.begin(), digits.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; });

		if(allHex && digits.size() <= MAX_HEX_DIGITS) return checkedScalar(argument, parseNumber(digits, 16));
	}

	const bool allDecimal = !argument.empty() &&
		std::all_of(argument.begin(), argument.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });

	if(allDecimal) return checkedScalar(argument, parseNumber(argument, 10));

	throw UsageError("invalid key '" + std::string(argument) +
		"': expected one character, U+XXXX (hex) or a decimal codepoint");
}

} // namespace slughorn::cli
