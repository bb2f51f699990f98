#include "slughorn/utf8.hpp"

#include <stdexcept>
#include <string>
#include <utility>

namespace slughorn {

namespace {

// UTF-16 surrogates: code points, but never characters.
constexpr uint32_t SURROGATE_FIRST = 0xD800;
constexpr uint32_t SURROGATE_LAST = 0xDFFF;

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
	if(codepoint < smallest || !isUnicodeScalarValue(codepoint)) return std::nullopt;

	at += length;

	return codepoint;
}

} // namespace

std::size_t utf8Length(uint32_t codepoint) {
	return codepoint < 0x80 ? 1 : codepoint < 0x800 ? 2 : codepoint < 0x10000 ? 3 : 4;
}

bool isUnicodeScalarValue(uint32_t codepoint) {
	return codepoint <= MAX_UNICODE && (codepoint < SURROGATE_FIRST || codepoint > SURROGATE_LAST);
}

Utf8Decoding tryDecodeUtf8(std::string_view text) {
	Utf8Decoding decoding;

	for(std::size_t at = 0; at < text.size();) {
		const std::size_t start = at;
		const std::optional<uint32_t> codepoint = decodeOne(text, at);

		if(!codepoint) {
			decoding.malformedAt = start;
			break;
		}

		decoding.codepoints.push_back(*codepoint);
	}

	return decoding;
}

Utf8Repair repairUtf8(std::string_view text) {
	// U+FFFD REPLACEMENT CHARACTER.
	constexpr std::string_view REPLACEMENT = "\xEF\xBF\xBD";
	Utf8Repair repair;

	repair.text.reserve(text.size());

	for(std::size_t at = 0; at < text.size();) {
		const std::size_t start = at;

		if(decodeOne(text, at)) repair.text.append(text.substr(start, at - start));
		else {
			repair.text.append(REPLACEMENT);
			repair.replacedAt.push_back(start);
			at = start + 1;
		}
	}

	return repair;
}

Utf8Repair encodeUtf8(const std::vector<uint32_t>& codepoints) {
	Utf8Repair encoding;

	encoding.text.reserve(codepoints.size());

	for(std::size_t i = 0; i < codepoints.size(); i++) {
		uint32_t c = codepoints[i];

		if(!isUnicodeScalarValue(c)) {
			c = 0xFFFD;
			encoding.replacedAt.push_back(i);
		}

		const std::size_t length = utf8Length(c);
		// The lead byte's marker for each length, then 6 bits per continuation byte.
		constexpr uint8_t LEAD[5] = {0, 0x00, 0xC0, 0xE0, 0xF0};

		encoding.text.push_back(char(uint8_t(LEAD[length] | (c >> (6 * (length - 1))))));

		for(std::size_t k = length - 1; k > 0; k--) encoding.text.push_back(char(uint8_t(0x80 | ((c >> (6 * (k - 1))) & 0x3F))));
	}

	return encoding;
}

std::vector<uint32_t> decodeUtf8(std::string_view text) {
	Utf8Decoding decoding = tryDecodeUtf8(text);

	if(decoding.malformedAt)
		throw std::invalid_argument("malformed UTF-8 at byte " + std::to_string(*decoding.malformedAt) + " of '" + std::string(text) + "'");

	return std::move(decoding.codepoints);
}

} // namespace slughorn
