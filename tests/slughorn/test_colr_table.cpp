// The COLR v1 reader against the generated COLRv1 test font (data/make_test_fonts.py), and on
// truncated and corrupted tables.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "slughorn/detail/colr_table.hpp"

#include "sfnt_tables.hpp"

using slughorn::colr::Paint;
using slughorn::colr::Table;

namespace {

const std::string COLRV1_FONT = SLUGHORN_DATA_DIR "/SlughornTestCOLRv1.ttf";

// The generator's glyph order: .notdef, square, disc, bar, then the color glyphs.
constexpr uint16_t SQUARE = 1, DISC = 2, BAR = 3;
constexpr uint16_t SOLID_LAYERS = 4, LINEAR_PAD = 5, RADIAL_REFLECT = 6, SWEEP_REPEAT = 7, TRANSFORMS = 8, COLR_GLYPHS = 9,
	COMPOSITE_OVER = 10, COMPOSITE_MULTIPLY = 11, CLIPPED = 12, RADIAL_FOCAL = 13;

std::vector<uint8_t> colrBytes() { return slughorn::test::tableBytes(slughorn::test::readFile(COLRV1_FONT), "COLR"); }

Paint root(const Table& table, uint16_t glyph) {
	const auto offset = table.rootPaint(glyph);
	EXPECT_TRUE(offset) << "glyph " << glyph;
	return table.paint(offset.value_or(0));
}

// Reads every paint reachable from every base glyph (depth-limited); returns how many.
std::size_t walkAll(const Table& table) {
	std::size_t count = 0;
	const auto visit = [&](auto& self, uint32_t offset, int depth) -> void {
		if(depth > 16 || count > 10000) return;

		const Paint p = table.paint(offset);
		count++;

		switch(p.type) {
		case Paint::Type::Glyph:
		case Paint::Type::Transform: self(self, p.child, depth + 1); break;
		case Paint::Type::Composite:
			self(self, p.child, depth + 1);
			self(self, p.backdrop, depth + 1);
			break;
		case Paint::Type::ColrLayers:
			for(uint32_t i = 0; i < p.numLayers; i++) self(self, table.layerPaint(p.firstLayer + i), depth + 1);
			break;
		case Paint::Type::ColrGlyph:
			if(const auto r = table.rootPaint(p.glyph)) self(self, *r, depth + 1);
			break;
		default: break;
		}
	};

	for(uint16_t glyph = 0; glyph < 16; glyph++) {
		table.clipBox(glyph);

		if(const auto r = table.rootPaint(glyph)) visit(visit, *r, 0);
	}

	return count;
}

TEST(ColrTable, BaseGlyphsAndClipBoxes) {
	const Table table(colrBytes());

	EXPECT_EQ(table.version(), 1);

	for(uint16_t glyph = 0; glyph < SOLID_LAYERS; glyph++) EXPECT_FALSE(table.rootPaint(glyph)) << glyph;
	for(uint16_t glyph = SOLID_LAYERS; glyph <= RADIAL_FOCAL; glyph++) EXPECT_TRUE(table.rootPaint(glyph)) << glyph;

	EXPECT_FALSE(table.rootPaint(RADIAL_FOCAL + 1));

	const auto solid = table.clipBox(SOLID_LAYERS);
	ASSERT_TRUE(solid);
	EXPECT_EQ(solid->xMin, 100);
	EXPECT_EQ(solid->yMin, 100);
	EXPECT_EQ(solid->xMax, 800);
	EXPECT_EQ(solid->yMax, 700);

	const auto clipped = table.clipBox(CLIPPED);
	ASSERT_TRUE(clipped);
	EXPECT_EQ(clipped->xMin, 200);
	EXPECT_EQ(clipped->yMax, 600);
	EXPECT_FALSE(table.clipBox(RADIAL_REFLECT));
}

TEST(ColrTable, PaintsReadAsTheGeneratorWroteThem) {
	const Table table(colrBytes());

	const Paint layers = root(table, SOLID_LAYERS);
	ASSERT_EQ(layers.type, Paint::Type::ColrLayers);
	ASSERT_EQ(layers.numLayers, 2u);
	const Paint discLayer = table.paint(table.layerPaint(layers.firstLayer + 1));
	ASSERT_EQ(discLayer.type, Paint::Type::Glyph);
	EXPECT_EQ(discLayer.glyph, DISC);
	const Paint halfBlue = table.paint(discLayer.child);
	EXPECT_EQ(halfBlue.type, Paint::Type::Solid);
	EXPECT_EQ(halfBlue.paletteIndex, 1);
	EXPECT_EQ(halfBlue.alpha, 0.5);

	const Paint linearGlyph = root(table, LINEAR_PAD);
	EXPECT_EQ(linearGlyph.glyph, SQUARE);
	const Paint linear = table.paint(linearGlyph.child);
	ASSERT_EQ(linear.type, Paint::Type::LinearGradient);
	EXPECT_EQ(linear.format, 4);
	EXPECT_EQ((std::vector<double>{linear.x0, linear.y0, linear.x1, linear.y1, linear.x2, linear.y2}),
		(std::vector<double>{100, 0, 700, 0, 100, 300}));
	EXPECT_EQ(linear.colorLine.extend, slughorn::colr::Extend::Pad);
	ASSERT_EQ(linear.colorLine.stops.size(), 3u);
	EXPECT_EQ(linear.colorLine.stops[1].offset, 0.5);
	EXPECT_EQ(linear.colorLine.stops[1].paletteIndex, 2);

	const Paint radial = table.paint(root(table, RADIAL_REFLECT).child);
	ASSERT_EQ(radial.type, Paint::Type::RadialGradient);
	EXPECT_EQ((std::vector<double>{radial.x0, radial.y0, radial.r0, radial.x1, radial.y1, radial.r1}),
		(std::vector<double>{400, 400, 50, 400, 400, 200}));
	EXPECT_EQ(radial.colorLine.extend, slughorn::colr::Extend::Reflect);

	const Paint sweep = table.paint(root(table, SWEEP_REPEAT).child);
	ASSERT_EQ(sweep.type, Paint::Type::SweepGradient);
	EXPECT_EQ(sweep.x0, 500);
	EXPECT_EQ(sweep.y0, 400);
	// 30 and 120 degrees, as F2DOT14 half turns.
	EXPECT_NEAR(sweep.startAngle, std::numbers::pi / 6, 1e-4);
	EXPECT_NEAR(sweep.endAngle, 2 * std::numbers::pi / 3, 1e-4);
	EXPECT_EQ(sweep.colorLine.extend, slughorn::colr::Extend::Repeat);

	const Paint transforms = root(table, TRANSFORMS);
	ASSERT_EQ(transforms.numLayers, 11u);
	const Paint scale = table.paint(table.layerPaint(transforms.firstLayer + 1));
	ASSERT_EQ(scale.type, Paint::Type::Transform);
	EXPECT_EQ(scale.format, 16);
	EXPECT_EQ(scale.transform, (slughorn::colr::Affine{0.5, 0, 0, 0, 1.25, 0}));
	EXPECT_EQ(table.paint(scale.child).glyph, BAR);

	const Paint around = table.paint(table.layerPaint(transforms.firstLayer + 4));
	EXPECT_EQ(around.format, 22);
	// Uniform 0.5 around (400, 400) keeps the center.
	EXPECT_EQ(around.transform.apply({400, 400}).x, 400);
	EXPECT_EQ(around.transform.apply({400, 400}).y, 400);
	EXPECT_EQ(around.transform.apply({500, 400}).x, 450);

	const Paint colrGlyphs = root(table, COLR_GLYPHS);
	const Paint reuse = table.paint(table.layerPaint(colrGlyphs.firstLayer));
	EXPECT_EQ(reuse.type, Paint::Type::ColrGlyph);
	EXPECT_EQ(reuse.glyph, SOLID_LAYERS);

	EXPECT_EQ(root(table, COMPOSITE_OVER).compositeMode, slughorn::colr::CompositeMode::SrcOver);
	EXPECT_EQ(root(table, COMPOSITE_MULTIPLY).compositeMode, slughorn::colr::CompositeMode::Multiply);
	EXPECT_STREQ(slughorn::colr::compositeModeName(root(table, COMPOSITE_MULTIPLY).compositeMode), "MULTIPLY");

	EXPECT_GT(walkAll(table), 40u);
}

void expectError(const std::function<void()>& f, const std::string& fragment) {
	try {
		f();
		ADD_FAILURE() << "no exception; expected one saying '" << fragment << "'";
	} catch(const std::runtime_error& e) {
		EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
	}
}

TEST(ColrTable, MalformedHeadersAndPaintsSayWhatIsWrong) {
	std::vector<uint8_t> bytes = colrBytes();

	expectError([&] { Table(std::vector<uint8_t>(bytes.begin(), bytes.begin() + 20)); }, "COLR table: the version 1 header needs 34 bytes");

	std::vector<uint8_t> v2 = bytes;
	v2[1] = 2;
	expectError([&] { Table{v2}; }, "COLR table: version 2 is not supported");

	const uint32_t at = *Table(bytes).rootPaint(CLIPPED);
	bytes[at] = 99;
	expectError([&] { Table(bytes).paint(at); }, "paint format 99 at byte " + std::to_string(at) + " is unknown");

	expectError([&] { Table(colrBytes()).paint(uint32_t(colrBytes().size() + 5)); }, "is beyond the table's");
}

// Every truncation and many random corruptions: a result or a std::runtime_error, nothing else.
TEST(ColrTable, TruncatedAndCorruptedTablesOnlyThrowRuntimeErrors) {
	const std::vector<uint8_t> bytes = colrBytes();
	std::size_t rejected = 0;

	const auto attempt = [&](std::vector<uint8_t> data) {
		try {
			walkAll(Table(std::move(data)));
		} catch(const std::runtime_error&) {
			rejected++;
		}
	};

	for(std::size_t length = 0; length < bytes.size(); length++)
		attempt(std::vector<uint8_t>(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(length)));

	// A truncated table loses paints the graph refers to.
	EXPECT_GT(rejected, bytes.size() / 2);

	std::mt19937 rng(7);
	std::uniform_int_distribution<std::size_t> position(0, bytes.size() - 1);
	std::uniform_int_distribution<int> value(0, 255);

	for(int i = 0; i < 3000; i++) {
		std::vector<uint8_t> data = bytes;

		for(int k = 0; k < 1 + i % 4; k++) data[position(rng)] = static_cast<uint8_t>(value(rng));

		attempt(std::move(data));
	}
}

} // namespace
