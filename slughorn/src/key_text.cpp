#include "slughorn/key_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>
#include <stdexcept>
#include <string>

namespace slughorn {

namespace {

// UTF-16 surrogates: code points, but never characters.
constexpr uint32_t SURROGATE_FIRST = 0xD800;
constexpr uint32_t SURROGATE_LAST = 0xDFFF;

// Most hex digits after "U+" (U+10FFFF).
constexpr std::size_t MAX_HEX_DIGITS = 6;

bool isScalarValue(uint32_t codepoint) {
	return codepoint <= MAX_UNICODE && (codepoint < SURROGATE_FIRST || codepoint > SURROGATE_LAST);
}

// Decodes the character at text[at], advancing `at`; nothing when it is malformed.
std::optional<uint32_t> decodeOne(std::string_view text, std::size_t& at) {
	const auto lead = static_cast<unsigned char>(text[at]);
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

	if(text.size() - at < length) return std::nullopt;

	for(std::size_t i = 1; i < length; i++) {
		const auto next = static_cast<unsigned char>(text[at + i]);

		if((next & 0xC0) != 0x80) return std::nullopt;

		codepoint = (codepoint << 6) | (next & 0x3Fu);
	}

	// Overlong encodings spell a smaller value in more bytes.
	if(codepoint < smallest || !isScalarValue(codepoint)) return std::nullopt;

	at += length;

	return codepoint;
}

} // namespace

std::vector<uint32_t> decodeUtf8(std::string_view text) {
	std::vector<uint32_t> codepoints;

	for(std::size_t at = 0; at < text.size();) {
		const std::size_t start = at;
		const std::optional<uint32_t> codepoint = decodeOne(text, at);

		if(!codepoint) throw std::invalid_argument("malformed UTF-8 at byte " + std::to_string(start) + " of '" + std::string(text) + "'");

		codepoints.push_back(*codepoint);
	}

	return codepoints;
}

Key parseKeyText(std::string_view text) {
	if(text.empty()) throw std::invalid_argument("empty key: expected one character, U+XXXX or a name");

	const bool hexForm = text.size() > 2 && (text[0] == 'U' || text[0] == 'u') && text[1] == '+';

	if(hexForm) {
		const std::string_view digits = text.substr(2);
		uint32_t value = 0;
		const auto [stop, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value, 16);
		const bool allHex = std::all_of(digits.begin(), digits.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; });

		if(allHex) {
			if(digits.size() > MAX_HEX_DIGITS || error != std::errc() || stop != digits.data() + digits.size() || !isScalarValue(value))
				throw std::invalid_argument("key '" + std::string(text) + "' is not a Unicode scalar value (U+0000..U+10FFFF, no surrogates)");

			return Key(value);
		}
	}

	std::vector<uint32_t> codepoints;

	try {
		codepoints = decodeUtf8(text);
	} catch(const std::invalid_argument&) {
		throw std::invalid_argument("key '" + std::string(text) + "' is not valid UTF-8");
	}

	if(codepoints.size() == 1) return Key(codepoints[0]);

	return Key(text);
}

} // namespace slughorn
