// osgSlug::Text's VERTICAL layout (osgText's): glyphs set top to bottom by HarfBuzz's vertical
// advances and origins (DejaVu Sans has no vmtx: HarfBuzz synthesizes them from the ascender and
// descender), columns wrapping at the maximum height and going right, each column aligned along
// its length; pixels on both drawable paths against the CPU renderer.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <hb-ot.h>
#include <hb.h>
#include <osgSlug/Text.hpp>
#include <osgUtil/IntersectionVisitor>
#include <slughorn/composite_render.hpp>

#include "gl_harness.hpp"
#include "sans_font.hpp"

namespace {

using namespace osgSlug::test;
using osgSlug::Text;

osg::ref_ptr<Text> makeVertical(Path path, const std::string& words, float height) {
	osg::ref_ptr<Text> text = new Text(sharedSans());

	text->setDrawPath(path == Path::SSBO ? osgSlug::ShapeDrawable::SSBO : osgSlug::ShapeDrawable::GL3);
	text->setCharacterSize(height);
	text->setLayout(Text::VERTICAL);
	text->setText(words);

	return text;
}

// HarfBuzz's own vertical shaping of `utf8` (its OpenType functions on the font file), in ems.
struct VerticalGlyph {
	uint32_t glyphIndex;
	double yAdvance;
	double xOffset;
	double yOffset;
};

std::vector<VerticalGlyph> harfBuzzVertical(const std::string& utf8) {
	hb_blob_t* blob = hb_blob_create_from_file(SANS.c_str());
	hb_face_t* face = hb_face_create(blob, 0);
	hb_font_t* font = hb_font_create(face);
	hb_buffer_t* buffer = hb_buffer_create();
	// Positions in 1/64 font units, as slughorn's shaper asks, so that halves of units stay.
	const double perEm = hb_face_get_upem(face) * 64.0;
	std::vector<VerticalGlyph> glyphs;

	hb_font_set_scale(font, int(perEm), int(perEm));

	hb_buffer_add_utf8(buffer, utf8.c_str(), -1, 0, -1);
	hb_buffer_set_direction(buffer, HB_DIRECTION_TTB);
	hb_buffer_guess_segment_properties(buffer);
	hb_shape(font, buffer, nullptr, 0);

	unsigned int count = 0;
	const hb_glyph_info_t* infos = hb_buffer_get_glyph_infos(buffer, &count);
	const hb_glyph_position_t* positions = hb_buffer_get_glyph_positions(buffer, &count);

	for(unsigned int i = 0; i < count; i++) glyphs.push_back({infos[i].codepoint, positions[i].y_advance / perEm, positions[i].x_offset / perEm, positions[i].y_offset / perEm});

	hb_buffer_destroy(buffer);
	hb_font_destroy(font);
	hb_face_destroy(face);
	hb_blob_destroy(blob);

	return glyphs;
}

// The layers' keys and (x, y) as Text placed them.
std::vector<osg::Vec2d> origins(const Text& text) {
	std::vector<osg::Vec2d> out;

	for(const slughorn::Layer& layer : text.getComposite().layers) out.emplace_back(layer.transform.x, layer.transform.y);

	return out;
}

TEST(TextVertical, GlyphsFollowHarfBuzzVerticalAdvances) {
	constexpr double SIZE = 100;
	osg::ref_ptr<Text> text = makeVertical(Path::SSBO, "Slug", float(SIZE));
	const std::vector<VerticalGlyph> expected = harfBuzzVertical("Slug");
	const std::vector<osg::Vec2d> got = origins(*text);

	EXPECT_EQ(text->getLayout(), Text::VERTICAL);
	ASSERT_EQ(expected.size(), 4u);
	ASSERT_EQ(got.size(), 4u);
	// No vmtx in DejaVu Sans: HarfBuzz's synthesized advance, ascender - descender (1901 + 483 of 2048).
	EXPECT_NEAR(expected[0].yAdvance, -2384.0 / 2048, 1e-9);

	double pen = 0;

	for(std::size_t i = 0; i < expected.size(); i++) {
		EXPECT_EQ(text->getComposite().layers[i].key, sharedSans()->glyphKey(expected[i].glyphIndex)) << i;
		// The column's center line is where the first glyph's origin lies less its offset.
		EXPECT_NEAR(got[i].x() - got[0].x(), (expected[i].xOffset - expected[0].xOffset) * SIZE, 1e-3) << i;
		EXPECT_NEAR(got[i].y(), (pen + expected[i].yOffset) * SIZE, 1e-3) << i;
		pen += expected[i].yAdvance;
	}

	ASSERT_EQ(text->getLineCount(), 1u);
	EXPECT_NEAR(text->getLineAdvances()[0], -pen * SIZE, 1e-3);
}

// Columns wrap at the maximum height at the breaking opportunities, lie a character height
// times (1 + line spacing) apart going right, and align along their length.
TEST(TextVertical, ColumnsWrapAtTheMaximumHeightAndAlign) {
	constexpr double SIZE = 10;
	const double glyph = 2384.0 / 2048 * SIZE;
	osg::ref_ptr<Text> text = makeVertical(Path::SSBO, "ab cd ef", float(SIZE));

	text->setLineSpacing(0.5f);
	// Two glyphs fit, three do not.
	text->setMaximumHeight(float(2.5 * glyph));
	ASSERT_EQ(text->getLineCount(), 3u);

	const std::vector<osg::Vec2d> wrapped = origins(*text);

	ASSERT_EQ(wrapped.size(), 6u);

	for(std::size_t column = 0; column < 3; column++) {
		EXPECT_NEAR(text->getLineAdvances()[column], 2 * glyph, 1e-3) << column;
		// 'a', 'c', 'e' start their columns: same height, 1.5 character heights apart ('a', 'c' and
		// 'e' are about as wide, so their offsets from the center line differ by < 0.05 em).
		EXPECT_NEAR(wrapped[2 * column].y(), wrapped[0].y(), 0.05 * SIZE) << column;
		EXPECT_NEAR(wrapped[2 * column].x() - wrapped[0].x(), 1.5 * SIZE * double(column), 0.05 * SIZE) << column;
		EXPECT_GT(wrapped[2 * column].y(), wrapped[2 * column + 1].y());
	}

	// CENTER_CENTER: each column's middle, then the text box's center, at the origin.
	text->setAlignment(Text::CENTER_CENTER);

	const osg::BoundingBox centered = text->getTextBoundingBox();

	EXPECT_NEAR(centered.center().x(), 0, 1e-3);
	EXPECT_NEAR(centered.center().y(), 0, 1e-3);

	// The bottom base line: each column ends at the origin, so its first pen lies its length up.
	text->setAlignment(Text::LEFT_BOTTOM_BASE_LINE);
	text->setMaximumHeight(0);
	ASSERT_EQ(text->getLineCount(), 1u);

	const std::vector<VerticalGlyph> expected = harfBuzzVertical("ab cd ef");

	EXPECT_NEAR(double(text->getComposite().layers[0].transform.y) - expected[0].yOffset * SIZE, text->getLineAdvances()[0], 1e-3);
}

// Picking sees one cell per glyph of a column, from its pen down to the next, a column pitch
// wide: the ink center of each glyph answers its byte, a point right of the last column nothing.
TEST(TextVertical, PickingAnswersEachGlyphOfAColumn) {
	const std::string words = "ab cd";
	osg::ref_ptr<Text> text = makeVertical(Path::SSBO, words, 20);

	text->setMaximumHeight(50);
	ASSERT_EQ(text->getLineCount(), 2u);

	const auto pick = [&text](double x, double y) {
		osg::ref_ptr<osgUtil::LineSegmentIntersector> picker = new osgUtil::LineSegmentIntersector(osg::Vec3d(x, y, 10), osg::Vec3d(x, y, -10));
		osgUtil::IntersectionVisitor visitor(picker.get());

		geodeOf(text.get())->accept(visitor);

		return picker->containsIntersections() ? text->getCharacterIndex(picker->getFirstIntersection()) : std::string::npos - 1;
	};
	const auto& layers = text->getComposite().layers;

	ASSERT_EQ(layers.size(), 4u);

	for(const slughorn::Layer& layer : layers) {
		const slughorn::Quad q = sharedSans()->getAtlas()->getShape(layer.key)->computeQuad(layer.transform, layer.scale, 0);

		EXPECT_EQ(pick(0.5 * (double(q.x0) + double(q.x1)), 0.5 * (double(q.y0) + double(q.y1))), words.find(char(layer.key.codepoint()))) << layer.key.str();
	}

	EXPECT_EQ(pick(double(text->getTextBoundingBox().xMax()) + 5, -10), std::string::npos - 1);
}

// What both drawable paths draw of a wrapped vertical text is what the CPU renders of its layers.
TEST(TextVertical, PixelsMatchTheCpuRendererOnBothPaths) {
	const slughorn::GridFrame frame{-5.37, 5.13, 1, 64, 64};

	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<Text> text = makeVertical(path, "Wg yo", 20);

		text->setMaximumHeight(60);
		text->setColor({1, 0.8f, 0.2f, 1});
		ASSERT_EQ(text->getLineCount(), 2u);

		const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*sharedSans()->getAtlas(), text->getComposite(), frame);
		osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(frame));
		const auto lit = std::count_if(expected.pixels.begin(), expected.pixels.end(), [](const slughorn::Color& c) { return c.a > 0.5f; });

		const int worst = worstChannelDifference(*image, expected);

		std::printf("[ vertical ] %s: worst channel difference %d/255\n", pathName(path), worst);
		EXPECT_GT(lit, 200);
		// Measured 0 on llvmpipe, both paths.
		EXPECT_LE(worst, 1) << pathName(path);
	}
}

} // namespace
