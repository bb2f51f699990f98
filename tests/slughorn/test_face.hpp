#pragma once

// A FreeType face opened independently of the backend, to read FreeType's own answers.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_COLOR_H
#include <gtest/gtest.h>
#include <slughorn/scalar.hpp>

namespace slughorn::test {

class Face {
public:
	explicit Face(const std::string& path) {
		EXPECT_EQ(FT_Init_FreeType(&_library), 0);
		EXPECT_EQ(FT_New_Face(_library, path.c_str(), 0, &_face), 0) << path;
	}

	// A face over font bytes held in memory (kept for the face's life, as FreeType needs).
	explicit Face(std::vector<uint8_t> bytes): _bytes(std::move(bytes)) {
		EXPECT_EQ(FT_Init_FreeType(&_library), 0);
		EXPECT_EQ(FT_New_Memory_Face(_library, _bytes.data(), static_cast<FT_Long>(_bytes.size()), 0, &_face), 0);
	}

	~Face() {
		FT_Done_Face(_face);
		FT_Done_FreeType(_library);
	}

	Face(const Face&) = delete;
	Face& operator=(const Face&) = delete;

	FT_Face get() const { return _face; }

	double unitsPerEm() const { return static_cast<double>(_face->units_per_EM); }

	// The glyph's metrics in font units.
	FT_Glyph_Metrics metrics(uint32_t codepoint) const {
		EXPECT_EQ(FT_Load_Glyph(_face, FT_Get_Char_Index(_face, codepoint), FT_LOAD_NO_SCALE), 0);
		return _face->glyph->metrics;
	}

	// A font-unit value as the backend stores it.
	slug_t em(FT_Pos value) const { return cv(static_cast<double>(value) / unitsPerEm()); }

	// Palette `index` as FT_Palette_Select gives it.
	FT_Color* palette(FT_UShort index) const {
		FT_Color* colors = nullptr;
		EXPECT_EQ(FT_Palette_Select(_face, index, &colors), 0);
		return colors;
	}

private:
	std::vector<uint8_t> _bytes;
	FT_Library _library = nullptr;
	FT_Face _face = nullptr;
};

} // namespace slughorn::test
