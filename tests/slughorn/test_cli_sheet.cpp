// `slughorn sheet`: one labelled cell per shape, in atlas order, each cell the CPU renderer's
// image of its shape at the sheet's common scale; its errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli_png.hpp"
#include "contact_sheet.hpp"
#include "run_cli.hpp"
#include "slughorn/render.hpp"
#include "slughorn/serial.hpp"

using namespace slughorn;

namespace {

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

bool contains(const std::string& text, const std::string& fragment) {
	return text.find(fragment) != std::string::npos;
}

// Gray 255 - ink of a dark-on-white pixel.
int gray(uint32_t pixel) {
	return PngPixels::channel(pixel, 8);
}

} // namespace

TEST(CliSheet, EveryShapeHasACellOfItsOwnPixels) {
	const std::string dir = testing::TempDir();
	const std::string atlasPath = dir + "cli_sheet.slugb";
	const std::string out = dir + "cli_sheet.png";

	ASSERT_EQ(runCli("font '" + FONT + "' '" + atlasPath + "' --chars 'Hg .W@'").exitCode, 0);

	const RunResult run = runCli("sheet '" + atlasPath + "' '" + out + "' --cell 48 --columns 4");

	ASSERT_EQ(run.exitCode, 0) << run.output;
	EXPECT_TRUE(contains(run.output, "6 shapes, 4 columns of 48 px cells")) << run.output;

	cli::SheetLayout layout;

	layout.columns = 4;
	layout.cellWidth = layout.cellHeight = 48;

	const PngPixels page = readPixels(out);

	ASSERT_EQ(page.width, layout.pageWidth());
	ASSERT_EQ(page.height, layout.pageHeight(6)); // two rows

	// One scale for all: the largest em box spans 90% of a cell; each box centered in its cell.
	const Atlas atlas = serial::read(atlasPath);
	double largest = 0;

	for(const Shape& shape : atlas.shapes()) largest = std::max({largest, double(shape.width), double(shape.height)});

	const double ppem = 0.9 * 48 / largest;

	for(std::size_t k = 0; k < atlas.shapes().size(); k++) {
		const Shape& shape = atlas.shapes()[k];
		const uint32_t x0 = layout.cellX(k), y0 = layout.cellY(k);
		int ink = 0;

		if(!shape.empty()) {
			const double cx = double(shape.bearingX) + 0.5 * double(shape.width);
			const double cy = double(shape.bearingY) - 0.5 * double(shape.height);
			const render::Grid expected =
				render::decode(atlas, shape.key).renderFrame(GridFrame{cx - 24 / ppem, cy + 24 / ppem, ppem, 48, 48});

			for(uint32_t row = 0; row < 48; row++) {
				for(uint32_t col = 0; col < 48; col++) {
					const int want = 255 - cli::coverageToInk(expected.at(row, col));

					ASSERT_NEAR(gray(page.at(y0 + row, x0 + col)), want, 2) << shape.key.str() << " row " << row << " col " << col;
				}
			}
		}

		for(uint32_t row = 0; row < 48; row++) {
			for(uint32_t col = 0; col < 48; col++) ink += 255 - gray(page.at(y0 + row, x0 + col));
		}

		EXPECT_EQ(ink > 0, !shape.empty()) << shape.key.str();

		// The label strip under the cell has its key's text.
		int label = 0;

		for(uint32_t row = 0; row < layout.labelHeight; row++) {
			for(uint32_t col = 0; col < 48; col++) label += 255 - gray(page.at(y0 + 48 + row, x0 + col));
		}

		EXPECT_GT(label, 255 * 5) << "no label under " << shape.key.str();
	}

	// The two cells after the sixth are blank.
	for(std::size_t k = 6; k < 8; k++) {
		for(uint32_t row = 0; row < 48 + layout.labelHeight; row++) {
			for(uint32_t col = 0; col < 48; col++) ASSERT_EQ(gray(page.at(layout.cellY(k) + row, layout.cellX(k) + col)), 255);
		}
	}
}

TEST(CliSheet, BadInputIsNamed) {
	const std::string out = testing::TempDir() + "cli_sheet_bad.png";

	const RunResult font = runCli("sheet '" + FONT + "' '" + out + "'");

	EXPECT_EQ(font.exitCode, 1);
	EXPECT_TRUE(contains(font.output, "slughorn sheet: error: slughorn::serial: '" + FONT + "': starts with neither")) << font.output;

	for(const auto& [arguments, message] : std::vector<std::pair<std::string, std::string>>{
			{"a.slugb", "expected <atlas> <out.png>, got 1 argument(s)"},
			{"a.slugb out.png --cell 4", "--cell wants an integer in [8, 4096], not '4'"},
			{"a.slugb out.png --columns 0", "--columns wants an integer in [1, 1024], not '0'"},
			{"a.slugb out.png --bogus", "unknown option '--bogus'"}}) {
		const RunResult run = runCli("sheet " + arguments);

		EXPECT_EQ(run.exitCode, 2) << arguments << ": " << run.output;
		EXPECT_TRUE(contains(run.output, message)) << arguments << ": " << run.output;
	}
}
