#include "sheet_command.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "arguments.hpp"
#include "contact_sheet.hpp"
#include "png_writer.hpp"
#include "slughorn/composite_render.hpp"
#include "slughorn/serial.hpp"
#include "usage_error.hpp"

namespace slughorn::cli {

namespace {

constexpr uint32_t DEFAULT_CELL = 64;
constexpr uint32_t MIN_CELL = 8;
constexpr uint32_t MAX_CELL = 4096;
constexpr uint32_t MAX_COLUMNS = 1024;
// The part of a cell the largest em box spans.
constexpr double FILL = 0.9;
constexpr Color INK{0, 0, 0, 1};
constexpr Color PAPER{1, 1, 1, 1};

} // namespace

int runSheet(const std::vector<std::string>& args) {
	uint32_t cell = DEFAULT_CELL;
	std::optional<uint32_t> columns;
	std::optional<bool> progressChoice;
	std::vector<std::string> positional;

	for(std::size_t i = 0; i < args.size(); i++) {
		if(const auto value = optionValue(args, i, "--cell")) cell = parseInteger(*value, "--cell", MIN_CELL, MAX_CELL);
		else if(const auto count = optionValue(args, i, "--columns")) columns = parseInteger(*count, "--columns", 1, MAX_COLUMNS);
		else if(progressOption(args[i], progressChoice)) continue;
		else if(isOption(args[i])) rejectOption(args[i]);
		else positional.push_back(args[i]);
	}

	expectPositional(positional, 2, 2, "<atlas> <out.png>");

	const Atlas atlas = serial::read(positional[0]);
	const std::vector<Shape>& shapes = atlas.shapes();

	if(shapes.empty()) throw std::runtime_error("'" + positional[0] + "' has no shapes to draw");

	double largest = 0;

	for(const Shape& shape : shapes) largest = std::max({largest, double(shape.width), double(shape.height)});

	const double pixelsPerEm = largest > 0 ? FILL * cell / largest : 1;
	const double middle = 0.5 * cell;
	SheetLayout layout;
	std::vector<SheetCell> cells;
	Progress progress(progressChoice);

	layout.columns = columns ? *columns : static_cast<uint32_t>(std::ceil(std::sqrt(double(shapes.size()))));
	layout.cellWidth = cell;
	layout.cellHeight = cell;

	for(const Shape& shape : shapes) {
		// The em box's center on the cell's center.
		const double centerX = double(shape.bearingX) + 0.5 * double(shape.width);
		const double centerY = double(shape.bearingY) - 0.5 * double(shape.height);
		CompositeShape one;

		one.layers.push_back({shape.key, INK, {cv(middle - centerX * pixelsPerEm), cv(middle - centerY * pixelsPerEm), 0}, cv(pixelsPerEm)});
		cells.push_back({shape.key.str(), colorSurface(render::renderComposite(atlas, one, GridFrame{0, double(cell), 1, cell, cell}), PAPER)});
		progress.count(cells.size(), shapes.size(), "shapes");
	}

	progress.stage("writing " + positional[1]);
	writePng(composeSheet(cells, layout).get(), positional[1]);

	std::cout << positional[1] << ": " << shapes.size() << " shapes, " << layout.columns << " columns of " << cell << " px cells, "
			  << std::fixed << std::setprecision(2) << pixelsPerEm << " px/em\n";

	return 0;
}

} // namespace slughorn::cli
