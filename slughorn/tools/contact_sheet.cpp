#include "contact_sheet.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace slughorn::cli {

namespace {

// Label text: its size as a fraction of the strip, and its gray.
constexpr double LABEL_FONT_FRACTION = 0.75;
constexpr double LABEL_GRAY = 0.2;

struct ContextRelease {
	void operator()(cairo_t* cairo) const { cairo_destroy(cairo); }
};

} // namespace

uint32_t SheetLayout::cellX(std::size_t index) const {
	return gap + static_cast<uint32_t>(index % columns) * (cellWidth + gap);
}

uint32_t SheetLayout::cellY(std::size_t index) const {
	return gap + static_cast<uint32_t>(index / columns) * (cellHeight + labelHeight + gap);
}

uint32_t SheetLayout::pageWidth() const {
	return gap + columns * (cellWidth + gap);
}

uint32_t SheetLayout::pageHeight(std::size_t cells) const {
	const auto rows = static_cast<uint32_t>((cells + columns - 1) / columns);

	return gap + rows * (cellHeight + labelHeight + gap);
}

Surface composeSheet(const std::vector<SheetCell>& cells, const SheetLayout& layout) {
	if(cells.empty()) throw std::runtime_error("a sheet needs at least one image");

	Surface page(cairo_image_surface_create(CAIRO_FORMAT_RGB24, int(layout.pageWidth()), int(layout.pageHeight(cells.size()))));
	const std::unique_ptr<cairo_t, ContextRelease> cairo(cairo_create(page.get()));
	cairo_t* cr = cairo.get();

	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, LABEL_FONT_FRACTION * layout.labelHeight);

	for(std::size_t i = 0; i < cells.size(); i++) {
		cairo_surface_t* image = cells[i].image.get();
		const double width = cairo_image_surface_get_width(image);
		const double height = cairo_image_surface_get_height(image);
		const double fit = std::min({1.0, layout.cellWidth / width, layout.cellHeight / height});
		const double x = layout.cellX(i) + std::round((layout.cellWidth - width * fit) / 2);
		const double y = layout.cellY(i) + std::round((layout.cellHeight - height * fit) / 2);

		cairo_save(cr);
		cairo_translate(cr, x, y);
		cairo_scale(cr, fit, fit);
		cairo_set_source_surface(cr, image, 0, 0);
		cairo_pattern_set_filter(cairo_get_source(cr), fit < 1 ? CAIRO_FILTER_BEST : CAIRO_FILTER_NEAREST);
		cairo_paint(cr);
		cairo_restore(cr);

		// The label, clipped to its strip.
		cairo_text_extents_t extents;

		cairo_text_extents(cr, cells[i].label.c_str(), &extents);
		cairo_save(cr);
		cairo_rectangle(cr, layout.cellX(i), layout.cellY(i) + layout.cellHeight, layout.cellWidth, layout.labelHeight);
		cairo_clip(cr);
		cairo_set_source_rgb(cr, LABEL_GRAY, LABEL_GRAY, LABEL_GRAY);
		cairo_move_to(cr, layout.cellX(i) + std::max(0.0, (layout.cellWidth - extents.x_advance) / 2),
			layout.cellY(i) + layout.cellHeight + LABEL_FONT_FRACTION * layout.labelHeight);
		cairo_show_text(cr, cells[i].label.c_str());
		cairo_restore(cr);
	}

	if(const cairo_status_t status = cairo_status(cr); status != CAIRO_STATUS_SUCCESS)
		throw std::runtime_error(std::string("cannot draw the sheet: ") + cairo_status_to_string(status));

	cairo_surface_flush(page.get());

	return page;
}

} // namespace slughorn::cli
