#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <algorithm>
#include <iterator>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "key_argument.hpp"
#include "slughorn/key.hpp"
#include "png_writer.hpp"
#include "run_cli.hpp"
#include "usage_error.hpp"

using slughorn::cli::parseKeyArgument;
using slughorn::cli::UsageError;

namespace {

// The exit codes the CLI promises.
constexpr int EXIT_FAILURE_CODE = 1;
constexpr int EXIT_USAGE_CODE = 2;

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

bool contains(const std::string& text, const std::string& fragment) {
	return text.find(fragment) != std::string::npos;
}

} // namespace

TEST(Cli, KeyArgumentsFollowTheLibraryRuleAndAreUsageErrors) {
	EXPECT_EQ(parseKeyArgument("g"), slughorn::Key('g'));
	EXPECT_EQ(parseKeyArgument("U+0041"), slughorn::Key(0x41u));
	EXPECT_EQ(parseKeyArgument("badge"), slughorn::Key("badge"));

	try {
		parseKeyArgument("U+D800");
		ADD_FAILURE() << "no UsageError";
	} catch(const UsageError& error) {
		EXPECT_TRUE(contains(error.what(), "'U+D800'")) << error.what();
	}
}

TEST(Cli, CoverageToInkRoundsAndClamps) {
	using slughorn::cli::coverageToInk;

	EXPECT_EQ(coverageToInk(0.0f), 0);
	EXPECT_EQ(coverageToInk(1.0f), 255);
	EXPECT_EQ(coverageToInk(0.5f), 128);
	EXPECT_EQ(coverageToInk(0.499f), 127);
	EXPECT_EQ(coverageToInk(-0.2f), 0);
	EXPECT_EQ(coverageToInk(1.7f), 255);
	EXPECT_EQ(coverageToInk(std::nanf("")), 0);
}

TEST(Cli, PngWriterNamesThePathOnFailure) {
	slughorn::render::Grid grid;
	grid.width = 2;
	grid.height = 2;
	grid.pixels = {0.0f, 0.5f, 1.0f, 0.25f};

	try {
		slughorn::cli::writeCoveragePng(grid, "/nonexistent/slughorn/out.png");
		ADD_FAILURE() << "no exception";
	} catch(const std::runtime_error& error) {
		EXPECT_TRUE(contains(error.what(), "'/nonexistent/slughorn/out.png'")) << error.what();
	}
}

TEST(Cli, RenderWritesAPng) {
	const std::string out = testing::TempDir() + "slughorn_cli_g.png";
	const RunResult run = runCli("render '" + FONT + "' g '" + out + "' --size 64");

	ASSERT_EQ(run.exitCode, 0) << run.output;
	EXPECT_TRUE(contains(run.output, "64x64 px")) << run.output;
	EXPECT_TRUE(contains(run.output, "curves/pixel (banded)")) << run.output;

	std::ifstream png(out, std::ios::binary);
	char signature[8] = {};

	png.read(signature, sizeof(signature));
	EXPECT_EQ(std::string(signature, sizeof(signature)), std::string("\x89PNG\r\n\x1a\n", 8));

	const RunResult reference = runCli("render '" + FONT + "' U+0067 '" + out + "' --size=32 --margin 0 --reference");

	EXPECT_EQ(reference.exitCode, 0) << reference.output;
	EXPECT_TRUE(contains(reference.output, "(reference)")) << reference.output;
}

TEST(Cli, UsageErrorsExitWithTwo) {
	for(const char* arguments : {"", "frobnicate", "render", "render font.ttf", "render font.ttf U+D800 out.png",
			"render font.ttf g out.png --size", "render font.ttf g out.png --size 0", "render font.ttf g out.png --margin 0.5",
			"render font.ttf g out.png --bogus", "render font.ttf g --em-box 0 0 1", "render font.ttf g --em-box 1 0 0 1",
			"info", "info a.slug g extra", "list a.slug --shapes --composites", "svg a.slug", "font f.ttf out.png",
			"font f.ttf out.slug --ascii --all", "font f.ttf out.slug --range U+0050-U+0040", "font f.ttf out.slug --max-rows 0",
			"font f.ttf --append a.slug b.slug c.slug", "font f.ttf --append a.slug --append b.slug", "font f.ttf --append a.slug out.png",
			"convert a.slug", "convert a.slug b.txt", "help bogus", "help render info", "text f.ttf hi", "sheet a.slug",
			"font f.ttf out.slug --progress --quiet"}) {
		EXPECT_EQ(runCli(arguments).exitCode, EXIT_USAGE_CODE) << "slughorn " << arguments;
	}

	EXPECT_EQ(runCli("--help").exitCode, 0);
	for(const char* command : {"render", "info", "list", "svg", "font", "convert", "text", "sheet"}) {
		for(const std::string& asked : {std::string(command) + " --help", std::string(command) + " a.slug -h", "help " + std::string(command)}) {
			const RunResult help = runCli(asked);

			EXPECT_EQ(help.exitCode, 0) << asked;
			EXPECT_TRUE(contains(help.output, std::string("usage: slughorn ") + command)) << asked << ": " << help.output;
		}
	}
}

TEST(Cli, VersionAndHelpTopics) {
	const RunResult version = runCli("--version");

	EXPECT_EQ(version.exitCode, 0);
	EXPECT_TRUE(std::regex_match(version.output, std::regex("slughorn [0-9]+\\.[0-9]+\\.[0-9]+\n"))) << version.output;

	const RunResult unknown = runCli("help bogus");

	EXPECT_EQ(unknown.exitCode, EXIT_USAGE_CODE);
	EXPECT_TRUE(contains(unknown.output, "slughorn: no command 'bogus' to help with")) << unknown.output;
	EXPECT_TRUE(contains(unknown.output, "commands:")) << unknown.output;

	const RunResult usage = runCli("help");

	EXPECT_EQ(usage.exitCode, 0);
	EXPECT_TRUE(contains(usage.output, "slughorn --version")) << usage.output;
}

TEST(Cli, HelpIsAnOptionOnlyWhereAnOptionStands) {
	const std::string atlas = testing::TempDir() + "cli_help_text.slugb";

	// The value of --text: the glyphs of "--help" are loaded, no help is printed.
	const RunResult font = runCli("font '" + FONT + "' '" + atlas + "' --text --help");

	ASSERT_EQ(font.exitCode, 0) << font.output;
	EXPECT_FALSE(contains(font.output, "usage:")) << font.output;
	EXPECT_EQ(runCli("list '" + atlas + "' --shapes").output, "U+002D\nU+0068\nU+0065\nU+006C\nU+0070\n");

	// As an option it asks for help, wherever it stands, and nothing runs.
	const std::string png = testing::TempDir() + "cli_help_render.png";
	const RunResult render = runCli("render '" + FONT + "' g '" + png + "' --size 16 --help");

	EXPECT_EQ(render.exitCode, 0);
	EXPECT_TRUE(contains(render.output, "usage: slughorn render")) << render.output;
	EXPECT_FALSE(std::ifstream(png).good()) << "render ran";
}

TEST(Cli, ProgressCoversLoadingBuildingAndWritingAndQuietHidesIt) {
	const std::string atlas = testing::TempDir() + "cli_progress.slugb";
	const RunResult loud = runCli("font '" + FONT + "' '" + atlas + "' --chars abc --text fi --progress");

	ASSERT_EQ(loud.exitCode, 0) << loud.output;
	EXPECT_TRUE(contains(loud.output, "3/3 glyphs\n")) << loud.output;
	EXPECT_TRUE(contains(loud.output, "loading the glyphs of the text\nbuilding the atlas of 4 glyphs\nwriting " + atlas + "\n")) << loud.output;

	// stderr is a pipe here: without --progress nothing but the result, as with --quiet.
	const std::string result = atlas + ": 4 glyphs, ";

	for(const char* option : {"", " --quiet"}) {
		const RunResult quiet = runCli("font '" + FONT + "' '" + atlas + "' --chars abc --text fi" + option);

		ASSERT_EQ(quiet.exitCode, 0) << quiet.output;
		EXPECT_EQ(quiet.output.rfind(result, 0), 0u) << option << ": " << quiet.output;
		EXPECT_EQ(std::count(quiet.output.begin(), quiet.output.end(), '\n'), 1) << option << ": " << quiet.output;
	}

	const std::string png = testing::TempDir() + "cli_progress.png";
	const RunResult text = runCli("text '" + FONT + "' hi '" + png + "' --progress");

	EXPECT_TRUE(contains(text.output, "building the atlas of 2 shapes\nrendering ")) << text.output;
	EXPECT_TRUE(contains(text.output, "writing " + png + "\n")) << text.output;

	const RunResult sheet = runCli("sheet '" + atlas + "' '" + png + "' --progress");

	EXPECT_TRUE(contains(sheet.output, "4/4 shapes\nwriting " + png + "\n")) << sheet.output;
	EXPECT_FALSE(contains(runCli("sheet '" + atlas + "' '" + png + "' --quiet").output, "shapes\nwriting")) << "--quiet";
}

TEST(Cli, FailuresExitWithOneAndSayWhy) {
	const std::string out = testing::TempDir() + "slughorn_cli_fail.png";

	const RunResult atlas = runCli("render /nonexistent/ui.slugb A '" + out + "'");

	EXPECT_EQ(atlas.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(atlas.output, "'/nonexistent/ui.slugb': cannot be opened")) << atlas.output;

	const RunResult missingFont = runCli("render /nonexistent/font.ttf A '" + out + "'");

	EXPECT_EQ(missingFont.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(missingFont.output, "'/nonexistent/font.ttf'")) << missingFont.output;

	const RunResult missingGlyph = runCli("render '" + FONT + "' U+10FFFD '" + out + "'");

	EXPECT_EQ(missingGlyph.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(missingGlyph.output, FONT)) << missingGlyph.output;
	EXPECT_TRUE(contains(missingGlyph.output, "U+10FFFD")) << missingGlyph.output;
}

namespace {

std::string fileText(const std::string& path) {
	std::ifstream file(path, std::ios::binary);

	return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

} // namespace

TEST(Cli, FontInfoListConvertAndRenderAnAtlas) {
	const std::string dir = testing::TempDir();
	const std::string atlas = dir + "cli_label.slugb";
	const RunResult font = runCli("font '" + FONT + "' '" + atlas + "' --chars 'Hi g!' --progress");

	ASSERT_EQ(font.exitCode, 0) << font.output;
	EXPECT_TRUE(contains(font.output, "5 glyphs")) << font.output;
	EXPECT_TRUE(contains(font.output, "5/5 glyphs")) << font.output; // the progress bar

	const RunResult info = runCli("info '" + atlas + "'");

	EXPECT_EQ(info.exitCode, 0) << info.output;
	EXPECT_TRUE(contains(info.output, "shapes: 5 (1 empty)")) << info.output;
	EXPECT_TRUE(contains(info.output, "curve: 512 x 1 RGBA32F")) << info.output;

	const RunResult detail = runCli("info '" + atlas + "' U+0067");

	EXPECT_TRUE(contains(detail.output, "shape U+0067")) << detail.output;
	EXPECT_TRUE(contains(detail.output, "curves 29")) << detail.output;

	const RunResult list = runCli("list '" + atlas + "' --shapes");

	EXPECT_EQ(list.output, "U+0048\nU+0069\nU+0020\nU+0067\nU+0021\n");

	const std::string json = dir + "cli_label.slug";

	EXPECT_EQ(runCli("convert '" + atlas + "' '" + json + "'").exitCode, 0);
	EXPECT_EQ(fileText(json).front(), '{');

	// The atlas renders exactly what the font renders.
	const std::string fromAtlas = dir + "cli_atlas.f32";
	const std::string fromFont = dir + "cli_font.f32";

	ASSERT_EQ(runCli("render '" + json + "' g --raw '" + fromAtlas + "' --size 16").exitCode, 0);
	ASSERT_EQ(runCli("render '" + FONT + "' g --raw '" + fromFont + "' --size 16").exitCode, 0);
	EXPECT_EQ(fileText(fromAtlas).size(), 16u * 16u * 4u);
	EXPECT_EQ(fileText(fromAtlas), fileText(fromFont));

	const RunResult missing = runCli("info '" + atlas + "' Q");

	EXPECT_EQ(missing.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(missing.output, "has no shape or composite U+0051")) << missing.output;
}

TEST(Cli, RawEmBoxPlacesPixelCenters) {
	const std::string raw = testing::TempDir() + "cli_box.f32";
	// 40 x 40 pixels over x in [0, 0.4], y in [0, 0.8]: column j is centered at x = (j + 0.5) / 100,
	// row i at y = 0.8 - (i + 0.5) / 50. DejaVu's 'H' has its left stem at x in [0.098, 0.197], up to
	// y = 0.729, and its bar near y = 0.4.
	const RunResult run = runCli("render '" + FONT + "' H --raw '" + raw + "' --size 40 --em-box 0 0 0.4 0.8");

	ASSERT_EQ(run.exitCode, 0) << run.output;

	const std::string bytes = fileText(raw);

	ASSERT_EQ(bytes.size(), 40u * 40u * 4u);

	std::vector<float> pixels(40 * 40);

	std::memcpy(pixels.data(), bytes.data(), bytes.size());

	const auto at = [&](std::size_t row, std::size_t col) { return pixels[row * 40 + col]; };

	EXPECT_GT(at(5, 14), 0.99f);  // (0.145, 0.69): in the stem
	EXPECT_GT(at(35, 14), 0.99f); // (0.145, 0.09): in the stem
	EXPECT_LT(at(5, 4), 0.01f);   // (0.045, 0.69): left of it
	EXPECT_LT(at(1, 14), 0.01f);  // (0.145, 0.77): above it
	EXPECT_LT(at(5, 34), 0.01f);  // (0.345, 0.69): between the stems, above the bar
}

TEST(Cli, SvgShowsDecodedCurvesAndBands) {
	const std::string svg = testing::TempDir() + "cli_at.svg";
	const RunResult run = runCli(std::string("svg '") + SLUGHORN_DATA_DIR "/slughorn1/dejavu-ascii.slugb' @ '" + svg + "'");

	ASSERT_EQ(run.exitCode, 0) << run.output;

	const std::string text = fileText(svg);
	std::size_t paths = 0;

	for(std::size_t at = text.find("<path"); at != std::string::npos; at = text.find("<path", at + 1)) paths++;

	EXPECT_TRUE(contains(run.output, std::to_string(paths) + " curves")) << run.output;
	EXPECT_GT(paths, 40u);
	EXPECT_TRUE(contains(text, "stroke=\"red\"")) << "no band boundaries";
}

namespace {

// "fi" (one ligature glyph, U+FB01), a space and U+066E three times (DejaVu's initial, medial
// and final forms, which no codepoint maps to), laid out left to right with the Arabic reversed.
const std::string LIGATURE_AND_ARABIC = "fi \xD9\xAE\xD9\xAE\xD9\xAE";

std::vector<std::string> lines(const std::string& text) {
	std::vector<std::string> result;

	for(std::size_t begin = 0, end; begin < text.size(); begin = end + 1) {
		end = text.find('\n', begin);
		if(end == std::string::npos) end = text.size();
		result.push_back(text.substr(begin, end - begin));
	}

	return result;
}

std::vector<std::string> shapeKeys(const std::string& atlas) {
	const RunResult list = runCli("list '" + atlas + "' --shapes");

	EXPECT_EQ(list.exitCode, 0) << list.output;

	return lines(list.output);
}

} // namespace

TEST(Cli, FontTextLoadsExactlyTheShapedGlyphs) {
	const std::string atlas = testing::TempDir() + "cli_text.slugb";

	ASSERT_EQ(runCli("font '" + FONT + "' '" + atlas + "' --text '" + LIGATURE_AND_ARABIC + "'").exitCode, 0);

	const std::vector<std::string> keys = shapeKeys(atlas);

	// No 'f', no 'i', no ASCII default: the ligature, the space and three codepoint-less forms.
	ASSERT_EQ(keys.size(), 5u) << ::testing::PrintToString(keys);
	EXPECT_EQ(keys[0], "U+FB01");
	EXPECT_EQ(keys[1], "U+0020");

	for(std::size_t k = 2; k < 5; k++) EXPECT_EQ(keys[k].rfind("gid:0:", 0), 0u) << keys[k];

	EXPECT_NE(keys[2], keys[3]);
	EXPECT_NE(keys[3], keys[4]);

	// Several --text options add up, after the codepoint selection; repeats are loaded once.
	const std::string combined = testing::TempDir() + "cli_text_combined.slugb";

	ASSERT_EQ(runCli("font '" + FONT + "' '" + combined + "' --chars f --text fi --text '" + LIGATURE_AND_ARABIC + "'").exitCode, 0);

	std::vector<std::string> expected = {"U+0066"};

	expected.insert(expected.end(), keys.begin(), keys.end());
	EXPECT_EQ(shapeKeys(combined), expected);

	const RunResult invalid = runCli("font '" + FONT + "' '" + combined + "' --text \"$(printf '\\377')\"");

	EXPECT_EQ(invalid.exitCode, EXIT_USAGE_CODE) << invalid.output;
	EXPECT_TRUE(contains(invalid.output, "--text: ")) << invalid.output;
}

TEST(Cli, FontAppendEqualsBuildingTheUnionInOneGo) {
	const std::string dir = testing::TempDir();

	// .slugb written back in place; codepoints appended.
	const std::string grown = dir + "cli_append_grown.slugb";
	const std::string whole = dir + "cli_append_whole.slugb";

	ASSERT_EQ(runCli("font '" + FONT + "' '" + grown + "' --chars Hi").exitCode, 0);

	const RunResult append = runCli("font '" + FONT + "' --append '" + grown + "' --chars 'Hi g!'");

	ASSERT_EQ(append.exitCode, 0) << append.output;
	EXPECT_TRUE(contains(append.output, grown + ": 5 glyphs (3 added)")) << append.output;
	ASSERT_EQ(runCli("font '" + FONT + "' '" + whole + "' --chars 'Hi g!'").exitCode, 0);
	EXPECT_EQ(fileText(grown), fileText(whole));

	// .slug to a new output; shaped text appended; the appended file is left as it was.
	const std::string base = dir + "cli_append_base.slug";
	const std::string out = dir + "cli_append_out.slug";
	const std::string wholeJson = dir + "cli_append_whole.slug";

	ASSERT_EQ(runCli("font '" + FONT + "' '" + base + "' --chars Hi").exitCode, 0);

	const std::string baseBytes = fileText(base);

	ASSERT_EQ(runCli("font '" + FONT + "' --append '" + base + "' '" + out + "' --text '" + LIGATURE_AND_ARABIC + "'").exitCode, 0);
	ASSERT_EQ(runCli("font '" + FONT + "' '" + wholeJson + "' --chars Hi --text '" + LIGATURE_AND_ARABIC + "'").exitCode, 0);
	EXPECT_EQ(fileText(out), fileText(wholeJson));
	EXPECT_EQ(fileText(base), baseBytes);

	// Glyphs already there are skipped: nothing changes, byte for byte, in either format.
	for(const std::string& atlas : {grown, out}) {
		const std::string before = fileText(atlas);
		const RunResult again = runCli("font '" + FONT + "' --append '" + atlas + "' --chars H --text Hi");

		ASSERT_EQ(again.exitCode, 0) << again.output;
		EXPECT_TRUE(contains(again.output, "(0 added)")) << again.output;
		EXPECT_EQ(fileText(atlas), before) << atlas;
	}
}

TEST(Cli, FontAppendNamesTheFileItCannotAppendTo) {
	const std::string dir = testing::TempDir();

	const RunResult missing = runCli("font '" + FONT + "' --append /nonexistent/labels.slugb");

	EXPECT_EQ(missing.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(missing.output, "'/nonexistent/labels.slugb': cannot be opened")) << missing.output;

	const std::string junk = dir + "cli_append_junk.slug";

	std::ofstream(junk) << "glyphs, please";

	const RunResult notAtlas = runCli("font '" + FONT + "' --append '" + junk + "'");

	EXPECT_EQ(notAtlas.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(notAtlas.output, "'" + junk + "': starts with neither '{' (.slug) nor 'S' (.slugb)")) << notAtlas.output;

	const RunResult fontAsAtlas = runCli("font '" + FONT + "' --append '" + FONT + "'");

	EXPECT_EQ(fontAsAtlas.exitCode, EXIT_USAGE_CODE);
	EXPECT_TRUE(contains(fontAsAtlas.output, "the output '" + FONT + "' must end in .slug or .slugb")) << fontAsAtlas.output;

	// One row of 512 texels holds "Hi" but not all of ASCII: the file is named and left as it was.
	const std::string full = dir + "cli_append_full.slugb";

	ASSERT_EQ(runCli("font '" + FONT + "' '" + full + "' --chars Hi").exitCode, 0);

	const std::string before = fileText(full);
	const RunResult overflow = runCli("font '" + FONT + "' --append '" + full + "' --ascii --max-rows 1");

	EXPECT_EQ(overflow.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(overflow.output, "cannot add the glyphs to '" + full + "': Atlas::build: shape '")) << overflow.output;
	EXPECT_TRUE(contains(overflow.output, "more than 1; use a wider atlas or a second one")) << overflow.output;
	EXPECT_EQ(fileText(full), before);
}
