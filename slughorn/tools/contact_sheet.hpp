#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "png_writer.hpp"

namespace slughorn::cli {

// A labelled grid of images on white (the atlas sheet, the demo gallery): cells of cellWidth x
// cellHeight pixels, `columns` to a row, `gap` pixels apart and around, each with a label strip
// of labelHeight pixels under it.
struct SheetLayout {
	uint32_t columns = 1;
	uint32_t cellWidth = 64;
	uint32_t cellHeight = 64;
	uint32_t labelHeight = 14;
	uint32_t gap = 4;

	// The top left pixel of cell `index`'s image.
	uint32_t cellX(std::size_t index) const;
	uint32_t cellY(std::size_t index) const;

	// The page for `cells` cells.
	uint32_t pageWidth() const;
	uint32_t pageHeight(std::size_t cells) const;
};

struct SheetCell {
	std::string label;
	Surface image;
};

// The page: each image scaled to fit its cell (aspect kept, never enlarged), centered in it (an
// image of the cell's size lands pixel for pixel), its label centered under it in DejaVu Sans
// (cut to the cell's width). Throws std::runtime_error when there are no cells or Cairo fails.
Surface composeSheet(const std::vector<SheetCell>& cells, const SheetLayout& layout);

} // namespace slughorn::cli
