#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include <slughorn/freetype.hpp>
#include <slughorn/render.hpp>
#include <slughorn/serial.hpp>

#include "atlas_equality.hpp"

using namespace slughorn;

namespace {

const std::string UPSTREAM_JSON = SLUGHORN_DATA_DIR "/slughorn1/dejavu-ascii.slug";
const std::string UPSTREAM_BINARY = SLUGHORN_DATA_DIR "/slughorn1/dejavu-ascii.slugb";
const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

constexpr uint32_t FIRST_PRINTABLE = 32;
constexpr uint32_t LAST_PRINTABLE = 126;
// Pixels per side of the comparison grid: 40 px/em-ish for a cap-height glyph.
constexpr uint32_t GRID = 40;

const Atlas& fontAtlas() {
	static const Atlas atlas = [] {
		Atlas a;

		freetype::loadAsciiFont(FONT, a);
		a.build();

		return a;
	}();

	return atlas;
}

std::string fileBytes(const std::string& path) {
	std::ifstream file(path, std::ios::binary);

	return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

} // namespace

class UpstreamImport : public testing::TestWithParam<std::string> {};

TEST_P(UpstreamImport, HasEveryGlyphWithTheFontsMetricsAndCoverage) {
	const Atlas imported = serial::read(GetParam());
	const Atlas& font = fontAtlas();

	ASSERT_TRUE(imported.is_built());
	ASSERT_EQ(imported.shapes().size(), 95u);
	EXPECT_TRUE(imported.compositeKeys().empty());
	EXPECT_TRUE(imported.gradients().empty());

	double worst = 0;

	for(uint32_t cp = FIRST_PRINTABLE; cp <= LAST_PRINTABLE; cp++) {
		const Shape* shape = imported.getShape(cp);
		const Shape* expected = font.getShape(cp);

		ASSERT_NE(shape, nullptr) << "U+" << std::hex << cp;
		ASSERT_NE(expected, nullptr);
		EXPECT_FLOAT_EQ(shape->bearingX, expected->bearingX) << shape->key;
		EXPECT_FLOAT_EQ(shape->bearingY, expected->bearingY) << shape->key;
		EXPECT_FLOAT_EQ(shape->width, expected->width) << shape->key;
		EXPECT_FLOAT_EQ(shape->height, expected->height) << shape->key;
		EXPECT_FLOAT_EQ(shape->advance, expected->advance) << shape->key;
		// 1.x splits some segments differently ('u' has one more curve), so counts may differ;
		// what must agree is the coverage.
		EXPECT_EQ(shape->curves.empty(), expected->curves.empty()) << shape->key;

		// The same pixels (the FreeType glyph's frame) through each atlas's own band lists.
		const render::Sampler fromFont = render::decode(font, cp);
		const GridFrame frame = fromFont.fitFrame(GRID, GRID);
		const render::Grid want = fromFont.renderFrame(frame);
		const render::Grid got = render::decode(imported, cp).renderFrame(frame);

		for(std::size_t i = 0; i < want.pixels.size(); i++) worst = std::max(worst, double(std::fabs(got.pixels[i] - want.pixels[i])));
	}

	// Curves of the 1.x file and of FreeType agree to float rounding, so coverage does too.
	EXPECT_LT(worst, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Samples, UpstreamImport, testing::Values(UPSTREAM_JSON, UPSTREAM_BINARY));

TEST(UpstreamImportForms, JsonAndBinaryGiveTheSameAtlas) {
	test::expectSameAtlas(serial::read(UPSTREAM_JSON), serial::read(UPSTREAM_BINARY));
}

TEST(UpstreamImportForms, CompositesAreImported) {
	std::string json = fileBytes(UPSTREAM_JSON);
	const std::string composite =
		"\"composites\": [{\"key\": {\"type\": \"name\", \"value\": \"AB\"}, \"advance\": 1.5, \"layers\": ["
		"{\"key\": {\"type\": \"codepoint\", \"value\": 65}, \"color\": [1, 0, 0, 1], \"transform\": [0, 0, 0], \"effect_id\": 2,"
		" \"effect_param\": 0.5, \"gradient_id\": 0, \"draw_mode\": 0, \"blend_mode\": 0},"
		"{\"key\": {\"type\": \"codepoint\", \"value\": 66}, \"color\": [0, 0, 1, 0.5], \"transform\": [0.7, 0, 0.25], \"effect_id\": 0,"
		" \"effect_param\": 0, \"gradient_id\": 0, \"draw_mode\": 0, \"blend_mode\": 0}]}]";
	const std::size_t at = json.find("\"composites\": []");

	ASSERT_NE(at, std::string::npos);
	json.replace(at, std::string("\"composites\": []").size(), composite);

	const Atlas atlas = serial::read(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(json.data()), json.size()), "edited");
	const CompositeShape* ab = atlas.getComposite("AB");

	ASSERT_NE(ab, nullptr);
	EXPECT_EQ(ab->advance, 1.5f);
	ASSERT_EQ(ab->size(), 2u);
	EXPECT_EQ((*ab)[0].key, Key('A'));
	EXPECT_EQ((*ab)[0].color, (Color{1, 0, 0, 1}));
	EXPECT_EQ((*ab)[0].effectId, 2u);
	EXPECT_EQ((*ab)[0].effectParam, 0.5f);
	EXPECT_EQ((*ab)[1].transform, (Transform{0.7f, 0, 0.25f}));
	EXPECT_EQ((*ab)[1].color.a, 0.5f);
}

TEST(UpstreamImportForms, LyingBandListsAreRejected) {
	std::string json = fileBytes(UPSTREAM_JSON);
	const std::size_t at = json.find("\"band_tex_y\": 29");

	ASSERT_NE(at, std::string::npos);
	json.replace(at, std::string("\"band_tex_y\": 29").size(), "\"band_tex_y\": 29999");

	try {
		serial::read(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(json.data()), json.size()), "lying.slug");
		ADD_FAILURE() << "no ReadError";
	} catch(const serial::ReadError& error) {
		EXPECT_NE(std::string(error.what()).find("'lying.slug': shapes[0].band_tex_y: is 29999"), std::string::npos) << error.what();
	}
}
