// The demo gallery's contact sheet (`./build.sh gallery`): the demos' PNGs in one labelled grid,
// each scaled into its cell and named after its file (the CLI's `sheet` layout, through Cairo).
//
//   slughorn-gallery <out.png> <image.png>... [--cell PX] [--columns N]

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "contact_sheet.hpp"
#include "png_writer.hpp"
#include "usage_error.hpp"

namespace {

constexpr uint32_t DEFAULT_CELL = 256;
constexpr uint32_t MAX_CELL = 4096;
constexpr uint32_t MAX_COLUMNS = 64;
constexpr uint32_t LABEL_HEIGHT = 18;

} // namespace

int main(int argc, char** argv) {
	using namespace slughorn::cli;

	const std::vector<std::string> args(argv + 1, argv + argc);

	try {
		uint32_t cell = DEFAULT_CELL;
		std::optional<uint32_t> columns;
		std::vector<std::string> paths;

		for(std::size_t i = 0; i < args.size(); i++) {
			if(const auto value = optionValue(args, i, "--cell")) cell = parseInteger(*value, "--cell", 16, MAX_CELL);
			else if(const auto count = optionValue(args, i, "--columns")) columns = parseInteger(*count, "--columns", 1, MAX_COLUMNS);
			else if(isOption(args[i])) throw UsageError("unknown option '" + args[i] + "'");
			else paths.push_back(args[i]);
		}

		if(paths.size() < 2) throw UsageError("expected <out.png> and at least one image");

		std::vector<SheetCell> cells;

		for(std::size_t i = 1; i < paths.size(); i++) cells.push_back({std::filesystem::path(paths[i]).stem().string(), readPng(paths[i])});

		SheetLayout layout;

		layout.cellWidth = layout.cellHeight = cell;
		layout.labelHeight = LABEL_HEIGHT;
		layout.columns = columns ? *columns : static_cast<uint32_t>(std::ceil(std::sqrt(double(cells.size()))));

		writePng(composeSheet(cells, layout).get(), paths[0]);
		std::printf("%s: %zu images, %u columns\n", paths[0].c_str(), cells.size(), layout.columns);
	} catch(const UsageError& error) {
		std::fprintf(stderr, "slughorn-gallery: %s\nusage: slughorn-gallery <out.png> <image.png>... [--cell PX] [--columns N]\n", error.what());
		return 2;
	} catch(const std::exception& error) {
		std::fprintf(stderr, "slughorn-gallery: %s\n", error.what());
		return 1;
	}

	return 0;
}
