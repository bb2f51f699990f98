// An atlas that grows after build(): appended shapes and gradients leave what is built byte for
// byte, and a grown atlas equals one built in one go with the same insertion order.

#include <gtest/gtest.h>

#include <sstream>

#include "atlas_equality.hpp"
#include "expect_error.hpp"
#include "slughorn/atlas.hpp"
#include "slughorn/freetype.hpp"
#include "slughorn/render.hpp"
#include "slughorn/serial.hpp"
#include "test_face.hpp"
#include "test_shapes.hpp"

namespace {

using slughorn::Atlas;
using slughorn::Key;
using namespace slughorn::literals;

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

std::vector<uint32_t> printableAscii() {
	std::vector<uint32_t> codepoints;

	for(uint32_t c = 32; c <= 126; c++) codepoints.push_back(c);

	return codepoints;
}

std::string binaryFile(const Atlas& atlas) {
	std::ostringstream out;

	slughorn::serial::writeBinary(atlas, out);

	return out.str();
}

slughorn::GradientInfo twoStops(slughorn::slug_t x) {
	slughorn::GradientInfo gradient;

	gradient.stops = {{0_cv, {1, 0, 0, 1}}, {1_cv, {0, 0, 1, 1}}};
	gradient.transform = slughorn::buildLinearGradientMatrix(0, 0, x, 0);

	return gradient;
}

Atlas::ShapeInfo unitSquare() {
	Atlas::ShapeInfo square;

	square.curves = slughorn::test::rectangle(0, 0, 1, 1);

	return square;
}

// The bytes of `after` that `before` had: the same up to `builtBytes`, however the rest grew.
void expectPrefixKept(const Atlas::TextureData& before, const Atlas::TextureData& after, std::size_t builtBytes) {
	ASSERT_GE(after.bytes.size(), builtBytes);
	EXPECT_TRUE(std::equal(before.bytes.begin(), before.bytes.begin() + std::ptrdiff_t(builtBytes), after.bytes.begin()));
}

TEST(AtlasGrowth, GlyphByGlyphEqualsOneBuildByteForByte) {
	slughorn::test::Face face(FONT);
	Atlas whole(64);

	ASSERT_EQ(slughorn::freetype::loadGlyphs(face.get(), printableAscii(), whole), 95u);
	whole.build();

	// A narrow atlas makes glyphs straddle rows, so appends start inside a built row.
	Atlas grown(64);

	for(const uint32_t c : printableAscii()) {
		const Atlas::PackingStats built = grown.getPackingStats();
		const Atlas::Textures before = grown.textures();

		ASSERT_EQ(slughorn::freetype::loadGlyphs(face.get(), {c}, grown), 1u);
		EXPECT_TRUE(grown.hasPendingChanges());
		grown.build();
		EXPECT_FALSE(grown.hasPendingChanges());

		expectPrefixKept(before.curveTexture, grown.getCurveTextureData(), std::size_t(built.curveTexels) * 16);
		expectPrefixKept(before.bandTexture, grown.getBandTextureData(), std::size_t(built.bandTexels) * 8);

		// Only the named rows changed.
		const Atlas::BuildChanges& changes = grown.getLastBuildChanges();
		const std::size_t unchangedBandBytes = std::size_t(changes.bandRows.begin) * 64 * 8;

		if(c > 32) {
			EXPECT_EQ(changes.curveRows.begin, built.curveTexels / 64) << c;
			EXPECT_EQ(changes.curveRows.end, grown.getCurveTextureData().height);
			EXPECT_TRUE(std::equal(before.bandTexture.bytes.begin(), before.bandTexture.bytes.begin() + std::ptrdiff_t(unchangedBandBytes),
				grown.getBandTextureData().bytes.begin()));
		}

		EXPECT_EQ(changes.shapes, (Atlas::Range{uint32_t(c - 32), uint32_t(c - 31)}));
		EXPECT_TRUE(changes.gradients.empty());
	}

	slughorn::test::expectSameAtlas(whole, grown);
	EXPECT_EQ(binaryFile(whole), binaryFile(grown));

	// And so they render alike; checked through the CPU renderer on a few glyphs all the same.
	for(const uint32_t c : {uint32_t('g'), uint32_t('@'), uint32_t('W')}) {
		const slughorn::render::Grid a = slughorn::render::decode(whole, Key(c)).renderGrid(48, 48);
		const slughorn::render::Grid b = slughorn::render::decode(grown, Key(c)).renderGrid(48, 48);

		EXPECT_EQ(a.pixels, b.pixels) << c;
	}
}

TEST(AtlasGrowth, ARestoredAtlasGrowsAsIfBuiltInOneGo) {
	slughorn::test::Face face(FONT);
	Atlas whole(128);
	const std::vector<uint32_t> ascii = printableAscii();
	const std::vector<uint32_t> firstHalf(ascii.begin(), ascii.begin() + 40);
	const std::vector<uint32_t> secondHalf(ascii.begin() + 40, ascii.end());

	slughorn::freetype::loadGlyphs(face.get(), ascii, whole);
	whole.addGradient(twoStops(1));
	whole.addGradient(twoStops(2));
	whole.build();

	Atlas half(128);

	slughorn::freetype::loadGlyphs(face.get(), firstHalf, half);
	half.addGradient(twoStops(1));
	half.build();

	const std::string halfFile = binaryFile(half);
	Atlas read = slughorn::serial::read(std::span(reinterpret_cast<const uint8_t*>(halfFile.data()), halfFile.size()));

	EXPECT_FALSE(read.hasPendingChanges());
	EXPECT_EQ(read.builtShapeCount(), 40u);
	slughorn::freetype::loadGlyphs(face.get(), secondHalf, read);
	EXPECT_EQ(read.addGradient(twoStops(2)), 2u);
	read.build();

	const Atlas::BuildChanges& changes = read.getLastBuildChanges();

	EXPECT_EQ(changes.shapes, (Atlas::Range{40, 95}));
	EXPECT_EQ(changes.gradients, (Atlas::Range{1, 2}));
	EXPECT_EQ(changes.gradientRows, (Atlas::Range{1, 2}));
	slughorn::test::expectSameAtlas(whole, read);
	EXPECT_EQ(binaryFile(whole), binaryFile(read));
}

TEST(AtlasGrowth, BuildWithNothingAddedChangesNothing) {
	Atlas atlas(64);
	const Atlas::ShapeInfo square = unitSquare();
	atlas.addShape("square", square);
	atlas.build();

	const Atlas::BuildChanges& first = atlas.getLastBuildChanges();

	EXPECT_EQ(first.curveRows, (Atlas::Range{0, 1}));
	EXPECT_EQ(first.bandRows, (Atlas::Range{0, 1}));
	EXPECT_EQ(first.shapes, (Atlas::Range{0, 1}));

	const Atlas::Textures before = atlas.textures();
	const Atlas::PackingStats stats = atlas.getPackingStats();

	atlas.build();
	EXPECT_EQ(atlas.getLastBuildChanges(), Atlas::BuildChanges{});
	EXPECT_EQ(atlas.textures().curveTexture, before.curveTexture);
	EXPECT_EQ(atlas.textures().bandTexture, before.bandTexture);
	EXPECT_EQ(atlas.getPackingStats(), stats);

	// A composite alone is a change that packs nothing.
	EXPECT_TRUE(atlas.addComposite("pair", {}));
	EXPECT_TRUE(atlas.hasPendingChanges());
	atlas.build();
	EXPECT_TRUE(atlas.getLastBuildChanges().curveRows.empty());
	EXPECT_EQ(atlas.getPackingStats().composites, 1u);
}

TEST(AtlasGrowth, UnbuiltShapesCannotBeRenderedOrWritten) {
	Atlas atlas(64);
	const Atlas::ShapeInfo square = unitSquare();
	atlas.addShape("built", square);
	atlas.build();
	atlas.addShape("late", square);

	EXPECT_EQ(atlas.builtShapeCount(), 1u);
	EXPECT_NO_THROW((void)slughorn::render::decode(atlas, "built"));
	slughorn::test::expectThrowsWith([&] { (void)slughorn::render::decode(atlas, "late"); },
		"render::decode: shape 'late' was added after the atlas' last build()");
	slughorn::test::expectThrowsWith([&] { (void)binaryFile(atlas); }, "added since its last build(); call build() first");

	atlas.build();
	EXPECT_NO_THROW((void)slughorn::render::decode(atlas, "late"));
}

TEST(AtlasGrowth, AFullAtlasNamesTheShapeAndKeepsWhatIsBuilt) {
	slughorn::test::Face face(FONT);
	Atlas atlas(64);

	atlas.setMaxTextureHeight(8);
	EXPECT_EQ(atlas.getMaxTextureHeight(), 8u);
	slughorn::freetype::loadGlyphs(face.get(), {'a', 'b'}, atlas);
	atlas.build();

	const Atlas::Textures before = atlas.textures();
	const Atlas::PackingStats stats = atlas.getPackingStats();
	std::string message;
	uint32_t failed = 0;

	// Glyph after glyph until one does not fit.
	for(uint32_t c = 'c'; c <= '~' && message.empty(); c++) {
		Atlas::PackingStats last = atlas.getPackingStats();

		slughorn::freetype::loadGlyphs(face.get(), {c}, atlas);

		try {
			atlas.build();
		} catch(const std::length_error& e) {
			message = e.what();
			failed = c;
			EXPECT_EQ(atlas.getPackingStats(), last);
		}
	}

	ASSERT_NE(failed, 0u) << "8 rows of 64 texels held a-~";
	EXPECT_NE(message.find("Atlas::build: shape '" + Key(failed).str() + "' does not fit"), std::string::npos) << message;
	EXPECT_NE(message.find("more than 8; use a wider atlas or a second one"), std::string::npos) << message;
	EXPECT_NE(message.find("what was added since the last build() is removed again"), std::string::npos) << message;

	// The failed glyph is gone, the built ones are intact, and the atlas still grows.
	EXPECT_EQ(atlas.getShape(Key(failed)), nullptr);
	EXPECT_FALSE(atlas.hasPendingChanges());
	EXPECT_EQ(atlas.builtShapeCount(), atlas.shapes().size());
	expectPrefixKept(before.curveTexture, atlas.getCurveTextureData(), std::size_t(stats.curveTexels) * 16);
	EXPECT_NO_THROW((void)slughorn::render::decode(atlas, Key('a')));

	const Atlas::ShapeInfo square = unitSquare();
	atlas.addShape("small", square);
	EXPECT_NO_THROW(atlas.build());

	slughorn::test::expectThrowsWith([&] { atlas.setMaxTextureHeight(2); }, "Atlas::setMaxTextureHeight: 2 rows must be in [");
	slughorn::test::expectThrowsWith([&] { atlas.setMaxTextureHeight(Atlas::MAX_TEXTURE_HEIGHT + 1); }, "16385 rows must be in");
}

TEST(AtlasGrowth, GradientsAppendRows) {
	Atlas atlas(64);

	EXPECT_EQ(atlas.addGradient(twoStops(1)), 1u);
	atlas.build();

	const std::vector<uint8_t> firstRow = atlas.getGradientTextureData().bytes;

	EXPECT_EQ(atlas.addGradient(twoStops(3)), 2u);
	atlas.build();
	ASSERT_EQ(atlas.getGradientTextureData().height, 2u);
	EXPECT_TRUE(std::equal(firstRow.begin(), firstRow.end(), atlas.getGradientTextureData().bytes.begin()));
	EXPECT_EQ(atlas.getLastBuildChanges().gradientRows, (Atlas::Range{1, 2}));

	Atlas capped(64);

	capped.setMaxTextureHeight(1);
	capped.addGradient(twoStops(1));
	capped.build();
	capped.addGradient(twoStops(2));
	slughorn::test::expectThrowsWith([&] { capped.build(); }, "gradient 2 does not fit: the gradient texture has at most 1 rows");
	EXPECT_EQ(capped.gradients().size(), 1u);
}

} // namespace
