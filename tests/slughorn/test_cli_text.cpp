// `slughorn text`: its pixels against the CPU renderer (render::renderComposite over the whole
// image) and exact coverage of the same layout, built here by the rule its help states; features,
// color glyphs, --svg and its errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "cli_png.hpp"
#include "font_face.hpp"
#include "run_cli.hpp"
#include "slughorn/composite_render.hpp"
#include "slughorn/exact_coverage.hpp"
#include "slughorn/freetype.hpp"
#include "slughorn/harfbuzz.hpp"

using namespace slughorn;

namespace {

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
const std::string COLRV1_FONT = SLUGHORN_DATA_DIR "/SlughornTestCOLRv1.ttf";

bool contains(const std::string& text, const std::string& fragment) {
	return text.find(fragment) != std::string::npos;
}

std::string fileText(const std::string& path) {
	std::ifstream file(path, std::ios::binary);

	return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

// The scene `slughorn text` draws, by its help's rule: glyphs shaped and laid out with the
// font's line height, wrapped at width / size ems, a margin of ceil(size / 4) pixels, the first
// baseline margin + ascender below the top, in pixel units with y up.
struct TextScene {
	Atlas atlas;
	CompositeShape composite;
	uint32_t width = 0;
	uint32_t height = 0;
	std::size_t lines = 0;
};

TextScene layOut(const std::string& font, const std::string& utf8, double size, std::optional<uint32_t> width, const Color& color) {
	const cli::FontFace face(font);
	const harfbuzz::Shaper shaper(face.get());
	const FontMetrics metrics = freetype::readFontMetrics(face.get());
	const freetype::GlyphKeys keys(face.get());
	text::LayoutOptions options;

	options.lineHeight = metrics.lineHeightRatio();
	if(width) options.maximumWidth = *width / size;

	const text::Layout layout = text::layout(utf8, shaper, options);
	std::vector<freetype::IndexedGlyph> glyphs, uncolored;
	double advance = 0;
	TextScene scene;
	FT_Color* palette = nullptr;

	for(const text::Line& line : layout.lines) {
		for(const text::PlacedGlyph& g : line.glyphs) glyphs.push_back({g.glyphIndex, keys.glyphKey(g.glyphIndex)});

		advance = std::max(advance, line.advance);
	}

	if(FT_Palette_Select(face.get(), 0, &palette) != 0) palette = nullptr;

	freetype::loadColorGlyphIndices(face.get(), glyphs, palette, scene.atlas, &uncolored);
	freetype::loadGlyphIndices(face.get(), uncolored, scene.atlas);
	scene.atlas.build();

	const double margin = std::ceil(size / 4);
	const double boxHeight = double(metrics.ascenderRatio + metrics.descenderRatio) + double(layout.lines.size() - 1) * options.lineHeight;

	scene.lines = layout.lines.size();
	scene.width = uint32_t(std::ceil((width ? double(*width) : advance * size) + 2 * margin));
	scene.height = uint32_t(std::ceil(boxHeight * size + 2 * margin));

	const double baseline = scene.height - margin - double(metrics.ascenderRatio) * size;

	for(const text::Line& line : layout.lines) {
		for(const text::PlacedGlyph& g : line.glyphs) {
			const Key key = keys.glyphKey(g.glyphIndex);
			const double x = margin + (g.x + g.xOffset) * size;
			const double y = baseline + (g.y + g.yOffset) * size;

			if(const CompositeShape* colored = scene.atlas.getComposite(key)) {
				for(Layer layer : colored->layers) {
					layer.transform = {cv(x + layer.transform.x * size), cv(y + layer.transform.y * size), 0};
					layer.scale = cv(layer.scale * size);
					scene.composite.layers.push_back(layer);
				}
			} else scene.composite.layers.push_back({key, color, {cv(x), cv(y), 0}, cv(size)});
		}
	}

	return scene;
}

// The scene as the CPU renderer draws it over the whole image, over `background`.
PngPixels cpuImage(const TextScene& scene, const Color& background) {
	const render::ColorGrid grid = render::renderComposite(scene.atlas, scene.composite, GridFrame{0, double(scene.height), 1, scene.width, scene.height});

	return pixelsOf(cli::colorSurface(grid, background).get());
}

// Every pixel equal, else the first that is not.
void expectSamePixels(const PngPixels& actual, const PngPixels& expected) {
	ASSERT_EQ(actual.width, expected.width);
	ASSERT_EQ(actual.height, expected.height);

	for(uint32_t row = 0; row < actual.height; row++) {
		for(uint32_t col = 0; col < actual.width; col++)
			ASSERT_EQ(actual.at(row, col), expected.at(row, col)) << "pixel row " << row << " col " << col;
	}
}

} // namespace

TEST(CliText, ParagraphIsTheCpuRenderersImageOfItsLayout) {
	// Wrapped at 150 px, a ligature, an umlaut, a new line and an Arabic (right-to-left, joined) word.
	const std::string text = "Hi fi, w\xC3\xB6rld of text\n\xD9\x85\xD8\xB1\xD8\xAD\xD8\xA8\xD8\xA7 ok";
	const std::string out = testing::TempDir() + "cli_text_paragraph.png";
	const RunResult run = runCli("text '" + FONT + "' '" + text + "' '" + out + "' --size 32 --width 150 --color 204080 --background f0e0d0");
	const TextScene scene = layOut(FONT, text, 32, 150, Color{cv(0x20 / 255.0), cv(0x40 / 255.0), cv(0x80 / 255.0), 1});

	ASSERT_EQ(run.exitCode, 0) << run.output;
	ASSERT_GE(scene.lines, 3u);
	EXPECT_TRUE(contains(run.output, std::to_string(scene.width) + " x " + std::to_string(scene.height) + " px, 32 px/em, " +
		std::to_string(scene.lines) + " lines, " + std::to_string(scene.composite.size()) + " glyphs")) << run.output;
	expectSamePixels(readPixels(out), cpuImage(scene, Color{cv(0xf0 / 255.0), cv(0xe0 / 255.0), cv(0xd0 / 255.0), 1}));
}

TEST(CliText, CoverageIsTheExactCoverageOfTheLayout) {
	const std::string text = "Wave, fi\nAVAV";
	const std::string out = testing::TempDir() + "cli_text_exact.png";
	const RunResult run = runCli("text '" + FONT + "' '" + text + "' '" + out + "' --size 24 --background 00000000");
	const TextScene scene = layOut(FONT, text, 24, std::nullopt, Color{0, 0, 0, 1});

	ASSERT_EQ(run.exitCode, 0) << run.output;

	// The glyphs' em-space curves placed where the layout puts them.
	Curves placed;

	for(const Layer& layer : scene.composite.layers) {
		for(Curve c : scene.atlas.getShape(layer.key)->curves) {
			const auto x = [&](slug_t v) { return cv(layer.transform.x + double(v) * layer.scale); };
			const auto y = [&](slug_t v) { return cv(layer.transform.y + double(v) * layer.scale); };

			placed.push_back({x(c.x1), y(c.y1), x(c.x2), y(c.y2), x(c.x3), y(c.y3)});
		}
	}

	const std::vector<double> exact = exact::coverage(placed, GridFrame{0, double(scene.height), 1, scene.width, scene.height});
	const PngPixels png = readPixels(out);
	double total = 0, worst = 0, ink = 0;

	ASSERT_EQ(png.width, scene.width);
	ASSERT_EQ(png.height, scene.height);

	for(std::size_t p = 0; p < exact.size(); p++) {
		const double alpha = PngPixels::channel(png.argb[p], 24) / 255.0;

		total += std::fabs(alpha - exact[p]);
		worst = std::max(worst, std::fabs(alpha - exact[p]));
		ink += exact[p];
	}

	EXPECT_GT(ink, 500.0); // the text is there
	EXPECT_LT(total / double(exact.size()), 0.005);
	EXPECT_LT(worst, 0.5) << "a streak";
}

TEST(CliText, ColorGlyphsDrawTheirLayersAndGradients) {
	// COLRv1: solid layers, a linear gradient, a radial one and a sweep.
	const std::string text = "\xEE\x84\x80\xEE\x84\x81\xEE\x84\x82\xEE\x84\x83";
	const std::string out = testing::TempDir() + "cli_text_colr.png";
	const RunResult run = runCli("text '" + COLRV1_FONT + "' '" + text + "' '" + out + "' --size 40");
	const TextScene scene = layOut(COLRV1_FONT, text, 40, std::nullopt, Color{0, 0, 0, 1});

	ASSERT_EQ(run.exitCode, 0) << run.output;
	ASSERT_GT(scene.composite.size(), 4u) << "no color layers";
	EXPECT_GE(std::count_if(scene.composite.layers.begin(), scene.composite.layers.end(), [](const Layer& l) { return l.gradientId != 0; }), 3);
	expectSamePixels(readPixels(out), cpuImage(scene, Color{1, 1, 1, 1}));
}

TEST(CliText, FeaturesReachHarfBuzz) {
	const std::string out = testing::TempDir() + "cli_text_features.png";

	EXPECT_TRUE(contains(runCli("text '" + FONT + "' fi '" + out + "'").output, "1 line, 1 glyph")); // the ligature
	EXPECT_TRUE(contains(runCli("text '" + FONT + "' fi '" + out + "' --features=-liga").output, "1 line, 2 glyphs"));

	// Kerning on by default: "AV" is narrower than with -kern.
	const RunResult kerned = runCli("text '" + FONT + "' AV '" + out + "' --size 100");
	const uint32_t kernedWidth = readPixels(out).width;
	const RunResult unkerned = runCli("text '" + FONT + "' AV '" + out + "' --size 100 --features liga,-kern");

	ASSERT_EQ(kerned.exitCode, 0) << kerned.output;
	ASSERT_EQ(unkerned.exitCode, 0) << unkerned.output;
	EXPECT_LT(kernedWidth, readPixels(out).width);

	const RunResult bad = runCli("text '" + FONT + "' fi '" + out + "' --features 'liga,k?rn'");

	EXPECT_EQ(bad.exitCode, 2) << bad.output;
	EXPECT_TRUE(contains(bad.output, "--features: harfbuzz::Shaper: 'k?rn' is no OpenType feature")) << bad.output;
}

TEST(CliText, SvgWritesEachGlyphsCurvesFilled) {
	const std::string svg = testing::TempDir() + "cli_text.svg";
	const RunResult run = runCli("text '" + FONT + "' 'Hi g' '" + svg + "' --svg --size 20 --color 336699 --background 00000000");
	const TextScene scene = layOut(FONT, "Hi g", 20, std::nullopt, Color{});

	ASSERT_EQ(run.exitCode, 0) << run.output;

	const std::string text = fileText(svg);
	std::size_t paths = 0, quadratics = 0, curves = 0;

	for(std::size_t at = text.find("<path fill=\"#336699\""); at != std::string::npos; at = text.find("<path fill=\"#336699\"", at + 1)) paths++;
	for(std::size_t at = text.find(" Q "); at != std::string::npos; at = text.find(" Q ", at + 1)) quadratics++;
	for(const Layer& layer : scene.composite.layers) curves += scene.atlas.getShape(layer.key)->curves.size();

	EXPECT_EQ(paths, 3u); // H, i, g: the space draws nothing
	EXPECT_EQ(quadratics, curves);
	EXPECT_TRUE(contains(text, "width=\"" + std::to_string(scene.width) + "\" height=\"" + std::to_string(scene.height) + "\"")) << text.substr(0, 200);
	EXPECT_FALSE(contains(text, "<rect")) << "a transparent background is no rectangle";
	// Contours are closed subpaths, so that they fill.
	EXPECT_TRUE(contains(text, " Z")) << text.substr(0, 400);
}

TEST(CliText, BadInputIsNamed) {
	const std::string out = testing::TempDir() + "cli_text_bad.png";

	const RunResult missing = runCli("text /nonexistent/font.ttf hi '" + out + "'");

	EXPECT_EQ(missing.exitCode, 1);
	EXPECT_TRUE(contains(missing.output, "slughorn text: error: cannot open font '/nonexistent/font.ttf'")) << missing.output;

	for(const auto& [arguments, message] : std::vector<std::pair<std::string, std::string>>{
			{"hi", "expected <font> <string> <out.png|out.svg>, got 2 argument(s)"},
			{"hi out.png --color red", "--color wants a color RRGGBB or RRGGBBAA, not 'red'"},
			{"hi out.png --background 12345", "--background wants a color RRGGBB or RRGGBBAA, not '12345'"},
			{"hi out.png --size 0", "--size wants pixels per em in (0, 4096], not '0'"},
			{"hi out.png --width 0", "--width wants an integer in [1, 16384], not '0'"},
			{"\"$(printf 'a\\377')\" out.png", "the string: "},
			{"hi out.png --progress --quiet", "--progress and --quiet exclude each other"}}) {
		const RunResult run = runCli("text '" + FONT + "' " + arguments);

		EXPECT_EQ(run.exitCode, 2) << arguments << ": " << run.output;
		EXPECT_TRUE(contains(run.output, message)) << arguments << ": " << run.output;
	}

	const RunResult unwritable = runCli("text '" + FONT + "' hi /nonexistent/dir/out.png");

	EXPECT_EQ(unwritable.exitCode, 1);
	EXPECT_TRUE(contains(unwritable.output, "cannot write PNG '/nonexistent/dir/out.png'")) << unwritable.output;
}
