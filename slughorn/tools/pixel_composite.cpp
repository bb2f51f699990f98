#include "pixel_composite.hpp"

#include <algorithm>
#include <cmath>

namespace slughorn::cli {

namespace {

// Pixels each layer's box is grown by: its coverage reaches half a pixel past its curves.
constexpr double BOX_MARGIN = 2;

// The whole pixels [first, last) of [low, high] grown by BOX_MARGIN, clipped to [0, size).
void pixelSpan(double low, double high, uint32_t size, uint32_t& first, uint32_t& last) {
	const double from = std::clamp(std::floor(low - BOX_MARGIN), 0.0, double(size));
	const double to = std::clamp(std::ceil(high + BOX_MARGIN), from, double(size));

	first = static_cast<uint32_t>(from);
	last = static_cast<uint32_t>(to);
}

} // namespace

render::ColorGrid renderPixelComposite(const Atlas& atlas, const CompositeShape& composite, uint32_t width, uint32_t height) {
	render::ColorGrid image{width, height, std::vector<Color>(std::size_t(width) * height, Color{0, 0, 0, 0})};

	for(const Layer& layer : composite.layers) {
		const Shape* shape = atlas.getShape(layer.key);

		if(!layer.visible || !shape || shape->empty()) continue;

		// The curves lie in the square [frameX, frameX + frameSize] x [frameY, frameY + frameSize].
		const double scale = layer.scale;
		const double x0 = double(layer.transform.x) + double(shape->frameX) * scale;
		const double y0 = double(layer.transform.y) + double(shape->frameY) * scale;
		const double side = double(shape->frameSize) * scale;
		uint32_t col0 = 0, col1 = 0, row0 = 0, row1 = 0;

		pixelSpan(x0, x0 + side, width, col0, col1);
		// Rows count down from the top edge, y = height.
		pixelSpan(double(height) - (y0 + side), double(height) - y0, height, row0, row1);

		if(col0 == col1 || row0 == row1) continue;

		CompositeShape one;

		one.layers = {layer};

		const render::ColorGrid tile =
			render::renderComposite(atlas, one, GridFrame{double(col0), double(height - row0), 1, col1 - col0, row1 - row0});

		// Source over, premultiplied, as renderComposite blends.
		for(uint32_t row = row0; row < row1; row++) {
			for(uint32_t col = col0; col < col1; col++) {
				const Color& src = tile.at(row - row0, col - col0);
				Color& dst = image.at(row, col);
				const slug_t keep = 1 - src.a;

				dst = {src.r + dst.r * keep, src.g + dst.g * keep, src.b + dst.b * keep, src.a + dst.a * keep};
			}
		}
	}

	return image;
}

} // namespace slughorn::cli
