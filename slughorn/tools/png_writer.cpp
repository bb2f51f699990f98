#include "png_writer.hpp"

#include <cairo.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace slughorn::cli {

namespace {

// Full ink / white in 8 bits.
constexpr double INK_LEVELS = 255.0;
constexpr uint8_t WHITE = 255;

struct SurfaceRelease {
	void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};

using Surface = std::unique_ptr<cairo_surface_t, SurfaceRelease>;

[[noreturn]] void fail(const std::string& path, cairo_status_t status) {
	throw std::runtime_error("cannot write PNG '" + path + "': " + cairo_status_to_string(status));
}

} // namespace

uint8_t coverageToInk(slug_t coverage) {
	// fmax/fmin map NaN to 0 instead of propagating it.
	const double clamped = std::fmin(std::fmax(static_cast<double>(coverage), 0.0), 1.0);

	return static_cast<uint8_t>(std::lround(clamped * INK_LEVELS));
}

void writeCoveragePng(const render::Grid& grid, const std::string& path) {
	if(grid.width == 0 || grid.height == 0 || grid.pixels.size() != std::size_t(grid.width) * grid.height)
		throw std::runtime_error("cannot write PNG '" + path + "': the coverage grid is empty or malformed");

	const Surface surface(cairo_image_surface_create(
		CAIRO_FORMAT_A8, static_cast<int>(grid.width), static_cast<int>(grid.height)));

	if(const cairo_status_t status = cairo_surface_status(surface.get()); status != CAIRO_STATUS_SUCCESS) fail(path, status);

	cairo_surface_flush(surface.get());

	unsigned char* data = cairo_image_surface_get_data(surface.get());
	const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface.get()));

	for(uint32_t row = 0; row < grid.height; row++) {
		for(uint32_t col = 0; col < grid.width; col++)
			data[row * stride + col] = static_cast<unsigned char>(WHITE - coverageToInk(grid.at(row, col)));
	}

	cairo_surface_mark_dirty(surface.get());

	if(const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str()); status != CAIRO_STATUS_SUCCESS)
		fail(path, status);
}

void writeColorPng(const ColorImage& image, const std::string& path) {
	if(image.width == 0 || image.height == 0 || image.rgb.size() != std::size_t(image.width) * image.height * 3)
		throw std::runtime_error("cannot write PNG '" + path + "': the image is empty or malformed");

	const Surface surface(cairo_image_surface_create(
		CAIRO_FORMAT_RGB24, static_cast<int>(image.width), static_cast<int>(image.height)));

	if(const cairo_status_t status = cairo_surface_status(surface.get()); status != CAIRO_STATUS_SUCCESS) fail(path, status);

	cairo_surface_flush(surface.get());

	unsigned char* data = cairo_image_surface_get_data(surface.get());
	const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface.get()));

	for(uint32_t row = 0; row < image.height; row++) {
		for(uint32_t col = 0; col < image.width; col++) {
			const std::size_t at = (std::size_t(row) * image.width + col) * 3;
			uint32_t pixel = 0;

			// CAIRO_FORMAT_RGB24: native-endian 0x00RRGGBB words.
			for(std::size_t c = 0; c < 3; c++) pixel = pixel << 8 | coverageToInk(image.rgb[at + c]);

			std::memcpy(data + row * stride + col * 4, &pixel, sizeof(pixel));
		}
	}

	cairo_surface_mark_dirty(surface.get());

	if(const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str()); status != CAIRO_STATUS_SUCCESS)
		fail(path, status);
}

} // namespace slughorn::cli
