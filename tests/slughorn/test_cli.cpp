#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "key_argument.hpp"
#include "png_writer.hpp"
#include "usage_error.hpp"

using slughorn::cli::parseKeyArgument;
using slughorn::cli::UsageError;

namespace {

// The exit codes the CLI promises.
constexpr int EXIT_FAILURE_CODE = 1;
constexpr int EXIT_USAGE_CODE = 2;

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

struct RunResult {
	int exitCode = -1;
	std::string output; // stdout and stderr together
};

// Runs the built CLI with `arguments` (already shell-quoted where needed).
RunResult runCli(const std::string& arguments) {
	const std::string command = std::string("'") + SLUGHORN_CLI_PATH + "' " + arguments + " 2>&1";
	RunResult result;
	FILE* pipe = popen(command.c_str(), "r");

	if(!pipe) return result;

	char buffer[512];

	while(const std::size_t n = fread(buffer, 1, sizeof(buffer), pipe)) result.output.append(buffer, n);

	const int status = pclose(pipe);

	result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;

	return result;
}

bool contains(const std::string& text, const std::string& fragment) {
	return text.find(fragment) != std::string::npos;
}

} // namespace

TEST(Cli, KeyArgumentSingleCharacters) {
	EXPECT_EQ(parseKeyArgument("g"), uint32_t{'g'});
	// One digit is that digit, not codepoint 5.
	EXPECT_EQ(parseKeyArgument("5"), uint32_t{'5'});
	EXPECT_EQ(parseKeyArgument("\xC3\xA9"), 0xE9u);           // é
	EXPECT_EQ(parseKeyArgument("\xE2\x98\x83"), 0x2603u);     // snowman
	EXPECT_EQ(parseKeyArgument("\xF0\x9F\x98\x80"), 0x1F600u); // emoji, four bytes
}

TEST(Cli, KeyArgumentHexAndDecimal) {
	EXPECT_EQ(parseKeyArgument("U+0041"), 0x41u);
	EXPECT_EQ(parseKeyArgument("u+1f600"), 0x1F600u);
	EXPECT_EQ(parseKeyArgument("U+10FFFF"), 0x10FFFFu);
	EXPECT_EQ(parseKeyArgument("65"), 65u);
	EXPECT_EQ(parseKeyArgument("9731"), 0x2603u);
}

TEST(Cli, KeyArgumentRejectsMalformedInput) {
	for(const char* bad : {"", "ab", "U+", "U+12345678", "U+00G1", "0x41", "-5", "1.5", "\xC3", "\xC0\xAF",
			"\xED\xA0\x80", "\xF4\x90\x80\x80", "U+110000", "U+D800", "1114112", "99999999999"}) {
		EXPECT_THROW(parseKeyArgument(bad), UsageError) << "'" << bad << "'";
	}

	try {
		parseKeyArgument("ab");
	} catch(const UsageError& error) {
		EXPECT_TRUE(contains(error.what(), "'ab'")) << error.what();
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
	for(const char* arguments : {"", "frobnicate", "render", "render font.ttf g", "render font.ttf ab out.png",
			"render font.ttf g out.png --size", "render font.ttf g out.png --size 0", "render font.ttf g out.png --margin 0.5",
			"render font.ttf g out.png --bogus"}) {
		EXPECT_EQ(runCli(arguments).exitCode, EXIT_USAGE_CODE) << "slughorn " << arguments;
	}

	EXPECT_EQ(runCli("--help").exitCode, 0);
	EXPECT_EQ(runCli("render --help").exitCode, 0);
}

TEST(Cli, FailuresExitWithOneAndSayWhy) {
	const std::string out = testing::TempDir() + "slughorn_cli_fail.png";

	const RunResult atlas = runCli("render ui.slugb A '" + out + "'");

	EXPECT_EQ(atlas.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(atlas.output, "reading atlas files needs serialization (not built yet)")) << atlas.output;

	const RunResult missingFont = runCli("render /nonexistent/font.ttf A '" + out + "'");

	EXPECT_EQ(missingFont.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(missingFont.output, "'/nonexistent/font.ttf'")) << missingFont.output;

	const RunResult missingGlyph = runCli("render '" + FONT + "' U+10FFFD '" + out + "'");

	EXPECT_EQ(missingGlyph.exitCode, EXIT_FAILURE_CODE);
	EXPECT_TRUE(contains(missingGlyph.output, FONT)) << missingGlyph.output;
	EXPECT_TRUE(contains(missingGlyph.output, "U+10FFFD")) << missingGlyph.output;
}
