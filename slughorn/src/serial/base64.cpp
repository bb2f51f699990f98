#include "serial/base64.hpp"

#include <array>

namespace slughorn {

namespace {

constexpr char ALPHABET[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
// Set in the decode table for characters outside the alphabet (digits are 0..63).
constexpr uint8_t INVALID_BIT = 0x80;

constexpr std::array<uint8_t, 256> decodeTable() {
	std::array<uint8_t, 256> table{};

	table.fill(INVALID_BIT);

	for(uint8_t i = 0; i < 64; i++) table[static_cast<unsigned char>(ALPHABET[i])] = i;

	return table;
}

constexpr std::array<uint8_t, 256> DECODE = decodeTable();

} // namespace

void base64Append(std::span<const uint8_t> bytes, std::string& text) {
	const std::size_t start = text.size();

	text.resize(start + (bytes.size() + 2) / 3 * 4, '=');

	char* out = text.data() + start;
	std::size_t i = 0;

	for(; i + 3 <= bytes.size(); i += 3, out += 4) {
		const uint32_t v = uint32_t(bytes[i]) << 16 | uint32_t(bytes[i + 1]) << 8 | bytes[i + 2];

		out[0] = ALPHABET[v >> 18];
		out[1] = ALPHABET[(v >> 12) & 63];
		out[2] = ALPHABET[(v >> 6) & 63];
		out[3] = ALPHABET[v & 63];
	}

	// The last group: one or two bytes, the rest '=' (already there).
	if(const std::size_t rest = bytes.size() - i; rest > 0) {
		const uint32_t v = uint32_t(bytes[i]) << 16 | (rest == 2 ? uint32_t(bytes[i + 1]) << 8 : 0u);

		out[0] = ALPHABET[v >> 18];
		out[1] = ALPHABET[(v >> 12) & 63];

		if(rest == 2) out[2] = ALPHABET[(v >> 6) & 63];
	}
}

std::optional<std::vector<uint8_t>> base64Decode(std::string_view text) {
	if(text.size() % 4 != 0) return std::nullopt;

	std::size_t padding = 0;

	if(!text.empty() && text.back() == '=') padding = text[text.size() - 2] == '=' ? 2 : 1;

	std::vector<uint8_t> bytes(text.size() / 4 * 3 - padding);
	uint8_t* out = bytes.data();

	for(std::size_t i = 0; i < text.size(); i += 4) {
		const bool last = i + 4 == text.size();
		const std::size_t digits = last ? 4 - padding : 4;
		uint32_t v = 0;
		uint8_t invalid = 0;

		for(std::size_t k = 0; k < 4; k++) {
			const uint8_t d = k < digits ? DECODE[static_cast<unsigned char>(text[i + k])] : 0;

			invalid |= d & INVALID_BIT;
			v = v << 6 | (d & 63);
		}

		if(invalid) return std::nullopt;

		*out++ = static_cast<uint8_t>(v >> 16);
		if(digits > 2) *out++ = static_cast<uint8_t>(v >> 8);
		if(digits > 3) *out++ = static_cast<uint8_t>(v);
	}

	return bytes;
}

} // namespace slughorn
