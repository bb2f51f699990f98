#include "png_writer.hpp"

#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>

namespace slughorn::cli {

namespace {

// Full ink / white in 8 bits.
constexpr double INK_LEVELS = 255.0;
constexpr uint8_t WHITE = 255;

[[noreturn]] void fail(const std::string& what, const std::string& path, cairo_status_t status) {
	throw std::runtime_error("cannot " + what + " PNG '" + path + "': " + cairo_status_to_string(status));
}

// A new image surface of `format`, checked.
Surface createSurface(cairo_format_t format, uint32_t width, uint32_t height) {
	Surface surface(cairo_image_surface_create(format, static_cast<int>(width), static_cast<int>(height)));

	if(const cairo_status_t status = cairo_surface_status(surface.get()); status != CAIRO_STATUS_SUCCESS)
		throw std::runtime_error(std::string("cannot make a ") + std::to_string(width) + " x " + std::to_string(height) + " image: " +
			cairo_status_to_string(status));

	cairo_surface_flush(surface.get());

	return surface;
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

	const Surface surface = createSurface(CAIRO_FORMAT_A8, grid.width, grid.height);
	unsigned char* data = cairo_image_surface_get_data(surface.get());
	const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface.get()));

	for(uint32_t row = 0; row < grid.height; row++) {
		for(uint32_t col = 0; col < grid.width; col++)
			data[row * stride + col] = static_cast<unsigned char>(WHITE - coverageToInk(grid.at(row, col)));
	}

	cairo_surface_mark_dirty(surface.get());
	writePng(surface.get(), path);
}

Surface colorSurface(const render::ColorGrid& image, const Color& background) {
	if(image.width == 0 || image.height == 0 || image.pixels.size() != std::size_t(image.width) * image.height)
		throw std::runtime_error("the image to write is empty or malformed");

	Surface surface = createSurface(CAIRO_FORMAT_ARGB32, image.width, image.height);
	unsigned char* data = cairo_image_surface_get_data(surface.get());
	const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface.get()));
	const slug_t under[4] = {background.a, background.r * background.a, background.g * background.a, background.b * background.a};

	for(uint32_t row = 0; row < image.height; row++) {
		for(uint32_t col = 0; col < image.width; col++) {
			const Color& c = image.at(row, col);
			const slug_t keep = 1 - c.a;
			const slug_t over[4] = {c.a + under[0] * keep, c.r + under[1] * keep, c.g + under[2] * keep, c.b + under[3] * keep};
			uint32_t pixel = 0;

			// CAIRO_FORMAT_ARGB32: native-endian premultiplied 0xAARRGGBB words.
			for(slug_t channel : over) pixel = pixel << 8 | coverageToInk(channel);

			std::memcpy(data + row * stride + col * 4, &pixel, sizeof(pixel));
		}
	}

	cairo_surface_mark_dirty(surface.get());

	return surface;
}

void writePng(cairo_surface_t* surface, const std::string& path) {
	if(const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str()); status != CAIRO_STATUS_SUCCESS)
		fail("write", path, status);
}

Surface readPng(const std::string& path) {
	Surface surface(cairo_image_surface_create_from_png(path.c_str()));

	if(const cairo_status_t status = cairo_surface_status(surface.get()); status != CAIRO_STATUS_SUCCESS) fail("read", path, status);

	return surface;
}

} // namespace slughorn::cli
