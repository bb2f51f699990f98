// Font fallback: characters a font lacks come from its fallbacks, each stretch shaped by its own
// font, all in one atlas under the fonts' key offsets.

#include <gtest/gtest.h>

#include <osgSlug/Text.hpp>
#include <slughorn/composite_render.hpp>

#include "../slughorn/expect_error.hpp"
#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;

const std::string SANS = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
const std::string MONO = SLUGHORN_DATA_DIR "/DejaVuSansMono.ttf";
const std::string COLOR_FONT = SLUGHORN_DATA_DIR "/SlughornTestCOLRv0.ttf";

// "ab", U+01C4 (in DejaVu Sans, not in Sans Mono), "c", U+E000 (a COLR glyph of the test font).
const std::string MIXED = "ab\xC7\x84" "c\xEE\x80\x80";

struct Fonts {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
	osg::ref_ptr<osgSlug::Font> mono = new osgSlug::Font(MONO, atlas.get());
	osg::ref_ptr<osgSlug::Font> sans = new osgSlug::Font(SANS, atlas.get(), 0x110000);
	osg::ref_ptr<osgSlug::Font> color = new osgSlug::Font(COLOR_FONT, atlas.get(), 0x220000);

	Fonts() {
		mono->addFallback(sans.get());
		mono->addFallback(color.get());
		atlas->packTextures();
	}
};

class Fallback: public ::testing::TestWithParam<Path> {};

TEST_P(Fallback, CharactersTheFontLacksComeFromTheFirstFallbackThatHasThem) {
	Fonts fonts;
	const slughorn::text::Layout laid = fonts.mono->layout(MIXED, {});

	ASSERT_EQ(laid.lines.size(), 1u);

	std::vector<uint32_t> fontOfGlyph;

	for(const slughorn::text::PlacedGlyph& g : laid.lines[0].glyphs) fontOfGlyph.push_back(g.font);

	EXPECT_EQ(fontOfGlyph, (std::vector<uint32_t>{0, 0, 1, 0, 2}));

	// Each stretch is its font's own shaping: the fallback glyph advances as DejaVu Sans says.
	const slughorn::text::Line& line = laid.lines[0];

	EXPECT_NEAR(line.glyphs[3].x - line.glyphs[2].x, fonts.sans->shape("\xC7\x84")[0].xAdvance, 1e-9);

	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(fonts.mono.get());

	text->setDrawPath(GetParam() == Path::SSBO ? osgSlug::ShapeDrawable::SSBO : osgSlug::ShapeDrawable::GL3);
	text->setCharacterSize(24);
	text->setText(MIXED);

	const osgSlug::Atlas& atlas = *fonts.atlas;

	EXPECT_NE(atlas.getShape(slughorn::Key('a')), nullptr);
	EXPECT_NE(atlas.getShape(slughorn::Key(0x110000u + 0x1C4)), nullptr);
	EXPECT_EQ(atlas.getShape(slughorn::Key(0x1C4u)), nullptr);
	ASSERT_NE(atlas.getComposite(slughorn::Key(0x220000u + 0xE000)), nullptr);

	// a, b, U+01C4, c, and the color glyph's two layers.
	ASSERT_EQ(text->getComposite().layers.size(), 6u);

	const slughorn::GridFrame frame{-2.13, 30.37, 1, 128, 40};
	osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(frame));
	const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(atlas, text->getComposite(), frame);

	EXPECT_LE(worstChannelDifference(*image, expected), 3);
}

INSTANTIATE_TEST_SUITE_P(Paths, Fallback, ::testing::Values(Path::SSBO, Path::GL3), [](const auto& info) { return std::string(pathName(info.param)); });

TEST(FallbackErrors, BadFallbacksAreRefusedWithTheReason) {
	Fonts fonts;
	osg::ref_ptr<osgSlug::Atlas> other = new osgSlug::Atlas(512);
	osg::ref_ptr<osgSlug::Font> elsewhere = new osgSlug::Font(SANS, other.get(), 0x330000);
	osg::ref_ptr<osgSlug::Font> sameOffset = new osgSlug::Font(SANS, fonts.atlas.get(), 0x110000);
	osg::ref_ptr<osgSlug::Font> monoOffset = new osgSlug::Font(SANS, fonts.atlas.get());

	slughorn::test::expectThrowsWith([&] { fonts.mono->addFallback(nullptr); }, "null fallback");
	slughorn::test::expectThrowsWith([&] { fonts.mono->addFallback(fonts.mono.get()); }, "a font cannot be its own fallback");
	slughorn::test::expectThrowsWith([&] { fonts.mono->addFallback(elsewhere.get()); }, "draws into another atlas; fallbacks share the font's atlas");
	slughorn::test::expectThrowsWith([&] { fonts.mono->addFallback(fonts.sans.get()); }, "is already a fallback");
	slughorn::test::expectThrowsWith([&] { fonts.mono->addFallback(sameOffset.get()); }, "has the key offset 1114112 of fallback");
	slughorn::test::expectThrowsWith([&] { fonts.mono->addFallback(monoOffset.get()); }, "has this font's key offset 0");
	slughorn::test::expectThrowsWith([&] { fonts.sans->addFallback(fonts.mono.get()); }, "already falls back to this font");
	EXPECT_EQ(fonts.mono->getFallbacks().size(), 2u);
}

} // namespace
