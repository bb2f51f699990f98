#include <gtest/gtest.h>

#include "test_face.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H

#include "slughorn/atlas.hpp"
#include "slughorn/exact_coverage.hpp"
#include "slughorn/freetype.hpp"
#include "slughorn/render.hpp"
#include "slughorn/serial.hpp"

#include "coverage_check.hpp"

namespace ft = slughorn::freetype;
using slughorn::Atlas;
using slughorn::cv;
using slughorn::slug_t;
using namespace slughorn::literals;

namespace {

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

// Printable ASCII, as loadAsciiFont() loads it.
constexpr std::size_t ASCII_COUNT = 126 - 32 + 1;

// Slack for comparing a curve extent (double math on floats) with a box edge rounded to float.
constexpr double BOX_SLACK = 1e-6;

using slughorn::test::Face;

// Every loader that opens a font file throws, naming the path and FreeType's reason.
void expectEveryFileLoaderFails(const std::string& path, Atlas& atlas, const std::string& reason) {
	const std::vector<std::function<void()>> loaders = {
		[&] { ft::loadFontMetrics(path); },
		[&] { ft::loadAsciiFont(path, atlas); },
		[&] { ft::loadFontGlyphs(path, {'A'}, atlas); },
		[&] { ft::loadAllFontGlyphs(path, atlas); },
	};

	for(const auto& load : loaders) {
		try {
			load();
			ADD_FAILURE() << "no exception";
		} catch(const std::runtime_error& error) {
			EXPECT_EQ(std::string(error.what()), "slughorn::freetype: cannot open font '" + path + "': " + reason);
		}
	}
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

std::vector<uint32_t> digits() {
	std::vector<uint32_t> codepoints;

	for(uint32_t c = '0'; c <= '9'; c++) codepoints.push_back(c);

	return codepoints;
}

void expectSameBox(const slughorn::Shape& a, const slughorn::Shape& b) {
	EXPECT_EQ(a.bearingX, b.bearingX);
	EXPECT_EQ(a.bearingY, b.bearingY);
	EXPECT_EQ(a.width, b.width);
	EXPECT_EQ(a.height, b.height);
}

} // namespace

TEST(FreeType, MetricsOfDejaVuSans) {
	const Face face(FONT);
	const slughorn::FontMetrics m = ft::loadFontMetrics(FONT);
	const double upem = face.unitsPerEm();
	const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face.get(), FT_SFNT_OS2));
	const auto* post = static_cast<const TT_Postscript*>(FT_Get_Sfnt_Table(face.get(), FT_SFNT_POST));

	ASSERT_NE(os2, nullptr);
	ASSERT_NE(post, nullptr);

	EXPECT_EQ(m.unitsPerEM, 2048u);
	EXPECT_EQ(m.ascenderRatio, cv(os2->sTypoAscender / upem));
	EXPECT_EQ(m.descenderRatio, cv(-os2->sTypoDescender / upem));
	EXPECT_GT(m.descenderRatio, 0);
	EXPECT_EQ(m.lineGapRatio, cv(os2->sTypoLineGap / upem));

	// DejaVu's OS/2 table is version 1 (no sCapHeight): the heights come from 'H' and 'x'.
	const bool hasHeights = os2->version >= 2 && os2->sCapHeight > 0;
	const double capHeight = hasHeights ? os2->sCapHeight : static_cast<double>(face.metrics('H').horiBearingY);
	const double xHeight = hasHeights ? os2->sxHeight : static_cast<double>(face.metrics('x').horiBearingY);

	EXPECT_EQ(m.capHeightRatio, cv(capHeight / upem));
	EXPECT_EQ(m.xHeightRatio, cv(xHeight / upem));
	EXPECT_NEAR(m.capHeightRatio, 0.729, 0.001);
	EXPECT_NEAR(m.xHeightRatio, 0.547, 0.001);

	EXPECT_EQ(m.underlinePositionRatio, cv(post->underlinePosition / upem));
	EXPECT_LT(m.underlinePositionRatio, 0);
	EXPECT_EQ(m.underlineThicknessRatio, cv(post->underlineThickness / upem));

	const slughorn::FontMetrics fromFace = ft::readFontMetrics(face.get());

	EXPECT_EQ(fromFace.ascenderRatio, m.ascenderRatio);
	EXPECT_EQ(fromFace.capHeightRatio, m.capHeightRatio);
	EXPECT_EQ(fromFace.unitsPerEM, m.unitsPerEM);
}

TEST(FreeType, MissingFontFileNamesThePathAndFreeTypesError) {
	const std::string path = "/nonexistent/slughorn/font.ttf";
	Atlas atlas;

	expectEveryFileLoaderFails(path, atlas, "cannot open resource");
}

TEST(FreeType, CorruptFontFileNamesThePath) {
	const std::string path = testing::TempDir() + "slughorn_corrupt_font.ttf";

	std::ofstream(path) << "this is not a font";

	Atlas atlas;

	expectEveryFileLoaderFails(path, atlas, "unknown file format");

	EXPECT_TRUE(atlas.shapes().empty());
}

namespace {

// DejaVu Sans with its header and tables intact but its glyph data garbage, written to a
// temporary file: FreeType opens it, and each outline fails to load.
std::string writeBrokenGlyfFont() {
	std::ifstream in(FONT, std::ios::binary);
	std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
	const auto u16 = [&](std::size_t at) { return std::size_t(uint8_t(bytes[at])) << 8 | uint8_t(bytes[at + 1]); };
	const auto u32 = [&](std::size_t at) { return u16(at) << 16 | u16(at + 2); };
	bool patched = false;

	// The sfnt table directory: 12-byte header, then 16-byte records (tag, checksum, offset, length).
	for(std::size_t record = 12; record < 12 + 16 * u16(4); record += 16) {
		if(std::string(&bytes[record], 4) != "glyf") continue;

		std::fill_n(bytes.begin() + std::ptrdiff_t(u32(record + 8)), u32(record + 12), char(0xFF));
		patched = true;
	}

	EXPECT_TRUE(patched);

	const std::string path = testing::TempDir() + "slughorn_broken_glyf.ttf";

	std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));

	return path;
}

} // namespace

// Each failure is logged with the codepoint and FreeType's error.
TEST(FreeType, BrokenGlyphDataIsLoggedPerGlyph) {
	const std::string path = writeBrokenGlyfFont();
	std::vector<LogLine> lines;
	Atlas atlas;
	const std::size_t added = ft::loadAsciiFont(path, atlas, recordingTo(lines));

	EXPECT_LT(added, ASCII_COUNT);
	EXPECT_EQ(added + countLines(lines, ft::LOG_WARN, "slughorn::freetype: cannot load U+"), ASCII_COUNT);
	EXPECT_EQ(countLines(lines, ft::LOG_WARN, "slughorn::freetype: cannot load U+0041: invalid composite glyph"), 1u);
	EXPECT_EQ(atlas.getShape('A'), nullptr);

	// What did load has no outline to break (the space).
	for(const slughorn::Shape& shape : atlas.shapes()) EXPECT_TRUE(shape.empty()) << shape.key.str();
}

TEST(FreeType, NullFaceIsRejected) {
	Atlas atlas;

	EXPECT_THROW(ft::readFontMetrics(nullptr), std::invalid_argument);
	EXPECT_THROW(ft::loadGlyph(nullptr, 'A', atlas), std::invalid_argument);
	EXPECT_THROW(ft::loadAllGlyphs(nullptr, atlas), std::invalid_argument);
}

TEST(FreeType, AsciiFontAddsNinetyFiveShapes) {
	Atlas atlas;

	EXPECT_EQ(ft::loadAsciiFont(FONT, atlas), ASCII_COUNT);
	ASSERT_EQ(atlas.shapes().size(), ASCII_COUNT);

	for(uint32_t c = 32; c <= 126; c++) EXPECT_NE(atlas.getShape(c), nullptr) << c;
}

TEST(FreeType, GlyphMetricsAreFreeTypesInEms) {
	const Face face(FONT);
	Atlas atlas;

	const std::vector<uint32_t> glyphs = {'A', 'g', 'W', '@', 'j'};

	ft::loadFontGlyphs(FONT, glyphs, atlas);

	for(const uint32_t c : glyphs) {
		const slughorn::Shape* shape = atlas.getShape(c);
		const FT_Glyph_Metrics m = face.metrics(c);

		ASSERT_NE(shape, nullptr);
		EXPECT_EQ(shape->bearingX, face.em(m.horiBearingX)) << c;
		EXPECT_EQ(shape->bearingY, face.em(m.horiBearingY)) << c;
		EXPECT_EQ(shape->width, face.em(m.width)) << c;
		EXPECT_EQ(shape->height, face.em(m.height)) << c;
		EXPECT_EQ(shape->advance, face.em(m.horiAdvance)) << c;
		// Curves stay relative to the glyph origin.
		EXPECT_EQ(shape->originX, 0);
		EXPECT_EQ(shape->originY, 0);
	}
}

TEST(FreeType, EveryContourIsClosedAndInsideTheMetricsBox) {
	Atlas atlas;

	ft::loadAsciiFont(FONT, atlas);

	for(const slughorn::Shape& shape : atlas.shapes()) {
		SCOPED_TRACE(shape.key.str());

		const slughorn::Contours contours = atlas.getShapeContours(shape.key);

		for(const slughorn::Curves& contour : contours) {
			ASSERT_FALSE(contour.empty());
			EXPECT_EQ(contour.back().x3, contour.front().x1);
			EXPECT_EQ(contour.back().y3, contour.front().y1);
		}

		if(shape.empty()) continue;

		const slughorn::CurveExtent e = slughorn::exactExtent(shape.curves);

		EXPECT_GE(e.minX, double(shape.bearingX) - BOX_SLACK);
		EXPECT_LE(e.maxX, double(shape.bearingX) + double(shape.width) + BOX_SLACK);
		EXPECT_LE(e.maxY, double(shape.bearingY) + BOX_SLACK);
		EXPECT_GE(e.minY, double(shape.bearingY) - double(shape.height) - BOX_SLACK);
	}
}

TEST(FreeType, ContourCountMatchesTheOutline) {
	const Face face(FONT);
	Atlas atlas;

	const std::vector<uint32_t> glyphs = {'8', 'B', 'o', 'i'};

	ft::loadFontGlyphs(FONT, glyphs, atlas);

	for(const uint32_t c : glyphs) {
		ASSERT_EQ(FT_Load_Glyph(face.get(), FT_Get_Char_Index(face.get(), c), FT_LOAD_NO_SCALE), 0);
		EXPECT_EQ(atlas.getShapeContours(c).size(), static_cast<std::size_t>(face.get()->glyph->outline.n_contours)) << c;
	}
}

TEST(FreeType, LinesHaveTheirControlPointAtTheMidpoint) {
	// DejaVu's 'A' and 'W' are straight lines only.
	Atlas atlas;

	const std::vector<uint32_t> glyphs = {'A', 'W'};

	ft::loadFontGlyphs(FONT, glyphs, atlas);

	for(const uint32_t c : glyphs) {
		const slughorn::Shape* shape = atlas.getShape(c);

		ASSERT_NE(shape, nullptr);
		ASSERT_FALSE(shape->curves.empty());

		for(const slughorn::Curve& curve : shape->curves) {
			// Font units on a 2048 grid: the midpoint is exactly representable.
			EXPECT_EQ(double(curve.x2), (double(curve.x1) + double(curve.x3)) * 0.5);
			EXPECT_EQ(double(curve.y2), (double(curve.y1) + double(curve.y3)) * 0.5);
		}
	}
}

TEST(FreeType, SpaceIsEmptyWithAnAdvance) {
	const Face face(FONT);
	Atlas atlas;

	ASSERT_TRUE(ft::loadGlyph(face.get(), ' ', atlas));

	const slughorn::Shape* space = atlas.getShape(' ');

	ASSERT_NE(space, nullptr);
	EXPECT_TRUE(space->empty());
	EXPECT_GT(space->advance, 0);
	EXPECT_EQ(space->advance, face.em(face.metrics(' ').horiAdvance));
}

TEST(FreeType, CodepointsAlreadyPresentAreSkipped) {
	const Face face(FONT);
	std::vector<LogLine> lines;
	const ft::LoadConfig config = recordingTo(lines);
	Atlas atlas;

	EXPECT_EQ(ft::loadAsciiFont(FONT, atlas, config), ASCII_COUNT);
	EXPECT_EQ(ft::loadAsciiFont(FONT, atlas, config), 0u);
	EXPECT_EQ(countLines(lines, ft::LOG_INFO, "already loaded"), ASCII_COUNT);
	EXPECT_FALSE(ft::loadGlyph(face.get(), 'A', atlas, config));
	EXPECT_EQ(atlas.shapes().size(), ASCII_COUNT);

	// Duplicates inside one list load once; a new codepoint still loads.
	EXPECT_EQ(ft::loadGlyphs(face.get(), {0xE9, 0xE9, 'A'}, atlas, config), 1u);
}

TEST(FreeType, MissingCodepointIsLoggedAtNotice) {
	const Face face(FONT);
	// Plane 16 private use: no font in data/ maps it.
	constexpr uint32_t ABSENT = 0x10FFFD;

	ASSERT_EQ(FT_Get_Char_Index(face.get(), ABSENT), 0u);

	std::vector<LogLine> lines;
	Atlas atlas;

	EXPECT_FALSE(ft::loadGlyph(face.get(), ABSENT, atlas, recordingTo(lines)));
	ASSERT_EQ(lines.size(), 1u);
	EXPECT_EQ(lines[0].level, ft::LOG_NOTICE);
	EXPECT_EQ(lines[0].message, "slughorn::freetype: font 'DejaVu Sans' has no glyph for U+10FFFD; skipped");
	EXPECT_EQ(atlas.getShape(ABSENT), nullptr);
	EXPECT_EQ(ft::loadFontGlyphs(FONT, {'A', ABSENT, 'B'}, atlas), 2u);
}

TEST(FreeType, RangesListsAndTheCharmap) {
	const Face face(FONT);
	Atlas atlas;

	EXPECT_EQ(ft::loadGlyphRange(face.get(), 'a', 'z', atlas), 26u);
	EXPECT_EQ(ft::loadGlyphRange(face.get(), 'z', 'a', atlas), 0u);
	EXPECT_EQ(ft::loadGlyphs(face.get(), {'A', 'Z', '0', '9'}, atlas), 4u);

	std::size_t charmap = 0;
	FT_UInt index = 0;

	for(FT_ULong c = FT_Get_First_Char(face.get(), &index); index != 0; c = FT_Get_Next_Char(face.get(), c, &index))
		charmap++;

	EXPECT_EQ(ft::loadAllGlyphs(face.get(), atlas), charmap - 30);
	EXPECT_EQ(atlas.shapes().size(), charmap);

	// The file loader loads the same charmap, and nothing more on top of what is there.
	Atlas fromFile;

	EXPECT_EQ(ft::loadAllFontGlyphs(FONT, fromFile), charmap);
	EXPECT_EQ(ft::loadAllFontGlyphs(FONT, fromFile), 0u);
	EXPECT_EQ(fromFile.getShape(0x2603)->curves, atlas.getShape(0x2603)->curves);
}

namespace {

// The face's charmap, in its order.
std::vector<uint32_t> charmapOf(FT_Face face) {
	std::vector<uint32_t> codepoints;
	FT_UInt index = 0;

	for(FT_ULong c = FT_Get_First_Char(face, &index); index != 0; c = FT_Get_Next_Char(face, c, &index))
		codepoints.push_back(static_cast<uint32_t>(c));

	return codepoints;
}

// The charmap loaded one glyph per call: every batch is too small to read on several threads.
Atlas loadGlyphByGlyph(const std::string& path, const ft::LoadConfig& config = {}) {
	const Face face(path);
	Atlas atlas;

	for(const uint32_t c : charmapOf(face.get())) ft::loadGlyph(face.get(), c, atlas, config);

	return atlas;
}

// Everything the built atlas holds, as .slugb bytes (shape table, keys, order, textures).
std::string builtBytes(Atlas& atlas) {
	atlas.build();

	std::ostringstream out;

	slughorn::serial::writeBinary(atlas, out);

	return out.str();
}

} // namespace

// A charmap loaded in one call (read on several threads where there are several cores) builds
// the same atlas, byte for byte, as one loaded a glyph at a time, through the file loader, a
// caller's file face and a caller's memory face.
TEST(FreeType, CharmapLoadedInOneCallMatchesGlyphByGlyphByteForByte) {
	Atlas serial = loadGlyphByGlyph(FONT);
	const std::string expected = builtBytes(serial);

	ASSERT_GT(serial.shapes().size(), 5000u);

	Atlas fromFile;

	ft::loadAllFontGlyphs(FONT, fromFile);
	EXPECT_TRUE(builtBytes(fromFile) == expected);
	EXPECT_EQ(fromFile.textures().curveTexture.bytes, serial.textures().curveTexture.bytes);
	EXPECT_EQ(fromFile.textures().bandTexture.bytes, serial.textures().bandTexture.bytes);

	const Face face(FONT);

	// FreeType maps a font file into memory, so that the loader can open more faces of it.
	EXPECT_EQ(face.get()->stream->read, nullptr);

	Atlas fromFace;

	ft::loadAllGlyphs(face.get(), fromFace);
	EXPECT_TRUE(builtBytes(fromFace) == expected);

	std::ifstream in(FONT, std::ios::binary);
	const std::vector<FT_Byte> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
	FT_Library library = nullptr;
	FT_Face memoryFace = nullptr;

	ASSERT_EQ(FT_Init_FreeType(&library), 0);
	ASSERT_EQ(FT_New_Memory_Face(library, bytes.data(), FT_Long(bytes.size()), 0, &memoryFace), 0);

	Atlas fromMemory;

	ft::loadAllGlyphs(memoryFace, fromMemory);
	EXPECT_TRUE(builtBytes(fromMemory) == expected);

	FT_Done_Face(memoryFace);
	FT_Done_FreeType(library);
}

// A face whose outlines a new face would not reproduce (a transform) is read on its own thread,
// with the transform applied as FreeType applies it.
TEST(FreeType, TransformedFaceLoadsAsOneGlyphAtATime) {
	FT_Matrix shear{0x10000, 0x4000, 0, 0x10000};
	const Face face(FONT);

	FT_Set_Transform(face.get(), &shear, nullptr);

	Atlas serial;

	for(const uint32_t c : charmapOf(face.get())) ft::loadGlyph(face.get(), c, serial);

	Atlas batch;

	ft::loadAllGlyphs(face.get(), batch);
	EXPECT_TRUE(builtBytes(batch) == builtBytes(serial));
}

// The failures of a parallel read are logged as a read on one thread logs them, in order.
TEST(FreeType, CharmapLoadedInOneCallLogsAsGlyphByGlyph) {
	const std::string path = writeBrokenGlyfFont();
	std::vector<LogLine> expected;
	std::vector<LogLine> lines;

	loadGlyphByGlyph(path, recordingTo(expected));

	Atlas atlas;

	ft::loadAllFontGlyphs(path, atlas, recordingTo(lines));
	ASSERT_GT(expected.size(), 5000u);
	ASSERT_EQ(lines.size(), expected.size());

	for(std::size_t i = 0; i < lines.size(); i++) {
		EXPECT_EQ(lines[i].level, expected[i].level) << i;
		ASSERT_EQ(lines[i].message, expected[i].message) << i;
	}
}

TEST(FreeType, UniformTabularDigitsShareOneBoxAndKeepTheirCurves) {
	const Face face(FONT);
	std::vector<LogLine> lines;
	ft::LoadConfig config = recordingTo(lines);
	config.uniform = true;

	Atlas uniform;
	Atlas plain;

	ASSERT_EQ(ft::loadFontGlyphs(FONT, digits(), uniform, config), 10u);
	ASSERT_EQ(ft::loadFontGlyphs(FONT, digits(), plain), 10u);

	// The union of the digits' boxes, from FreeType.
	FT_Pos minX = 0, minY = 0, maxX = 0, maxY = 0;

	for(const uint32_t c : digits()) {
		const FT_Glyph_Metrics m = face.metrics(c);
		const bool first = c == '0';

		minX = first ? m.horiBearingX : std::min(minX, m.horiBearingX);
		maxX = first ? m.horiBearingX + m.width : std::max(maxX, m.horiBearingX + m.width);
		maxY = first ? m.horiBearingY : std::max(maxY, m.horiBearingY);
		minY = first ? m.horiBearingY - m.height : std::min(minY, m.horiBearingY - m.height);
	}

	for(const uint32_t c : digits()) {
		const slughorn::Shape* shape = uniform.getShape(c);

		ASSERT_NE(shape, nullptr);
		EXPECT_EQ(shape->bearingX, face.em(minX));
		EXPECT_EQ(shape->bearingY, face.em(maxY));
		EXPECT_EQ(shape->width, face.em(maxX - minX));
		EXPECT_EQ(shape->height, face.em(maxY - minY));
		// DejaVu's digits are tabular: the curves are not moved.
		EXPECT_EQ(shape->curves, plain.getShape(c)->curves) << c;
		EXPECT_EQ(shape->advance, plain.getShape(c)->advance) << c;
	}

	EXPECT_EQ(countLines(lines, ft::LOG_INFO, "centering"), 0u);
}

TEST(FreeType, UniformProportionalGlyphsAreCenteredInTheSharedBox) {
	std::vector<LogLine> lines;
	ft::LoadConfig config = recordingTo(lines);
	config.uniform = true;

	Atlas atlas;

	ASSERT_EQ(ft::loadFontGlyphs(FONT, {'i', 'W', ' '}, atlas, config), 3u);
	EXPECT_EQ(countLines(lines, ft::LOG_INFO, "centering"), 1u);

	const slughorn::Shape* i = atlas.getShape('i');
	const slughorn::Shape* w = atlas.getShape('W');
	const slughorn::Shape* space = atlas.getShape(' ');

	ASSERT_TRUE(i && w && space);
	expectSameBox(*i, *w);
	expectSameBox(*i, *space);

	const double center = double(i->bearingX) + double(i->width) * 0.5;

	for(const slughorn::Shape* shape : {i, w}) {
		const slughorn::CurveExtent e = slughorn::exactExtent(shape->curves);

		EXPECT_NEAR((e.minX + e.maxX) * 0.5, center, BOX_SLACK) << shape->key.str();
		EXPECT_GE(e.minX, double(shape->bearingX) - BOX_SLACK);
		EXPECT_LE(e.maxX, double(shape->bearingX) + double(shape->width) + BOX_SLACK);
	}

	// Advances stay each glyph's own.
	EXPECT_NE(i->advance, w->advance);
}

TEST(FreeType, StrategySplitsArriveInTheShape) {
	std::vector<std::size_t> seen;
	ft::LoadConfig config;

	config.strategy = [&seen](const slughorn::Curves& curves) {
		seen.push_back(curves.size());
		return std::pair<std::vector<slug_t>, std::vector<slug_t>>{{0.5_cv}, {0.25_cv, 0.75_cv}};
	};

	Atlas atlas;

	ASSERT_EQ(ft::loadFontGlyphs(FONT, {'A', ' ', 'B'}, atlas, config), 3u);

	// Not asked for the empty space.
	ASSERT_EQ(seen.size(), 2u);

	for(const uint32_t c : std::vector<uint32_t>{'A', 'B'}) {
		const slughorn::Shape* shape = atlas.getShape(c);

		ASSERT_NE(shape, nullptr);
		EXPECT_EQ(shape->splitsX, std::vector<slug_t>{0.5_cv});
		EXPECT_EQ(shape->splitsY, (std::vector<slug_t>{0.25_cv, 0.75_cv}));
	}

	EXPECT_EQ(seen[0], atlas.getShape('A')->curves.size());
}

TEST(FreeType, LoadedGlyphsBuildAndRender) {
	Atlas atlas;

	ft::loadAsciiFont(FONT, atlas);
	atlas.build();

	const slughorn::render::Grid grid = slughorn::render::decode(atlas, 'g').renderGrid(32, 32);
	double ink = 0;

	for(const slug_t coverage : grid.pixels) ink += coverage;

	// 'g' covers a fair share of its box, far from all of it.
	EXPECT_GT(ink, 0.15 * 32 * 32);
	EXPECT_LT(ink, 0.7 * 32 * 32);
}

// Every printable ASCII glyph of DejaVu Sans at 64 px per em against its exact coverage: no pixel
// off by more than 0.5, the mean absolute error per glyph printed as a table (and recorded).
TEST(FreeType, EveryAsciiGlyphMatchesExactCoverageAt64Px) {
	constexpr double PIXELS_PER_EM = 64;
	// Pixels around the glyph box.
	constexpr double MARGIN = 2;

	Atlas atlas;

	ASSERT_EQ(ft::loadAsciiFont(FONT, atlas), ASCII_COUNT);
	atlas.build();

	std::ostringstream table;
	slughorn::test::ErrorStats total;
	double worstMean = 0;
	double worstMax = 0;
	std::size_t glyphs = 0;

	table << "[coverage] DejaVu Sans at 64 px/em, banded CPU render vs exact coverage\n"
		<< "  glyph  pixels  mean-abs-error  max-error  streaks\n";

	for(uint32_t c = 33; c <= 126; c++) {
		const slughorn::Shape* shape = atlas.getShape(c);

		ASSERT_NE(shape, nullptr);
		ASSERT_FALSE(shape->empty()) << c;

		const double m = MARGIN / PIXELS_PER_EM;
		const auto pixels = [&](slug_t extent) { return uint32_t(std::ceil(double(extent) * PIXELS_PER_EM + 2 * MARGIN)); };
		const slughorn::GridFrame frame{double(shape->bearingX) - m, double(shape->bearingY) + m, PIXELS_PER_EM,
			pixels(shape->width), pixels(shape->height)};
		const slughorn::test::ErrorStats stats = slughorn::test::compare(
			slughorn::render::decode(atlas, c).renderFrame(frame),
			slughorn::exact::coverage(shape->curves, frame, shape->fillRule));

		EXPECT_EQ(stats.streaks, 0u) << "glyph '" << char(c) << "', max error " << stats.max;
		slughorn::test::accumulate(total, stats);

		table << "  '" << char(c) << "'    " << std::setw(6) << stats.pixels << "  " << std::setw(14) << std::fixed
			<< std::setprecision(6) << stats.meanAbs << "  " << std::setw(9) << stats.max << "  " << std::setw(7)
			<< stats.streaks << "\n";
		RecordProperty("mae_U+" + std::to_string(c), std::to_string(stats.meanAbs));
		worstMean = std::max(worstMean, stats.meanAbs);
		worstMax = std::max(worstMax, stats.max);
		glyphs++;
	}

	table << "  " << glyphs << " glyphs; worst mean abs error " << worstMean << ", worst pixel " << worstMax << "\n";
	std::cout << table.str();
	slughorn::test::report("DejaVu Sans at 64 px/em, all glyphs", total);
	EXPECT_EQ(glyphs, ASCII_COUNT - 1);
	slughorn::test::expectWithin(total, {0.00253, 0.0132}, "all glyphs");
	EXPECT_LE(worstMean, 0.0067);
}
