#include "slughorn/key_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <stdexcept>
#include <string>

#include "slughorn/utf8.hpp"

namespace slughorn {

namespace {

// Most hex digits after "U+" (U+10FFFF).
constexpr std::size_t MAX_HEX_DIGITS = 6;

} // namespace

Key parseKeyText(std::string_view text) {
	if(text.empty()) throw std::invalid_argument("empty key: expected one character, U+XXXX or a name");

	const bool hexForm = text.size() > 2 && (text[0] == 'U' || text[0] == 'u') && text[1] == '+';

	if(hexForm) {
		const std::string_view digits = text.substr(2);
		uint32_t value = 0;
		const auto [stop, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value, 16);
		const bool allHex = std::all_of(digits.begin(), digits.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; });

		if(allHex) {
			if(digits.size() > MAX_HEX_DIGITS || error != std::errc() || stop != digits.data() + digits.size() || !isUnicodeScalarValue(value))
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
