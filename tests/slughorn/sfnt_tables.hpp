#pragma once

// Reads a font file's bytes and finds one table in its sfnt table directory, so tests can take
// or patch raw tables (COLR, glyf) without FreeType.

#include <cstdint>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace slughorn::test {

inline std::vector<uint8_t> readFile(const std::string& path) {
	std::ifstream in(path, std::ios::binary);

	if(!in) throw std::runtime_error("cannot read " + path);

	return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeFile(const std::string& path, const std::vector<uint8_t>& bytes) {
	std::ofstream out(path, std::ios::binary);
	out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Where a table lies in the file.
struct TableSpan {
	std::size_t offset = 0;
	std::size_t length = 0;
};

inline TableSpan findTable(const std::vector<uint8_t>& font, const std::string& tag) {
	const auto u16 = [&](std::size_t at) { return static_cast<uint32_t>(font.at(at) << 8 | font.at(at + 1)); };
	const auto u32 = [&](std::size_t at) { return u16(at) << 16 | u16(at + 2); };

	for(uint32_t i = 0, n = u16(4); i < n; i++) {
		const std::size_t record = 12 + 16 * std::size_t(i);

		if(std::string(font.begin() + static_cast<std::ptrdiff_t>(record), font.begin() + static_cast<std::ptrdiff_t>(record + 4)) == tag)
			return {u32(record + 8), u32(record + 12)};
	}

	throw std::runtime_error("no " + tag + " table");
}

inline std::vector<uint8_t> tableBytes(const std::vector<uint8_t>& font, const std::string& tag) {
	const TableSpan span = findTable(font, tag);
	const auto begin = font.begin() + static_cast<std::ptrdiff_t>(span.offset);

	return {begin, begin + static_cast<std::ptrdiff_t>(span.length)};
}

// `font` with table `tag` replaced by `bytes`, appended at the end (4-byte aligned); its directory
// record points there. FreeType does not check table checksums.
inline std::vector<uint8_t> replaceTable(std::vector<uint8_t> font, const std::string& tag, const std::vector<uint8_t>& bytes) {
	const auto u16 = [&](std::size_t at) { return static_cast<uint32_t>(font.at(at) << 8 | font.at(at + 1)); };
	const auto put32 = [&](std::size_t at, std::size_t value) {
		for(int i = 0; i < 4; i++) font.at(at + std::size_t(i)) = static_cast<uint8_t>(value >> (24 - 8 * i));
	};

	font.resize((font.size() + 3) / 4 * 4, 0);

	for(uint32_t i = 0, n = u16(4); i < n; i++) {
		const std::size_t record = 12 + 16 * std::size_t(i);

		if(std::string(font.begin() + static_cast<std::ptrdiff_t>(record), font.begin() + static_cast<std::ptrdiff_t>(record + 4)) != tag)
			continue;

		put32(record + 8, font.size());
		put32(record + 12, bytes.size());
		font.insert(font.end(), bytes.begin(), bytes.end());

		return font;
	}

	throw std::runtime_error("no " + tag + " table");
}

} // namespace slughorn::test
