// The generated test fonts of data/ (data/make_test_fonts.py) through the FreeType backend: the
// CFF font's cubic conversion error, and COLRv0/COLRv1 color glyphs (layers, colors, gradients,
// logged limits, rendering) against the values the generator put in.

#include <gtest/gtest.h>

#include "test_face.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_COLOR_H
#include FT_FONT_FORMATS_H
#include FT_OUTLINE_H

#include "slughorn/atlas.hpp"
#include "slughorn/detail/colr_table.hpp"
#include "slughorn/composite_render.hpp"
#include "slughorn/detail/cubic_to_quadratic.hpp"
#include "slughorn/exact_coverage.hpp"
#include "slughorn/freetype.hpp"

#include "curve_distance.hpp"
#include "sfnt_tables.hpp"
#include "test_shapes.hpp"

// Readable failure messages for colors.
namespace slughorn {
inline void PrintTo(const Color& c, std::ostream* os) { *os << "(" << c.r << ", " << c.g << ", " << c.b << ", " << c.a << ")"; }
} // namespace slughorn

namespace ft = slughorn::freetype;
using slughorn::Atlas;
using slughorn::Color;
using slughorn::CompositeShape;
using slughorn::Curve;
using slughorn::Curves;
using slughorn::cv;
using slughorn::GradientInfo;
using slughorn::slug_t;
using namespace slughorn::literals;

namespace {

const std::string CFF_FONT = SLUGHORN_DATA_DIR "/SlughornTestCFF.otf";
const std::string COLRV0_FONT = SLUGHORN_DATA_DIR "/SlughornTestCOLRv0.ttf";
const std::string COLRV1_FONT = SLUGHORN_DATA_DIR "/SlughornTestCOLRv1.ttf";

// make_test_fonts.py: units per em, and its palettes (8-bit channels).
constexpr double UNITS_PER_EM = 1000;
const Color RED{1, 0, 0, 1}, BLUE{0, 0, 1, 1}, GREEN{0, 1, 0, 1}, YELLOW{1, 1, 0, 1};
const Color CYAN{0, 1, 1, 1}, MAGENTA{1, 0, 1, 1}, BLACK{0, 0, 0, 1}, WHITE{1, 1, 1, 1};

// Its COLRv1 codepoints.
constexpr uint32_t SOLID_LAYERS = 0xE100, LINEAR_PAD = 0xE101, RADIAL_REFLECT = 0xE102, SWEEP_REPEAT = 0xE103,
	TRANSFORMS = 0xE104, COLR_GLYPHS = 0xE105, COMPOSITE_OVER = 0xE106, COMPOSITE_MULTIPLY = 0xE107, CLIPPED = 0xE108,
	RADIAL_FOCAL = 0xE109;

// Its layer glyphs in font units: the square, the bar, and the disc's four quadratics.
constexpr double SQUARE[4] = {100, 100, 700, 700};
constexpr double BAR[4] = {300, 100, 500, 700};

Curves disc() {
	const double cx = 500, cy = 400, r = 300;
	const auto em = [](double v) { return cv(v / UNITS_PER_EM); };

	return {{em(cx + r), em(cy), em(cx + r), em(cy + r), em(cx), em(cy + r)},
		{em(cx), em(cy + r), em(cx - r), em(cy + r), em(cx - r), em(cy)},
		{em(cx - r), em(cy), em(cx - r), em(cy - r), em(cx), em(cy - r)},
		{em(cx), em(cy - r), em(cx + r), em(cy - r), em(cx + r), em(cy)}};
}

Curves square() {
	return slughorn::test::rectangle(SQUARE[0] / UNITS_PER_EM, SQUARE[1] / UNITS_PER_EM, SQUARE[2] / UNITS_PER_EM,
		SQUARE[3] / UNITS_PER_EM);
}

struct LogLine {
	int level;
	std::string message;
};

ft::LoadConfig recordingTo(std::vector<LogLine>& lines) {
	ft::LoadConfig config;
	config.log = [&lines](int level, const std::string& message) { lines.push_back({level, message}); };
	return config;
}

std::size_t countLines(const std::vector<LogLine>& lines, int level, const std::string& fragment) {
	return static_cast<std::size_t>(std::count_if(lines.begin(), lines.end(), [&](const LogLine& line) {
		return line.level == level && line.message.find(fragment) != std::string::npos;
	}));
}

std::string dump(const std::vector<LogLine>& lines) {
	std::string all;

	for(const LogLine& line : lines) all += std::to_string(line.level) + ": " + line.message + "\n";

	return all;
}

using slughorn::test::Face;

std::vector<Color> layerColors(const CompositeShape& composite) {
	std::vector<Color> colors;

	for(const slughorn::Layer& layer : composite.layers) colors.push_back(layer.color);

	return colors;
}

slughorn::CurveExtent layerExtent(const Atlas& atlas, const CompositeShape& composite, std::size_t layer) {
	const slughorn::Shape* shape = atlas.getShape(composite[layer].key);
	EXPECT_NE(shape, nullptr) << composite[layer].key.str();
	return shape ? slughorn::exactExtent(shape->curves) : slughorn::CurveExtent{};
}

// --- CFF ------------------------------------------------------------------------------------------

// The font's own outline of a glyph, in em units, each segment as a cubic (lines as straight cubics).
struct CubicRecorder {
	std::vector<slughorn::test::Cubic> segments;
	slughorn::test::Point current{0, 0};

	static slughorn::test::Point em(const FT_Vector* v) {
		return {static_cast<double>(v->x) / UNITS_PER_EM, static_cast<double>(v->y) / UNITS_PER_EM};
	}

	void lineTo(slughorn::test::Point to) {
		const slughorn::test::Point a = current;
		segments.push_back({{a, {a.x + (to.x - a.x) / 3, a.y + (to.y - a.y) / 3},
			{a.x + 2 * (to.x - a.x) / 3, a.y + 2 * (to.y - a.y) / 3}, to}});
		current = to;
	}
};

std::vector<slughorn::test::Cubic> fontOutline(FT_Face face, uint32_t codepoint) {
	EXPECT_EQ(FT_Load_Glyph(face, FT_Get_Char_Index(face, codepoint), FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING), 0);

	FT_Outline_Funcs funcs{};
	funcs.move_to = [](const FT_Vector* to, void* user) {
		auto* r = static_cast<CubicRecorder*>(user);
		r->current = CubicRecorder::em(to);
		return 0;
	};
	funcs.line_to = [](const FT_Vector* to, void* user) {
		static_cast<CubicRecorder*>(user)->lineTo(CubicRecorder::em(to));
		return 0;
	};
	funcs.conic_to = [](const FT_Vector*, const FT_Vector*, void*) { return 1; }; // a CFF font has none
	funcs.cubic_to = [](const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
		auto* r = static_cast<CubicRecorder*>(user);
		r->segments.push_back({{r->current, CubicRecorder::em(c1), CubicRecorder::em(c2), CubicRecorder::em(to)}});
		r->current = CubicRecorder::em(to);
		return 0;
	};

	CubicRecorder recorder;
	EXPECT_EQ(FT_Outline_Decompose(&face->glyph->outline, &funcs, &recorder), 0);

	return recorder.segments;
}

TEST(TestFontCFF, OutlinesAreCubicAndLoad) {
	Face face(CFF_FONT);
	Atlas atlas;

	ASSERT_STREQ(FT_Get_Font_Format(face.get()), "CFF");
	EXPECT_EQ(ft::loadAllFontGlyphs(CFF_FONT, atlas), 3u);

	for(const uint32_t c : {uint32_t('O'), uint32_t('S')}) {
		const auto outline = fontOutline(face.get(), c);
		const auto bent = std::count_if(outline.begin(), outline.end(), [](const slughorn::test::Cubic& s) { return s.thirdDifference() > 0; });

		EXPECT_GE(bent, 4) << char(c);
		ASSERT_NE(atlas.getShape(c), nullptr);
		// Several quadratics per cubic: the error bound asks for it at 1/4096 em.
		EXPECT_GT(atlas.getShape(c)->curves.size(), outline.size() + std::size_t(bent)) << char(c);
	}
}

// Both ways: every point of the font's outline is within the bound of the loaded quadratics, and
// every point of the quadratics within the bound of the font's outline.
TEST(TestFontCFF, CubicConversionErrorIsBelowTheStatedBound) {
	using namespace slughorn::test;
	Face face(CFF_FONT);
	Atlas atlas;

	ft::loadAllFontGlyphs(CFF_FONT, atlas);

	for(const uint32_t c : {uint32_t('O'), uint32_t('S'), uint32_t('L')}) {
		const std::vector<Cubic> outline = fontOutline(face.get(), c);
		const Curves& curves = atlas.getShape(c)->curves;
		double worst = 0;

		for(const Cubic& segment : outline) {
			constexpr int SAMPLES = 400;

			for(int i = 0; i <= SAMPLES; i++) {
				const Point q = segment.at(static_cast<double>(i) / SAMPLES);
				double nearest = INFINITY;

				for(const Curve& curve : curves) nearest = std::min(nearest, nearestDistance<QUADRATIC_SEARCH_SAMPLES>(Quadratic(curve), q));

				worst = std::max(worst, nearest);
			}
		}

		for(const Curve& curve : curves) {
			constexpr int SAMPLES = 40;

			for(int i = 0; i <= SAMPLES; i++) {
				const Point q = Quadratic(curve).at(static_cast<double>(i) / SAMPLES);
				double nearest = INFINITY;

				for(const Cubic& segment : outline) nearest = std::min(nearest, nearestDistance<CUBIC_SEARCH_SAMPLES>(segment, q));

				worst = std::max(worst, nearest);
			}
		}

		EXPECT_LE(worst, double(slughorn::DEFAULT_CUBIC_TOLERANCE)) << char(c);
		std::printf("CFF '%c': %zu cubic/line segments -> %zu quadratics, max error %.3g em (bound %.3g)\n", char(c),
			outline.size(), curves.size(), worst, double(slughorn::DEFAULT_CUBIC_TOLERANCE));
	}
}

TEST(TestFontCFF, CffFontHasNoColorGlyphs) {
	Face face(CFF_FONT);
	Atlas atlas;
	std::vector<LogLine> lines;
	CompositeShape composite;

	EXPECT_FALSE(ft::loadColorGlyph(face.get(), 'O', nullptr, atlas, composite, recordingTo(lines)));
	EXPECT_EQ(countLines(lines, ft::LOG_NOTICE, "has no color glyph for U+004F"), 1u) << dump(lines);
	EXPECT_TRUE(composite.empty());
}

// --- COLRv0 ----------------------------------------------------------------------------------------

TEST(TestFontCOLRv0, LayersAndFirstPaletteThroughLoadEmojiFont) {
	Atlas atlas;
	std::map<uint32_t, CompositeShape> glyphs;
	std::vector<LogLine> lines;

	EXPECT_EQ(ft::loadEmojiFont(COLRV0_FONT, {0xE000, 0xE001}, atlas, glyphs, recordingTo(lines)), 2u);
	EXPECT_TRUE(lines.empty()) << dump(lines);
	ASSERT_EQ(glyphs.size(), 2u);

	const CompositeShape& two = glyphs.at(0xE000);
	const CompositeShape& three = glyphs.at(0xE001);

	ASSERT_EQ(two.size(), 2u);
	ASSERT_EQ(three.size(), 3u);
	EXPECT_EQ(layerColors(two), (std::vector<Color>{RED, BLUE}));
	// Palette index 0xFFFF is the foreground: opaque black.
	EXPECT_EQ(layerColors(three), (std::vector<Color>{GREEN, BLACK, YELLOW}));
	EXPECT_EQ(two.advance, 1_cv);

	for(const CompositeShape* composite : {&two, &three})
		for(const slughorn::Layer& layer : composite->layers) EXPECT_EQ(layer.gradientId, 0u);

	// Layer shapes carry the layer glyphs' outlines, in the glyph's em-space.
	EXPECT_EQ(two[0].key, slughorn::Key("U+E000/0"));
	EXPECT_EQ(atlas.getShape(two[0].key)->curves, square());
	EXPECT_EQ(atlas.getShape(two[1].key)->curves, disc());
	ASSERT_NE(atlas.getComposite(0xE001), nullptr);
	EXPECT_EQ(*atlas.getComposite(0xE001), three);
}

TEST(TestFontCOLRv0, PaletteSelectionAndNullPalette) {
	Face face(COLRV0_FONT);
	Atlas atlas;
	CompositeShape second, none;

	ASSERT_TRUE(ft::loadColorGlyph(face.get(), 0xE001, face.palette(1), atlas, second));
	EXPECT_EQ(layerColors(second), (std::vector<Color>{BLACK, BLACK, WHITE}));

	ASSERT_TRUE(ft::loadColorGlyph(face.get(), 0xE000, face.palette(1), atlas, second));
	EXPECT_EQ(layerColors(second), (std::vector<Color>{CYAN, MAGENTA}));

	Atlas other;

	// A null palette resolves every palette color to opaque white; the foreground stays black.
	ASSERT_TRUE(ft::loadColorGlyph(face.get(), 0xE001, nullptr, other, none));
	EXPECT_EQ(layerColors(none), (std::vector<Color>{WHITE, BLACK, WHITE}));
}

TEST(TestFontCOLRv0, PresentGlyphsAreSkippedAndMissingOnesLogged) {
	Face face(COLRV0_FONT);
	Atlas atlas;
	std::map<uint32_t, CompositeShape> glyphs;
	std::vector<LogLine> lines;

	EXPECT_EQ(ft::loadColorGlyphs(face.get(), {0xE000}, face.palette(0), atlas, glyphs), 1u);
	EXPECT_EQ(ft::loadColorGlyphs(face.get(), {0xE000, 0xE001, 0x10FFF0}, face.palette(0), atlas, glyphs, recordingTo(lines)), 1u);
	EXPECT_EQ(countLines(lines, ft::LOG_INFO, "U+E000 is already loaded; skipped"), 1u) << dump(lines);
	EXPECT_EQ(countLines(lines, ft::LOG_NOTICE, "has no glyph for U+10FFF0; skipped"), 1u) << dump(lines);
	// The present one is handed back all the same.
	ASSERT_EQ(glyphs.size(), 2u);
	EXPECT_EQ(glyphs.at(0xE000), *atlas.getComposite(0xE000));
	EXPECT_EQ(atlas.shapes().size(), 5u);
}

TEST(TestFontCOLRv0, MissingFontFileNamesThePath) {
	Atlas atlas;
	std::map<uint32_t, CompositeShape> glyphs;

	try {
		ft::loadEmojiFont("/nonexistent/emoji.ttf", {0x1F600}, atlas, glyphs);
		FAIL() << "no exception";
	} catch(const std::runtime_error& e) {
		EXPECT_NE(std::string(e.what()).find("cannot open font '/nonexistent/emoji.ttf'"), std::string::npos) << e.what();
	}
}

// --- COLRv1 ----------------------------------------------------------------------------------------

struct ColrV1: ::testing::Test {
	Face face{COLRV1_FONT};
	Atlas atlas;
	std::vector<LogLine> lines;

	CompositeShape load(uint32_t codepoint) {
		CompositeShape composite;
		EXPECT_TRUE(ft::loadColorGlyph(face.get(), codepoint, face.palette(0), atlas, composite, recordingTo(lines)));
		return composite;
	}
};

TEST_F(ColrV1, SolidLayersAndClipBoxesThatContainThem) {
	const CompositeShape glyph = load(SOLID_LAYERS);

	ASSERT_EQ(glyph.size(), 2u);
	EXPECT_EQ(glyph[0].color, RED);
	EXPECT_EQ(glyph[1].color, (Color{0, 0, 1, 0.5_cv}));
	EXPECT_EQ(atlas.getShape(glyph[0].key)->curves, square());
	EXPECT_EQ(atlas.getShape(glyph[1].key)->curves, disc());
	// Its clip box contains both layers: nothing to report.
	EXPECT_TRUE(lines.empty()) << dump(lines);
}

TEST_F(ColrV1, GradientIdsTypesAndStops) {
	const CompositeShape linear = load(LINEAR_PAD);
	const CompositeShape radial = load(RADIAL_REFLECT);
	const CompositeShape sweep = load(SWEEP_REPEAT);

	EXPECT_TRUE(lines.empty()) << dump(lines);
	ASSERT_EQ(linear.size(), 1u);
	ASSERT_EQ(radial.size(), 1u);
	ASSERT_EQ(sweep.size(), 1u);
	EXPECT_EQ(linear[0].gradientId, 1u);
	EXPECT_EQ(radial[0].gradientId, 2u);
	EXPECT_EQ(sweep[0].gradientId, 3u);

	for(const CompositeShape* g : {&linear, &radial, &sweep}) EXPECT_EQ((*g)[0].color, WHITE);

	ASSERT_EQ(atlas.gradients().size(), 3u);
	EXPECT_EQ(atlas.gradients()[0].type, GradientInfo::Type::Linear);
	EXPECT_EQ(atlas.gradients()[1].type, GradientInfo::Type::Radial);
	EXPECT_EQ(atlas.gradients()[2].type, GradientInfo::Type::Sweep);

	// The pad gradient spans exactly the square (its clip box): the font's stops unchanged.
	const GradientInfo& g = atlas.gradients()[0];
	ASSERT_EQ(g.stops.size(), 3u);
	EXPECT_EQ(g.stops[0], (slughorn::GradientStop{0_cv, RED}));
	EXPECT_EQ(g.stops[1], (slughorn::GradientStop{0.5_cv, GREEN}));
	EXPECT_EQ(g.stops[2], (slughorn::GradientStop{1_cv, BLUE}));
	EXPECT_NEAR(slughorn::render::gradientParameter(g, 0.1, 0.5), 0.0, 1e-6);
	EXPECT_NEAR(slughorn::render::gradientParameter(g, 0.4, 0.2), 0.5, 1e-6);
	EXPECT_NEAR(slughorn::render::gradientParameter(g, 0.7, 0.6), 1.0, 1e-6);

	// A radial's extend is its spread: the ramp holds one period, its two stops.
	EXPECT_EQ(atlas.gradients()[1].spread, GradientInfo::Spread::Reflect);
	EXPECT_EQ(atlas.gradients()[1].stops, (std::vector<slughorn::GradientStop>{{0_cv, RED}, {1_cv, BLUE}}));
	// A sweep covers one turn, unrolled: a full turn of a quarter-turn line starting at 30
	// degrees holds both ends and the two sides of four hard edges.
	EXPECT_EQ(atlas.gradients()[2].stops.size(), 10u);
}

// The font's transform paints, applied here to the bar's corners independently.
TEST_F(ColrV1, TransformsPlaceEachLayersOutline) {
	const CompositeShape glyph = load(TRANSFORMS);

	EXPECT_TRUE(lines.empty()) << dump(lines);
	ASSERT_EQ(glyph.size(), 11u);

	struct Affine {
		double xx, xy, dx, yx, yy, dy;
	};
	const auto deg = [](double d) { return d * std::numbers::pi / 180; };
	const auto around = [](Affine m, double cx, double cy) {
		return Affine{m.xx, m.xy, cx - m.xx * cx - m.xy * cy, m.yx, m.yy, cy - m.yx * cx - m.yy * cy};
	};
	const auto rotation = [](double a) { return Affine{std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0}; };
	const std::vector<Affine> placements = {
		{1, 0, 200, 0, 1, -50},
		{0.5, 0, 0, 0, 1.25, 0},
		around({1.5, 0, 0, 0, 0.5, 0}, 400, 400),
		{0.75, 0, 0, 0, 0.75, 0},
		around({0.5, 0, 0, 0, 0.5, 0}, 400, 400),
		rotation(deg(30)),
		around(rotation(deg(-45)), 400, 400),
		{1, -std::tan(deg(20)), 0, 0, 1, 0},
		around({1, 0, 0, std::tan(deg(-15)), 1, 0}, 400, 400),
		{0.5, -0.25, 100, 0.25, 0.75, 50},
	};

	for(std::size_t i = 0; i < placements.size(); i++) {
		const Affine& m = placements[i];
		double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;

		for(const double x : {BAR[0], BAR[2]})
			for(const double y : {BAR[1], BAR[3]}) {
				const double ex = (m.xx * x + m.xy * y + m.dx) / UNITS_PER_EM, ey = (m.yx * x + m.yy * y + m.dy) / UNITS_PER_EM;
				minX = std::min(minX, ex);
				minY = std::min(minY, ey);
				maxX = std::max(maxX, ex);
				maxY = std::max(maxY, ey);
			}

		const slughorn::CurveExtent e = layerExtent(atlas, glyph, i);
		// Fixed-point transform values in the font (F2Dot14 scales, angles) and one float rounding.
		constexpr double SLACK = 2e-4;

		EXPECT_NEAR(e.minX, minX, SLACK) << "layer " << i;
		EXPECT_NEAR(e.minY, minY, SLACK) << "layer " << i;
		EXPECT_NEAR(e.maxX, maxX, SLACK) << "layer " << i;
		EXPECT_NEAR(e.maxY, maxY, SLACK) << "layer " << i;
		EXPECT_EQ(glyph[i].gradientId, 0u);
	}

	EXPECT_EQ(layerColors(glyph)[0], RED);
	EXPECT_EQ(layerColors(glyph)[9], BLUE);

	// The last layer's rotation applies to its gradient only: the square stays, the gradient
	// now runs upwards (red at the bottom edge, blue at the top).
	EXPECT_EQ(atlas.getShape(glyph[10].key)->curves, square());
	ASSERT_EQ(glyph[10].gradientId, 1u);
	const GradientInfo& g = atlas.gradients()[0];
	EXPECT_NEAR(slughorn::render::gradientParameter(g, 0.4, 0.1), 0.0, 1e-4);
	EXPECT_NEAR(slughorn::render::gradientParameter(g, 0.2, 0.7), 1.0, 1e-4);
	EXPECT_NEAR(slughorn::render::gradientParameter(g, 0.6, 0.4), 0.5, 1e-4);
}

TEST_F(ColrV1, ColrGlyphPaintsReuseOtherGraphs) {
	const CompositeShape glyph = load(COLR_GLYPHS);

	ASSERT_EQ(glyph.size(), 3u);
	EXPECT_EQ(glyph[0].color, RED);
	EXPECT_EQ(glyph[1].color, (Color{0, 0, 1, 0.5_cv}));
	EXPECT_EQ(glyph[2].gradientId, 1u);

	const slughorn::CurveExtent moved = layerExtent(atlas, glyph, 2);
	EXPECT_NEAR(moved.minX, 0.2, 1e-6);
	EXPECT_NEAR(moved.maxX, 0.8, 1e-6);
}

TEST_F(ColrV1, RepresentableCompositeIsBackdropThenSource) {
	const CompositeShape glyph = load(COMPOSITE_OVER);

	EXPECT_TRUE(lines.empty()) << dump(lines);
	ASSERT_EQ(glyph.size(), 2u);
	EXPECT_EQ(layerColors(glyph), (std::vector<Color>{RED, BLUE}));
	EXPECT_EQ(atlas.getShape(glyph[0].key)->curves, square());
}

TEST_F(ColrV1, UnrepresentableCompositeModeIsLogged) {
	const CompositeShape glyph = load(COMPOSITE_MULTIPLY);

	EXPECT_EQ(countLines(lines, ft::LOG_WARN, "U+E107: composite mode MULTIPLY cannot be represented with layers; drawn as SRC_OVER"), 1u)
		<< dump(lines);
	ASSERT_EQ(glyph.size(), 2u);
	EXPECT_EQ(layerColors(glyph), (std::vector<Color>{RED, BLUE}));
}

// PaintRadialGradient's two circles, (300, 300, 0) at t = 0 and (400, 400, 300) at t = 1, are the
// gradient's start and end circles: t at a point is the largest whose circle passes through it.
TEST_F(ColrV1, FocalRadialGradientIsATwoCircleGradient) {
	const CompositeShape glyph = load(RADIAL_FOCAL);

	EXPECT_TRUE(lines.empty()) << dump(lines);
	ASSERT_EQ(glyph.size(), 1u);
	ASSERT_EQ(glyph[0].gradientId, 1u);

	const GradientInfo& g = atlas.gradients()[0];

	EXPECT_EQ(g.stops, (std::vector<slughorn::GradientStop>{{0_cv, RED}, {1_cv, BLUE}}));
	EXPECT_NEAR(g.focalX, -1.0 / 3, 1e-6);
	EXPECT_NEAR(g.focalY, -1.0 / 3, 1e-6);
	EXPECT_EQ(g.innerRadius, 0);

	// The focus, the end circle, and a point between: the circle of t has center (300 + 100 t,
	// 300 + 100 t) and radius 300 t, so (550, 550) lies on t = 0.625 (the distance 250 sqrt 2
	// - 100 sqrt 2 t = 300 t).
	const auto at = [&](double x, double y) { return slughorn::render::gradientParameter(g, x / UNITS_PER_EM, y / UNITS_PER_EM); };
	const double between = 250 * std::sqrt(2.0) / (300 + 100 * std::sqrt(2.0));

	EXPECT_NEAR(at(300, 300), 0.0, 1e-6);
	EXPECT_NEAR(at(700, 400), 1.0, 1e-6);
	EXPECT_NEAR(at(400, 100), 1.0, 1e-6);
	EXPECT_NEAR(at(550, 550), between, 1e-6);
}

TEST_F(ColrV1, ClipBoxThatCutsALayerIsLogged) {
	const CompositeShape glyph = load(CLIPPED);

	EXPECT_EQ(countLines(lines, ft::LOG_WARN, "U+E108: the clip box cuts layer 0"), 1u) << dump(lines);
	ASSERT_EQ(glyph.size(), 1u);
	EXPECT_EQ(glyph[0].color, GREEN);
}

// A copy of the COLRv1 font with COLR byte `at` (from the table start) set to the big-endian
// `value` of `size` bytes, written to the test's temporary folder.
std::string patchedColrFont(const std::string& name, uint32_t at, uint32_t value, int size) {
	std::vector<uint8_t> font = slughorn::test::readFile(COLRV1_FONT);
	const std::size_t table = slughorn::test::findTable(font, "COLR").offset;

	for(int i = 0; i < size; i++) font.at(table + at + std::size_t(i)) = static_cast<uint8_t>(value >> (8 * (size - 1 - i)));

	const std::string path = ::testing::TempDir() + name;
	slughorn::test::writeFile(path, font);
	return path;
}

// The glyph ids of make_test_fonts.py's glyph order.
constexpr uint16_t SOLID_LAYERS_GLYPH = 4, COLR_GLYPHS_GLYPH = 9;

TEST(TestFontCOLRv1Errors, ColrGlyphCycleIsSkippedWithAWarning) {
	// Point colrGlyphs' first layer, PaintColrGlyph(solidLayers), at colrGlyphs itself.
	const slughorn::colr::Table table(slughorn::test::tableBytes(slughorn::test::readFile(COLRV1_FONT), "COLR"));
	const uint32_t first = table.layerPaint(table.paint(*table.rootPaint(COLR_GLYPHS_GLYPH)).firstLayer);
	ASSERT_EQ(table.paint(first).glyph, SOLID_LAYERS_GLYPH);

	const std::string path = patchedColrFont("slughorn_colr_cycle.ttf", first + 1, COLR_GLYPHS_GLYPH, 2);
	Atlas atlas;
	std::map<uint32_t, CompositeShape> glyphs;
	std::vector<LogLine> lines;

	EXPECT_EQ(ft::loadEmojiFont(path, {COLR_GLYPHS}, atlas, glyphs, recordingTo(lines)), 1u);
	EXPECT_EQ(countLines(lines, ft::LOG_WARN, "U+E105: PaintColrGlyph of glyph 9 is a cycle; skipped"), 1u) << dump(lines);
	// The other layer (the moved linear gradient) remains.
	ASSERT_EQ(glyphs.at(COLR_GLYPHS).size(), 1u);
	EXPECT_EQ(glyphs.at(COLR_GLYPHS)[0].gradientId, 1u);
}

TEST(TestFontCOLRv1Errors, MalformedPaintIsLoggedAndTheGlyphSkipped) {
	const slughorn::colr::Table table(slughorn::test::tableBytes(slughorn::test::readFile(COLRV1_FONT), "COLR"));
	const uint32_t rootOffset = *table.rootPaint(SOLID_LAYERS_GLYPH);
	const std::string path = patchedColrFont("slughorn_colr_bad_format.ttf", rootOffset, 77, 1);
	Atlas atlas;
	std::map<uint32_t, CompositeShape> glyphs;
	std::vector<LogLine> lines;

	EXPECT_EQ(ft::loadEmojiFont(path, {SOLID_LAYERS, LINEAR_PAD}, atlas, glyphs, recordingTo(lines)), 1u);
	EXPECT_EQ(countLines(lines, ft::LOG_WARN, "U+E100: COLR table: paint format 77 at byte " + std::to_string(rootOffset) +
		" is unknown; skipped"), 1u) << dump(lines);
	EXPECT_EQ(glyphs.count(SOLID_LAYERS), 0u);
	EXPECT_EQ(glyphs.count(LINEAR_PAD), 1u);
}

// --- Rendering: the CPU renderer against a direct evaluation --------------------------------------

// 64 px per em over the em square [0, 1]^2.
const slughorn::GridFrame FRAME{0, 1, 64, 64, 64};

// Straight-line mix of two opaque colors.
Color mix(const Color& a, const Color& b, double f) {
	const auto lerp = [f](slug_t x, slug_t y) { return cv(double(x) + (double(y) - double(x)) * f); };
	return {lerp(a.r, b.r), lerp(a.g, b.g), lerp(a.b, b.b), lerp(a.a, b.a)};
}

Color times(const Color& c, double k) { return {cv(c.r * k), cv(c.g * k), cv(c.b * k), cv(c.a * k)}; }

// The largest and mean channel difference over all pixels, and the largest over the pixels
// inside or outside every layer (exact coverage 0 or 1): there only colors can differ.
struct Difference {
	double max = 0;
	double mean = 0;
	double interiorMax = 0;
};

// expected(x, y) is the premultiplied color at a pixel center; coverages are the layers'
// exact coverage images.
template<typename Expected, typename Skip = bool (*)(double, double)>
Difference compare(const slughorn::render::ColorGrid& image, const std::vector<std::vector<double>>& coverages,
	Expected expected, Skip skip = [](double, double) { return false; }) {
	Difference d;
	std::size_t count = 0;

	for(uint32_t row = 0; row < image.height; row++)
		for(uint32_t col = 0; col < image.width; col++) {
			const std::size_t i = std::size_t(row) * FRAME.width + col;
			const double x = FRAME.left + (col + 0.5) / FRAME.pixelsPerEm, y = FRAME.top - (row + 0.5) / FRAME.pixelsPerEm;
			if(skip(x, y)) continue;

			const Color e = expected(i, x, y);
			const Color& a = image.at(row, col);
			const bool interior = std::all_of(coverages.begin(), coverages.end(),
				[i](const std::vector<double>& c) { return c[i] < 1e-9 || c[i] > 1 - 1e-9; });

			for(const double diff : {a.r - e.r, a.g - e.g, a.b - e.b, a.a - e.a}) {
				d.max = std::max(d.max, std::fabs(diff));
				d.mean += std::fabs(diff);
				count++;

				if(interior) d.interiorMax = std::max(d.interiorMax, std::fabs(diff));
			}
		}

	d.mean /= double(std::max<std::size_t>(count, 1));

	return d;
}

// Inside: 8-bit ramp quantization and 256-texel interpolation. Everywhere: the coverage bound of
// DESIGN.md (no pixel off by more than 0.5; the two-ray coverage errs most at corners) and a
// small mean.
constexpr double MAX_INTERIOR_ERROR = 0.01;
constexpr double MAX_PIXEL_ERROR = 0.5;
constexpr double MAX_MEAN_ERROR = 0.002;

void expectClose(const Difference& d, const std::string& what) {
	std::printf("%s vs direct evaluation: interior max %.4f, all pixels max %.4f mean %.5f\n", what.c_str(), d.interiorMax,
		d.max, d.mean);
	EXPECT_LE(d.interiorMax, MAX_INTERIOR_ERROR) << what;
	EXPECT_LE(d.max, MAX_PIXEL_ERROR) << what;
	EXPECT_LE(d.mean, MAX_MEAN_ERROR) << what;
}

TEST(TestFontRender, ColrV0LayersCompositeSourceOver) {
	Atlas atlas;
	std::map<uint32_t, CompositeShape> glyphs;

	ft::loadEmojiFont(COLRV0_FONT, {0xE000}, atlas, glyphs);
	atlas.build();

	const std::vector<std::vector<double>> coverages{slughorn::exact::coverage(square(), FRAME), slughorn::exact::coverage(disc(), FRAME)};

	// Blue over red, premultiplied.
	expectClose(compare(slughorn::render::renderComposite(atlas, glyphs.at(0xE000), FRAME), coverages,
		[&](std::size_t i, double, double) {
			const double s = coverages[0][i], c = coverages[1][i];
			return Color{cv(s * (1 - c)), 0, cv(c), cv(c + s * (1 - c))};
		}), "COLRv0 U+E000");
}

TEST(TestFontRender, ColrV1GradientsMatchTheirDirectEvaluation) {
	Atlas atlas;
	std::map<uint32_t, CompositeShape> glyphs;

	ft::loadEmojiFont(COLRV1_FONT, {LINEAR_PAD, RADIAL_REFLECT, SWEEP_REPEAT, COMPOSITE_OVER, RADIAL_FOCAL}, atlas, glyphs);
	atlas.build();

	const std::vector<std::vector<double>> squareCoverage{slughorn::exact::coverage(square(), FRAME)};
	const std::vector<std::vector<double>> discCoverage{slughorn::exact::coverage(disc(), FRAME)};
	const auto render = [&](uint32_t codepoint) { return slughorn::render::renderComposite(atlas, glyphs.at(codepoint), FRAME); };

	// Linear: red at x = 100, green at 400, blue at 700 font units.
	expectClose(compare(render(LINEAR_PAD), squareCoverage, [&](std::size_t i, double x, double) {
		const double t = std::clamp((x * UNITS_PER_EM - 100) / 600, 0.0, 1.0);
		return times(t < 0.5 ? mix(RED, GREEN, t * 2) : mix(GREEN, BLUE, t * 2 - 1), squareCoverage[0][i]);
	}), "COLRv1 linear pad");

	// Radial: t = (distance from (400, 400) - 50) / 150, reflected: red, blue, red, ...
	expectClose(compare(render(RADIAL_REFLECT), squareCoverage, [&](std::size_t i, double x, double y) {
		const double t = (std::hypot(x * UNITS_PER_EM - 400, y * UNITS_PER_EM - 400) - 50) / 150;
		const double k = std::floor(t);
		const double f = std::fmod(std::fabs(k), 2.0) == 1.0 ? 1 - (t - k) : t - k;
		return times(mix(RED, BLUE, f), squareCoverage[0][i]);
	}), "COLRv1 radial reflect");

	// Sweep: t = (angle from +x around (500, 400) - 30 degrees) / 90 degrees, repeated: red ->
	// green each quarter turn. The ramp spreads the hard edge at every quarter over one texel
	// (1/255 turn): pixels whose centers lie that close to an edge, or within a pixel of the
	// center, are left out.
	const auto angle = [](double x, double y) {
		const double a = std::atan2(y * UNITS_PER_EM - 400, x * UNITS_PER_EM - 500) - std::numbers::pi / 6;
		return a < 0 ? a + 2 * std::numbers::pi : a;
	};
	const double quarter = std::numbers::pi / 2, texel = 2 * std::numbers::pi / 255;
	const Difference sweep = compare(render(SWEEP_REPEAT), discCoverage, [&](std::size_t i, double x, double y) {
		const double t = angle(x, y) / quarter;
		return times(mix(RED, GREEN, t - std::floor(t)), discCoverage[0][i]);
	}, [&](double x, double y) {
		const double a = std::fmod(angle(x, y), quarter);
		return std::min(a, quarter - a) < texel || std::hypot(x - 0.5, y - 0.4) < 1 / FRAME.pixelsPerEm;
	});
	expectClose(sweep, "COLRv1 sweep repeat");

	// Two circles, (300, 300, 0) to (400, 400, 300): with (u, v) = p - (300, 300), the circle of t
	// passes through p where 70000 t^2 + 200 (u + v) t - (u^2 + v^2) = 0; the larger root, padded.
	expectClose(compare(render(RADIAL_FOCAL), squareCoverage, [&](std::size_t i, double x, double y) {
		const double u = x * UNITS_PER_EM - 300, v = y * UNITS_PER_EM - 300;
		const double t = (-200 * (u + v) + std::sqrt(4e4 * (u + v) * (u + v) + 2.8e5 * (u * u + v * v))) / 1.4e5;
		return times(mix(RED, BLUE, std::clamp(t, 0.0, 1.0)), squareCoverage[0][i]);
	}), "COLRv1 two-circle radial");

	// A composite (SRC_OVER) draws like COLRv0 layers: blue disc over the red square.
	const std::vector<std::vector<double>> both{squareCoverage[0], discCoverage[0]};
	expectClose(compare(render(COMPOSITE_OVER), both, [&](std::size_t i, double, double) {
		const double s = both[0][i], c = both[1][i];
		return Color{cv(s * (1 - c)), 0, cv(c), cv(c + s * (1 - c))};
	}), "COLRv1 composite SRC_OVER");
}

} // namespace
