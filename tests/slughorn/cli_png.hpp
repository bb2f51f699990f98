#pragma once

// The pixels of a PNG that the CLI wrote, read back through Cairo, for the CLI tests.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "png_writer.hpp"

// A PNG's pixels as Cairo's native-endian premultiplied 0xAARRGGBB words (RGB24: alpha 0xFF),
// row 0 on top.
struct PngPixels {
	uint32_t width = 0;
	uint32_t height = 0;
	std::vector<uint32_t> argb;

	uint32_t at(uint32_t row, uint32_t col) const { return argb[std::size_t(row) * width + col]; }
	static int channel(uint32_t pixel, int shift) { return int(pixel >> shift & 0xFF); }
};

inline PngPixels pixelsOf(cairo_surface_t* surface) {
	cairo_surface_flush(surface);

	PngPixels pixels;
	const bool opaque = cairo_image_surface_get_format(surface) == CAIRO_FORMAT_RGB24;
	const unsigned char* data = cairo_image_surface_get_data(surface);
	const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface));

	pixels.width = static_cast<uint32_t>(cairo_image_surface_get_width(surface));
	pixels.height = static_cast<uint32_t>(cairo_image_surface_get_height(surface));

	for(uint32_t row = 0; row < pixels.height; row++) {
		for(uint32_t col = 0; col < pixels.width; col++) {
			uint32_t word = 0;

			std::memcpy(&word, data + row * stride + col * 4, sizeof(word));
			pixels.argb.push_back(opaque ? (word | 0xFF000000u) : word);
		}
	}

	return pixels;
}

inline PngPixels readPixels(const std::string& path) {
	return pixelsOf(slughorn::cli::readPng(path).get());
}
