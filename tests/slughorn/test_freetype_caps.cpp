// The FreeType backend's caps on what a font declares (MAX_FONT_GLYPHS, MAX_GLYPH_POINTS,
// MAX_GLYPH_CONTOURS, MAX_COLOR_GLYPH_LAYERS): the COLRv0 test font patched in memory to declare
// more, refused by messages that name the font and the field, with nothing added to the atlas.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "slughorn/atlas.hpp"
#include "slughorn/freetype.hpp"

#include "expect_error.hpp"
#include "sfnt_tables.hpp"
#include "test_face.hpp"

namespace ft = slughorn::freetype;
using slughorn::Atlas;
using slughorn::Key;

namespace {

const std::string COLRV0_FONT = SLUGHORN_DATA_DIR "/SlughornTestCOLRv0.ttf";
const std::string FONT_NAME = "font 'Slughorn Test COLRv0'";

// Glyph indices of the test font (data/make_test_fonts.py): 'square' and the last glyph,
// 'threeLayers', whose glyf data the patches replace (its loca entry is the table's last).
constexpr uint32_t SQUARE_GLYPH = 1;
constexpr uint32_t LAST_GLYPH = 5;

void put16(std::vector<uint8_t>& out, uint32_t value) {
	out.push_back(static_cast<uint8_t>(value >> 8));
	out.push_back(static_cast<uint8_t>(value));
}

void put32(std::vector<uint8_t>& out, uint32_t value) {
	put16(out, value >> 16);
	put16(out, value & 0xFFFF);
}

// A TrueType simple glyph with `contours` contours and `points` points, all on-curve at the
// origin (repeated flags, no coordinate bytes): tiny, however many points it declares.
std::vector<uint8_t> simpleGlyph(uint32_t contours, uint32_t points) {
	constexpr uint8_t ON_CURVE_SAME_XY = 0x01 | 0x10 | 0x20, REPEAT = 0x08;
	std::vector<uint8_t> glyph;

	put16(glyph, contours);

	for(int i = 0; i < 4; i++) put16(glyph, 0); // the box

	for(uint32_t c = 0; c < contours; c++) put16(glyph, c + 1 == contours ? points - 1 : c); // end points

	put16(glyph, 0); // no instructions

	for(uint32_t left = points; left > 0;) {
		const uint32_t run = std::min<uint32_t>(left, 256);

		glyph.push_back(run == 1 ? ON_CURVE_SAME_XY : ON_CURVE_SAME_XY | REPEAT);

		if(run > 1) glyph.push_back(static_cast<uint8_t>(run - 1));

		left -= run;
	}

	if(glyph.size() % 2) glyph.push_back(0);

	return glyph;
}

// The test font with its last glyph's outline replaced by `glyph` (the font has short loca
// offsets, in units of 2 bytes).
std::vector<uint8_t> withLastGlyph(const std::vector<uint8_t>& glyph) {
	std::vector<uint8_t> font = slughorn::test::readFile(COLRV0_FONT);
	std::vector<uint8_t> glyf = slughorn::test::tableBytes(font, "glyf");
	const slughorn::test::TableSpan loca = slughorn::test::findTable(font, "loca");

	if(glyf.size() % 2) glyf.push_back(0);

	const std::size_t start = glyf.size();
	const auto setLoca = [&](uint32_t index, std::size_t offset) {
		font.at(loca.offset + 2 * index) = static_cast<uint8_t>(offset / 2 >> 8);
		font.at(loca.offset + 2 * index + 1) = static_cast<uint8_t>(offset / 2);
	};

	glyf.insert(glyf.end(), glyph.begin(), glyph.end());
	setLoca(LAST_GLYPH, start);
	setLoca(LAST_GLYPH + 1, glyf.size());

	return slughorn::test::replaceTable(font, "glyf", glyf);
}

// The test font with a COLRv0 table whose one base glyph (the last) has `layers` layers, each the
// square in palette color 0.
std::vector<uint8_t> withLayers(uint32_t layers) {
	std::vector<uint8_t> colr;

	put16(colr, 0);      // version
	put16(colr, 1);      // base glyph records
	put32(colr, 14);     // their offset
	put32(colr, 20);     // the layer records' offset
	put16(colr, layers); // layer records
	put16(colr, LAST_GLYPH);
	put16(colr, 0); // first layer
	put16(colr, layers);

	for(uint32_t i = 0; i < layers; i++) {
		put16(colr, SQUARE_GLYPH);
		put16(colr, 0);
	}

	return slughorn::test::replaceTable(slughorn::test::readFile(COLRV0_FONT), "COLR", colr);
}

// The test font with a COLRv1 table whose one base glyph (the last) is a PaintColrLayers of one
// PaintColrLayers per entry of `groups` (a PaintColrLayers holds at most 255 layers), group g of
// groups[g] layers, each layer the one PaintGlyph of the square over a PaintSolid of palette color 0.
std::vector<uint8_t> withColrV1Layers(const std::vector<uint32_t>& groups) {
	constexpr uint32_t HEADER = 34, BASE_GLYPH_LIST = HEADER, BASE_GLYPH_LIST_SIZE = 4 + 6, PAINT_COLR_LAYERS_SIZE = 6;
	constexpr uint32_t LAYER_LIST = BASE_GLYPH_LIST + BASE_GLYPH_LIST_SIZE, PAINT_GLYPH_SIZE = 6;
	const auto groupCount = static_cast<uint32_t>(groups.size());
	const uint32_t largest = *std::max_element(groups.begin(), groups.end());
	// The LayerList: the groups, then `largest` entries that are all the PaintGlyph; then the
	// paints: the root, the groups, the PaintGlyph, its PaintSolid.
	const uint32_t root = LAYER_LIST + 4 + 4 * (groupCount + largest);
	const uint32_t firstGroup = root + PAINT_COLR_LAYERS_SIZE;
	const uint32_t paintGlyph = firstGroup + PAINT_COLR_LAYERS_SIZE * groupCount;
	const uint32_t solid = paintGlyph + PAINT_GLYPH_SIZE;
	std::vector<uint8_t> colr;

	put16(colr, 1); // version
	put16(colr, 0); // no base glyph records (COLRv0)
	put32(colr, 0); // their offset
	put32(colr, 0); // the layer records' offset
	put16(colr, 0); // layer records
	put32(colr, BASE_GLYPH_LIST);
	put32(colr, LAYER_LIST);
	put32(colr, 0); // ClipList
	put32(colr, 0); // DeltaSetIndexMap
	put32(colr, 0); // ItemVariationStore

	put32(colr, 1); // BaseGlyphList: one record
	put16(colr, LAST_GLYPH);
	put32(colr, root - BASE_GLYPH_LIST);

	put32(colr, groupCount + largest);

	for(uint32_t g = 0; g < groupCount; g++) put32(colr, firstGroup + PAINT_COLR_LAYERS_SIZE * g - LAYER_LIST);
	for(uint32_t i = 0; i < largest; i++) put32(colr, paintGlyph - LAYER_LIST);

	const auto colrLayers = [&](uint32_t count, uint32_t first) {
		colr.push_back(1); // PaintColrLayers
		colr.push_back(static_cast<uint8_t>(count));
		put32(colr, first);
	};

	colrLayers(groupCount, 0);

	for(const uint32_t layers : groups) colrLayers(layers, groupCount);

	colr.push_back(10); // PaintGlyph, its paint an Offset24
	colr.push_back(0);
	put16(colr, solid - paintGlyph);
	put16(colr, SQUARE_GLYPH);
	colr.push_back(2);    // PaintSolid
	put16(colr, 0);       // palette index
	put16(colr, 0x4000);  // alpha 1.0 (F2DOT14)

	return slughorn::test::replaceTable(slughorn::test::readFile(COLRV0_FONT), "COLR", colr);
}

// The LOG_WARN lines of a load.
struct Warnings {
	std::vector<std::string> lines;

	ft::LoadConfig config() {
		ft::LoadConfig config;
		config.log = [this](int level, const std::string& message) {
			if(level == slughorn::LOG_WARN) lines.push_back(message);
		};
		return config;
	}

	// The one warning there is, or every line for the failure message.
	std::string only() const {
		std::string all;

		for(const std::string& line : lines) all += line + "\n";

		return lines.size() == 1 ? lines.front() : "(" + std::to_string(lines.size()) + " warnings)\n" + all;
	}
};

void expectSkippedOutline(uint32_t contours, uint32_t points, const std::string& field) {
	const slughorn::test::Face face(withLastGlyph(simpleGlyph(contours, points)));

	ASSERT_NE(face.get(), nullptr);

	// FreeType itself loads the glyph: the refusal is ours.
	ASSERT_EQ(FT_Load_Glyph(face.get(), LAST_GLYPH, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING), 0);
	ASSERT_EQ(face.get()->glyph->outline.n_points, static_cast<short>(points));

	Atlas atlas;
	Warnings warnings;

	EXPECT_EQ(ft::loadGlyphIndices(face.get(), {{LAST_GLYPH, Key("patched")}, {SQUARE_GLYPH, Key("square")}}, atlas, warnings.config()), 1u);
	EXPECT_EQ(atlas.getShape(Key("patched")), nullptr);
	EXPECT_NE(atlas.getShape(Key("square")), nullptr);
	EXPECT_EQ(warnings.only(), "slughorn::freetype: " + FONT_NAME + ": patched has " + std::to_string(field == "n_points" ? points : contours) +
		" outline " + (field == "n_points" ? "points (n_points), more than MAX_GLYPH_POINTS (16384)" :
			"contours (n_contours), more than MAX_GLYPH_CONTOURS (2048)") + "; skipped");
}

TEST(FreetypeCaps, GlyphWithMorePointsThanTheCapIsSkippedByName) {
	static_assert(ft::MAX_GLYPH_POINTS == 16384);
	expectSkippedOutline(1, ft::MAX_GLYPH_POINTS + 1, "n_points");
	expectSkippedOutline(1, 20000, "n_points");
}

TEST(FreetypeCaps, GlyphWithMoreContoursThanTheCapIsSkippedByName) {
	static_assert(ft::MAX_GLYPH_CONTOURS == 2048);
	// FreeType refuses 4095 contours or more itself.
	expectSkippedOutline(ft::MAX_GLYPH_CONTOURS + 1, ft::MAX_GLYPH_CONTOURS + 1, "n_contours");
	expectSkippedOutline(4000, 4000, "n_contours");
}

TEST(FreetypeCaps, GlyphAtTheCapsLoads) {
	const slughorn::test::Face face(withLastGlyph(simpleGlyph(ft::MAX_GLYPH_CONTOURS, ft::MAX_GLYPH_POINTS)));
	Atlas atlas;
	Warnings warnings;

	ft::loadGlyphIndices(face.get(), {{LAST_GLYPH, Key("patched")}}, atlas, warnings.config());

	// Points at one place make no curves: nothing is added, but nothing is refused either.
	for(const std::string& line : warnings.lines) EXPECT_EQ(line.find("MAX_GLYPH"), std::string::npos) << line;
}

TEST(FreetypeCaps, ColorGlyphWithMoreLayersThanTheCapIsSkippedByName) {
	static_assert(ft::MAX_COLOR_GLYPH_LAYERS == 4096);

	for(const uint32_t layers : {uint32_t(ft::MAX_COLOR_GLYPH_LAYERS + 1), uint32_t(60000)}) {
		const slughorn::test::Face face(withLayers(layers));
		Atlas atlas;
		Warnings warnings;

		EXPECT_EQ(ft::loadColorGlyphIndices(face.get(), {{LAST_GLYPH, Key("patched")}}, nullptr, atlas, nullptr, warnings.config()), 0u);
		EXPECT_TRUE(atlas.shapes().empty());
		EXPECT_EQ(warnings.only(), "slughorn::freetype: patched: " + FONT_NAME + ": the color glyph has " + std::to_string(layers) +
			" layers (COLR numLayers), more than MAX_COLOR_GLYPH_LAYERS (4096); skipped");
	}

	// At the cap, every layer is read.
	const slughorn::test::Face face(withLayers(ft::MAX_COLOR_GLYPH_LAYERS));
	Atlas atlas;
	std::vector<ft::IndexedGlyph> uncolored;

	EXPECT_EQ(ft::loadColorGlyphIndices(face.get(), {{LAST_GLYPH, Key("patched")}}, nullptr, atlas, &uncolored), 1u);
	ASSERT_NE(atlas.getComposite(Key("patched")), nullptr);
	EXPECT_EQ(atlas.getComposite(Key("patched"))->layers.size(), ft::MAX_COLOR_GLYPH_LAYERS);
}

// A COLRv1 glyph declares no layer count: its layers are counted as its paint graph reaches them.
TEST(FreetypeCaps, ColorV1GlyphReachingMoreLayersThanTheCapIsSkippedByName) {
	// 16 groups of 255 and one of 16 are the cap's 4096 layers; one more is refused.
	std::vector<uint32_t> groups(16, 255);

	groups.push_back(17);

	const slughorn::test::Face over(withColrV1Layers(groups));
	Atlas atlas;
	Warnings warnings;

	EXPECT_EQ(ft::loadColorGlyphIndices(over.get(), {{LAST_GLYPH, Key("patched")}}, nullptr, atlas, nullptr, warnings.config()), 0u);
	EXPECT_TRUE(atlas.shapes().empty());
	EXPECT_EQ(warnings.only(), "slughorn::freetype: patched: " + FONT_NAME +
		": the color glyph has at least 4097 layers (PaintGlyph), more than MAX_COLOR_GLYPH_LAYERS (4096); skipped");

	// At the cap, every layer is read.
	groups.back() = 16;

	const slughorn::test::Face atCap(withColrV1Layers(groups));
	Atlas read;
	Warnings quiet;

	EXPECT_EQ(ft::loadColorGlyphIndices(atCap.get(), {{LAST_GLYPH, Key("patched")}}, nullptr, read, nullptr, quiet.config()), 1u);
	ASSERT_NE(read.getComposite(Key("patched")), nullptr);
	EXPECT_EQ(read.getComposite(Key("patched"))->layers.size(), ft::MAX_COLOR_GLYPH_LAYERS);
	EXPECT_TRUE(quiet.lines.empty()) << quiet.only();
}

// No sfnt font can declare more than 65535 glyphs (maxp's count is 16-bit), so the face's
// count is patched where FreeType keeps it, as another format's loader would set it.
TEST(FreetypeCaps, FaceWithMoreGlyphsThanTheCapIsRefusedByName) {
	const slughorn::test::Face face(slughorn::test::readFile(COLRV0_FONT));
	const FT_Long declared = face.get()->num_glyphs;
	const std::string message = "slughorn::freetype: " + FONT_NAME + " declares 65537 glyphs (num_glyphs), more than MAX_FONT_GLYPHS (65536)";
	Atlas atlas;

	face.get()->num_glyphs = ft::MAX_FONT_GLYPHS + 1;

	slughorn::test::expectThrowsWith([&] { ft::GlyphKeys keys(face.get()); }, message);
	slughorn::test::expectThrowsWith([&] { ft::loadGlyphIndices(face.get(), {{SQUARE_GLYPH, Key("square")}}, atlas); }, message);
	slughorn::test::expectThrowsWith([&] { ft::loadAllGlyphs(face.get(), atlas); }, message);
	slughorn::test::expectThrowsWith([&] { ft::readFontMetrics(face.get()); }, message);
	EXPECT_TRUE(atlas.shapes().empty());

	face.get()->num_glyphs = ft::MAX_FONT_GLYPHS;
	EXPECT_NO_THROW(ft::GlyphKeys keys(face.get()));

	face.get()->num_glyphs = declared;
}

} // namespace
