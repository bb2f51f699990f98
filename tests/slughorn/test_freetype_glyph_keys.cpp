// freetype::GlyphKeys: the keys osgSlug::Font and `slughorn font --text` store a face's glyphs under.

#include <gtest/gtest.h>

#include <stdexcept>

#include "expect_error.hpp"
#include "slughorn/freetype.hpp"
#include "test_face.hpp"

namespace {

using slughorn::Key;
using slughorn::freetype::GlyphKeys;

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

// DejaVu maps each glyph from one codepoint at most, so "lowest" is not told apart here.
TEST(GlyphKeys, AGlyphIsKeyedByItsCodepoint) {
	const slughorn::test::Face face(FONT);
	const GlyphKeys keys(face.get());
	std::size_t glyphs = 0;
	FT_UInt index = 0;

	for(FT_ULong c = FT_Get_First_Char(face.get(), &index); index != 0; c = FT_Get_Next_Char(face.get(), c, &index), glyphs++)
		ASSERT_EQ(keys.glyphKey(index), Key(uint32_t(c))) << index;

	EXPECT_GT(glyphs, 5000u);
	EXPECT_EQ(keys.glyphKey(FT_Get_Char_Index(face.get(), 0xFB01)), Key(0xFB01u));
}

TEST(GlyphKeys, OffsetsKeepFontsApartAndGlyphsWithoutCodepointsGetNames) {
	const slughorn::test::Face face(FONT);
	const GlyphKeys keys(face.get(), 0x110000);

	EXPECT_EQ(keys.keyOffset(), 0x110000u);
	EXPECT_EQ(keys.codepointKey('g'), Key(0x110000u + 'g'));
	EXPECT_EQ(keys.glyphKey(FT_Get_Char_Index(face.get(), 'g')), Key(0x110000u + 'g'));

	// Glyph 0 (.notdef) and an index past the face have no codepoint.
	EXPECT_EQ(keys.glyphKey(0), Key("gid:1114112:0"));
	EXPECT_EQ(keys.glyphKey(uint32_t(face.get()->num_glyphs) + 5), Key("gid:1114112:" + std::to_string(face.get()->num_glyphs + 5)));

	slughorn::test::expectThrowsWith([&] { (void)GlyphKeys(face.get(), 0xFFFFFFF0u).codepointKey(0x20); },
		"slughorn::freetype::GlyphKeys: key offset 4294967280 + codepoint 32 exceeds 32 bits");
	slughorn::test::expectThrowsWith([] { (void)GlyphKeys(nullptr); }, "null FT_Face");
}

} // namespace
