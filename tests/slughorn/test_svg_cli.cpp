// `slughorn svg-import`: the built CLI imports SVG files into one atlas file, prints the
// importer's warnings, fails on malformed XML naming the file and line, and the result renders.

#ifdef SLUGHORN_CLI_PATH

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <slughorn/serial.hpp>

#include "run_cli.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratchDir() {
	const fs::path dir = fs::temp_directory_path() / ("slughorn_svg_cli_" + std::to_string(::getpid()));

	fs::create_directories(dir);

	return dir;
}

void writeFile(const fs::path& path, const std::string& text) {
	std::ofstream(path) << text;
}

} // namespace

TEST(SvgCli, ImportsFilesIntoOneAtlasThatRenders) {
	const fs::path dir = scratchDir();
	const std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 20 10\">\n<text>x</text>\n"
							"<rect id=\"r\" width=\"10\" height=\"10\" fill=\"red\"/></svg>\n";

	writeFile(dir / "wide.svg", svg);
	fs::create_directories(dir / "other");
	writeFile(dir / "other" / "wide.svg", svg);

	const std::string out = (dir / "icons.slugb").string();
	const RunResult run = runCli("svg-import '" + (dir / "wide.svg").string() + "' '" + (dir / "other" / "wide.svg").string() + "' '" + out + "'");

	ASSERT_EQ(run.exitCode, 0) << run.output;
	EXPECT_NE(run.output.find("composite 'wide' (20 x 10, em box 0 0 1 0.5), 1 layers, 1 element keys"), std::string::npos) << run.output;
	EXPECT_NE(run.output.find("composite 'wide_2'"), std::string::npos) << run.output;
	EXPECT_NE(run.output.find("warning: " + (dir / "wide.svg").string() + ":2: <text>: unsupported element; skipped"), std::string::npos)
		<< run.output;

	const slughorn::Atlas atlas = slughorn::serial::read(out);

	ASSERT_NE(atlas.getComposite("wide#r"), nullptr);
	EXPECT_EQ(atlas.getComposite("wide")->layers[0].color, (slughorn::Color{1, 0, 0, 1}));
	EXPECT_NE(atlas.getComposite("wide_2"), nullptr);

	const RunResult render = runCli("render '" + out + "' wide '" + (dir / "wide.png").string() + "' --em-box 0 0 1 0.5 --size 16");

	EXPECT_EQ(render.exitCode, 0) << render.output;
	EXPECT_TRUE(fs::exists(dir / "wide.png"));
	fs::remove_all(dir);
}

TEST(SvgCli, MalformedXmlFailsNamingTheFileAndLine) {
	const fs::path dir = scratchDir();

	writeFile(dir / "bad.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<g></svg>\n");

	const RunResult run = runCli("svg-import '" + (dir / "bad.svg").string() + "' '" + (dir / "x.slugb").string() + "'");

	EXPECT_EQ(run.exitCode, 1);
	EXPECT_NE(run.output.find((dir / "bad.svg").string() + ":2: malformed XML"), std::string::npos) << run.output;
	EXPECT_FALSE(fs::exists(dir / "x.slugb"));
	EXPECT_EQ(runCli("svg-import only.svg").exitCode, 2);
	EXPECT_EQ(runCli("svg-import a.svg out.png").exitCode, 2);
	fs::remove_all(dir);
}

#endif
