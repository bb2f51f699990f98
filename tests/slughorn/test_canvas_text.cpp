// Canvas text placement with DejaVu Sans through the FreeType backend: anchoring and alignment
// against FontMetrics arithmetic, the CTM (Y-flip), missing glyphs, strokeText.

#include <gtest/gtest.h>

#include "expect_error.hpp"

#include <cmath>

#include <slughorn/canvas.hpp>
#include <slughorn/exact_coverage.hpp>
#include <slughorn/freetype.hpp>

using namespace slughorn;
using namespace slughorn::literals;
using slughorn::canvas::Canvas;
using slughorn::canvas::TextAlignX;
using slughorn::canvas::TextAnchorY;

namespace {

const std::string FONT = std::string(SLUGHORN_DATA_DIR) + "/DejaVuSans.ttf";
constexpr Color WHITE{1, 1, 1, 1};

struct Font {
	Atlas atlas;
	FontMetrics metrics;

	Font() {
		freetype::loadFontGlyphs(FONT, {'A', 'V', 'H', ' ', 'S', 't', 'r', 'i', 'n', 'g'}, atlas);
		metrics = freetype::loadFontMetrics(FONT);
	}

	double advance(uint32_t c) const { return atlas.getShape(Key(c))->advance; }
};

using slughorn::test::expectThrowsWith;

} // namespace

TEST(CanvasText, TheGuideExample) {
	Font font;
	Canvas canvas(font.atlas);
	slughorn::FontMetrics m = font.metrics;

	canvas.text(
		"String",
		70_cv, // fontSize in canvas units
		180_cv, 305_cv, // x (anchor), y (anchor) - SVG canvas coords
		{1_cv, 1_cv, 1_cv, 1_cv},
		m,
		slughorn::canvas::TextAnchorY::Baseline,
		slughorn::canvas::TextAlignX::Center
	);

	canvas.finalize("card_text");

	const CompositeShape& text = *font.atlas.getComposite("card_text");
	double total = 0;

	for(char c : std::string("String")) total += font.advance(uint32_t(c)) * 70;

	ASSERT_EQ(text.size(), 6u);
	EXPECT_NEAR(text[0].transform.x, 180 - total / 2, 1e-4);
	EXPECT_NEAR(text[5].transform.x + font.advance('g') * 70, 180 + total / 2, 1e-4);
	EXPECT_EQ(text[0].key, Key('S'));
	EXPECT_EQ(text[0].scale, 70);
	EXPECT_EQ(text[3].transform.y, 305);
}

TEST(CanvasText, AnchorsAndAlignmentFollowTheMetrics) {
	Font font;
	Canvas canvas(font.atlas);
	const double size = 50;
	const double total = (font.advance('A') + font.advance('V')) * size;
	const FontMetrics& m = font.metrics;

	ASSERT_GT(m.capHeightRatio, 0.6);
	ASSERT_GT(m.xHeightRatio, 0.4);

	const struct {
		TextAnchorY anchor;
		double rise;
	} anchors[] = {
		{TextAnchorY::Baseline, 0},
		{TextAnchorY::CapCenter, 0.5 * m.capHeightRatio},
		{TextAnchorY::CapTop, m.capHeightRatio},
		{TextAnchorY::XCenter, 0.5 * m.xHeightRatio},
	};
	const struct {
		TextAlignX align;
		double shift;
	} aligns[] = {{TextAlignX::Left, 0}, {TextAlignX::Center, 0.5}, {TextAlignX::Right, 1}};

	for(const auto& a : anchors) {
		for(const auto& x : aligns) {
			canvas.text("AV", cv(size), 10, 20, WHITE, m, a.anchor, x.align);

			const CompositeShape run = canvas.finalize();

			ASSERT_EQ(run.size(), 2u);
			EXPECT_NEAR(run[0].transform.x, 10 - x.shift * total, 1e-4);
			EXPECT_NEAR(run[1].transform.x, 10 - x.shift * total + font.advance('A') * size, 1e-4);
			EXPECT_NEAR(run[0].transform.y, 20 - a.rise * size, 1e-4);
			EXPECT_EQ(run[1].transform.y, run[0].transform.y);
		}
	}
}

TEST(CanvasText, ObeysTheCtmIncludingAYFlip) {
	Font font;
	Canvas canvas(font.atlas);
	const FontMetrics& m = font.metrics;

	// SVG-style authoring, 400 units tall, at half size.
	canvas.scale(0.5_cv, 0.5_cv).translate(0, 400).scale(1, -1);
	canvas.text("H", 60, 100, 95, WHITE, m, TextAnchorY::CapTop);

	const CompositeShape run = canvas.finalize();

	ASSERT_EQ(run.size(), 1u);
	// (100, 95) in SVG space is (50, 152.5) in world space; the glyph hangs below it, upright.
	EXPECT_NEAR(run[0].transform.x, 50, 1e-4);
	EXPECT_NEAR(run[0].transform.y, 152.5 - m.capHeightRatio * 30, 1e-4);
	EXPECT_EQ(run[0].scale, 30);
}

TEST(CanvasText, MissingAndEmptyGlyphsOnlyAdvance) {
	Font font;
	Canvas canvas(font.atlas);
	const double size = 10;

	// 'é' is not in the atlas (0.6 em), the space has no curves (its own advance).
	canvas.text("A\xC3\xA9 A", cv(size), 0, 0, WHITE, font.metrics);

	const CompositeShape run = canvas.finalize();

	ASSERT_EQ(run.size(), 2u);
	EXPECT_NEAR(run[1].transform.x, (font.advance('A') + canvas::MISSING_GLYPH_ADVANCE + font.advance(' ')) * size, 1e-4);

	expectThrowsWith([&] { canvas.text("A\xC3", 10, 0, 0, WHITE, font.metrics); }, "invalid UTF-8 at byte 1");
	expectThrowsWith([&] { canvas.text("\xED\xA0\x80", 10, 0, 0, WHITE, font.metrics); }, "invalid UTF-8 at byte 0");
	expectThrowsWith([&] { canvas.text("A", -1, 0, 0, WHITE, font.metrics); }, "the font size -1");
}

TEST(CanvasText, StrokeTextOutlinesTheGlyphs) {
	Font font;
	Canvas canvas(font.atlas);
	const double size = 100;
	const double width = 2;

	const Layer layer = canvas.strokeText("H", cv(size), 0, 0, cv(width), WHITE, font.metrics);

	// 'H' is a 12-cornered rectilinear polygon: its mitered stroke covers perimeter * width, and the
	// outline's signed area counts once more the (width / 2)^2 square where the pen overlaps itself
	// on the inner side of each corner.
	double perimeter = 0;
	std::size_t corners = 0;

	for(const Curves& contour : font.atlas.getShapeContours('H')) {
		for(const Curve& c : contour) perimeter += std::hypot(c.x3 - c.x1, c.y3 - c.y1) * size;

		corners += contour.size();
	}

	ASSERT_EQ(corners, 12u);

	const double area = exact::signedArea(font.atlas.getShape(layer.key)->curves);

	EXPECT_NEAR(area / (perimeter * width + 12 * 0.25 * width * width), 1, 1e-5);
	EXPECT_EQ(canvas.finalize().size(), 1u);
	expectThrowsWith([&] { canvas.strokeText(" ", 10, 0, 0, 1, WHITE, font.metrics); }, "no glyph of the text has an outline");
}
