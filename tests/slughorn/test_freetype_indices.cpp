// loadGlyphIndices: glyphs by glyph index under any key (shaped text, per-font key ranges).

#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "slughorn/atlas.hpp"
#include "slughorn/freetype.hpp"

namespace ft = slughorn::freetype;

namespace {

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

struct Face {
	FT_Library library = nullptr;
	FT_Face face = nullptr;

	Face() {
		EXPECT_EQ(FT_Init_FreeType(&library), 0);
		EXPECT_EQ(FT_New_Face(library, FONT.c_str(), 0, &face), 0);
	}

	~Face() {
		FT_Done_Face(face);
		FT_Done_FreeType(library);
	}
};

TEST(FreeTypeIndices, AGlyphByIndexIsTheCodepointGlyphUnderItsOwnKey) {
	Face f;
	slughorn::Atlas atlas;
	const uint32_t index = FT_Get_Char_Index(f.face, 'g');

	ASSERT_EQ(ft::loadGlyph(f.face, 'g', atlas), true);
	ASSERT_EQ(ft::loadGlyphIndices(f.face, {{index, slughorn::Key("italic:g")}, {index, slughorn::Key(0x110000u + 'g')}}, atlas), 2u);

	const slughorn::Shape* byCodepoint = atlas.getShape(slughorn::Key('g'));

	for(const slughorn::Key& key : {slughorn::Key("italic:g"), slughorn::Key(0x110000u + 'g')}) {
		const slughorn::Shape* byIndex = atlas.getShape(key);

		ASSERT_NE(byIndex, nullptr) << key.str();
		EXPECT_EQ(byIndex->curves, byCodepoint->curves);
		EXPECT_EQ(byIndex->advance, byCodepoint->advance);
		EXPECT_EQ(byIndex->bearingX, byCodepoint->bearingX);
		EXPECT_EQ(byIndex->height, byCodepoint->height);
	}
}

TEST(FreeTypeIndices, RepeatsAndBadIndicesAreLoggedAndSkipped) {
	Face f;
	slughorn::Atlas atlas;
	std::vector<std::pair<int, std::string>> lines;
	ft::LoadConfig config;

	config.log = [&lines](int level, const std::string& message) { lines.emplace_back(level, message); };

	const auto badIndex = uint32_t(f.face->num_glyphs + 5);

	EXPECT_EQ(ft::loadGlyphIndices(f.face, {{3, slughorn::Key("a")}, {4, slughorn::Key("a")}, {badIndex, slughorn::Key("bad")}}, atlas, config), 1u);
	ASSERT_EQ(lines.size(), 2u);
	EXPECT_EQ(lines[0].first, slughorn::LOG_INFO);
	EXPECT_NE(lines[0].second.find("a is already loaded"), std::string::npos) << lines[0].second;
	EXPECT_EQ(lines[1].first, slughorn::LOG_WARN);
	EXPECT_NE(lines[1].second.find("cannot load bad"), std::string::npos) << lines[1].second;
	EXPECT_THROW(ft::loadGlyphIndices(nullptr, {}, atlas), std::invalid_argument);
}

} // namespace
