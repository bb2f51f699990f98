#pragma once

// Text over a font's charmap, for the tests and benches of glyphs on demand: the first codepoints
// a font maps, and random strings of them.

#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H
#include <slughorn/utf8.hpp>

namespace slughorn::bench {

// The first `count` codepoints of the font's charmap, C0 and C1 controls and the space left out.
inline std::vector<uint32_t> charmapCodepoints(const std::string& fontPath, std::size_t count) {
	FT_Library library = nullptr;
	FT_Face face = nullptr;
	std::vector<uint32_t> codepoints;

	if(FT_Init_FreeType(&library)) throw std::runtime_error("charmapCodepoints: cannot initialize FreeType");

	if(FT_New_Face(library, fontPath.c_str(), 0, &face)) {
		FT_Done_FreeType(library);
		throw std::runtime_error("charmapCodepoints: cannot open '" + fontPath + "'");
	}

	FT_UInt index = 0;

	for(FT_ULong c = FT_Get_First_Char(face, &index); index != 0 && codepoints.size() < count; c = FT_Get_Next_Char(face, c, &index)) {
		if(c > 32 && (c < 0x7F || c > 0x9F)) codepoints.push_back(uint32_t(c));
	}

	FT_Done_Face(face);
	FT_Done_FreeType(library);

	return codepoints;
}

// A UTF-8 string of `length` codepoints drawn from `codepoints` by `random`.
inline std::string randomString(const std::vector<uint32_t>& codepoints, std::size_t length, std::mt19937& random) {
	std::uniform_int_distribution<std::size_t> pick(0, codepoints.size() - 1);
	std::vector<uint32_t> chosen(length);

	for(uint32_t& c : chosen) c = codepoints[pick(random)];

	return encodeUtf8(chosen).text;
}

} // namespace slughorn::bench
