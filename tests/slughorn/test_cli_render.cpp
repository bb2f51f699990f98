// `slughorn render` of composites: gradient layers and a font's COLR glyphs drawn as
// render::renderComposite draws them, from an atlas file and from the font; --quality exact.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include "cli_png.hpp"
#include "run_cli.hpp"
#include "slughorn/composite_render.hpp"
#include "slughorn/exact_coverage.hpp"
#include "slughorn/freetype.hpp"
#include "slughorn/serial.hpp"

using namespace slughorn;

namespace {

const std::string COLRV1_FONT = SLUGHORN_DATA_DIR "/SlughornTestCOLRv1.ttf";
// COLRv1 test glyphs (data/make_test_fonts.py): a padded linear and a reflected radial gradient.
constexpr uint32_t LINEAR_PAD = 0xE101, RADIAL_REFLECT = 0xE102;

bool contains(const std::string& text, const std::string& fragment) {
	return text.find(fragment) != std::string::npos;
}

std::string fileText(const std::string& path) {
	std::ifstream file(path, std::ios::binary);

	return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

} // namespace

TEST(CliRender, GradientCompositesAreRenderCompositesImage) {
	Atlas atlas;
	std::map<uint32_t, CompositeShape> glyphs;

	ASSERT_EQ(freetype::loadEmojiFont(COLRV1_FONT, {LINEAR_PAD, RADIAL_REFLECT}, atlas, glyphs), 2u);
	atlas.build();

	const std::string dir = testing::TempDir();
	const std::string atlasPath = dir + "cli_render_gradients.slugb";

	serial::write(atlas, atlasPath);

	// 64 x 64 pixels over the em square [-0.1, 1.1]^2.
	const GridFrame frame{-0.1, 1.1, 64 / 1.2, 64, 64};

	for(const uint32_t codepoint : {LINEAR_PAD, RADIAL_REFLECT}) {
		const Key key(codepoint);
		const render::ColorGrid expected = render::renderComposite(atlas, glyphs.at(codepoint), frame);
		const PngPixels want = pixelsOf(cli::colorSurface(expected, Color{1, 1, 1, 1}).get());

		for(const std::string& source : {atlasPath, COLRV1_FONT}) {
			const std::string out = dir + "cli_render_" + key.str() + ".png";
			const std::string raw = dir + "cli_render_" + key.str() + ".f32";
			const RunResult run = runCli("render '" + source + "' " + key.str() + " '" + out + "' --raw '" + raw + "' --size 64 --em-box -0.1 -0.1 1.1 1.1");

			ASSERT_EQ(run.exitCode, 0) << run.output;
			EXPECT_TRUE(contains(run.output, "64x64 px, 53.3 px/em, " + std::to_string(glyphs.at(codepoint).size()) + " layers")) << run.output;

			const PngPixels png = readPixels(out);

			ASSERT_EQ(png.argb, want.argb) << source << " " << key.str();

			// --raw: the composite's alpha.
			const std::string bytes = fileText(raw);

			ASSERT_EQ(bytes.size(), 64u * 64u * 4u);

			for(std::size_t p = 0; p < expected.pixels.size(); p++) {
				float alpha = 0;

				std::memcpy(&alpha, bytes.data() + p * 4, 4);
				ASSERT_EQ(alpha, expected.pixels[p].a) << p;
			}
		}
	}

	// The gradients are there: the linear one goes from red on the left to blue on the right.
	const PngPixels linear = readPixels(dir + "cli_render_U+E101.png");

	EXPECT_GT(PngPixels::channel(linear.at(32, 8), 16), 200);
	EXPECT_GT(PngPixels::channel(linear.at(32, 55), 0), 200);
}

TEST(CliRender, CompositesRefuseWhatOnlyShapesHaveAndKeepTheWindowsAspect) {
	const std::string out = testing::TempDir() + "cli_render_refused.png";

	const RunResult reference = runCli("render '" + COLRV1_FONT + "' U+E101 '" + out + "' --reference");

	EXPECT_EQ(reference.exitCode, 1);
	EXPECT_TRUE(contains(reference.output, "--reference evaluates shapes; U+E101 is a composite")) << reference.output;

	// A composite keeps the window's aspect (an SVG's viewport): the longer side spans --size.
	const RunResult tall = runCli("render '" + COLRV1_FONT + "' U+E101 '" + out + "' --em-box 0 0 1 2 --size 64");

	EXPECT_EQ(tall.exitCode, 0) << tall.output;
	EXPECT_TRUE(contains(tall.output, "32x64 px, 32.0 px/em")) << tall.output;
	EXPECT_EQ(readPixels(out).width, 32u);
	EXPECT_EQ(readPixels(out).height, 64u);

	// A glyph without color layers renders its outline.
	const RunResult outline = runCli(std::string("render '") + SLUGHORN_DATA_DIR "/DejaVuSans.ttf' g '" + out + "' --size 32");

	EXPECT_EQ(outline.exitCode, 0) << outline.output;
	EXPECT_TRUE(contains(outline.output, "curves/pixel (banded)")) << outline.output;
}

// --quality exact: each pixel is the area of the glyph inside it, what exact coverage gives to
// float rounding (the rays are up to a third off at edges); a bad value is a usage error.
TEST(CliRender, QualityExactIsTheAreaInsideEachPixel) {
	const std::string font = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
	const std::string raw = testing::TempDir() + "cli_exact.f32";
	Atlas atlas;

	freetype::loadAsciiFont(font, atlas);

	const Shape& g = *atlas.getShape(Key('g'));
	const std::vector<double> exact = exact::coverage(g.curves, GridFrame{-0.05, 0.8, 24 / 0.9, 24, 24});

	for(const char* quality : {"exact", "rays"}) {
		const RunResult run = runCli("render '" + font + "' g --raw '" + raw + "' --size 24 --em-box -0.05 -0.1 0.85 0.8 --quality " + quality);

		ASSERT_EQ(run.exitCode, 0) << run.output;

		const std::string bytes = fileText(raw);

		ASSERT_EQ(bytes.size(), exact.size() * 4);

		std::vector<float> pixels(exact.size());
		double worst = 0;

		std::memcpy(pixels.data(), bytes.data(), bytes.size());

		for(std::size_t i = 0; i < exact.size(); i++) worst = std::max(worst, std::fabs(double(pixels[i]) - exact[i]));

		if(std::string(quality) == "exact") EXPECT_LT(worst, 1e-5) << run.output;
		else EXPECT_GT(worst, 0.05);
	}

	const RunResult bad = runCli("render '" + font + "' g --raw '" + raw + "' --quality best");

	EXPECT_EQ(bad.exitCode, 2);
	EXPECT_TRUE(contains(bad.output, "--quality wants rays (two rays per pixel) or exact (the area inside each pixel), not 'best'")) << bad.output;
}
