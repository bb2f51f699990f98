#pragma once

// The shader's work per pixel as the CPU renderer counts it (Sample::iters: curves evaluated by
// both rays, banded), over a grid covering a shape's box: what band placement is judged by.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <slughorn/render.hpp>

namespace slughorn::test {

struct CurvesPerPixel {
	double mean = 0;
	uint32_t worst = 0;
	uint64_t total = 0;  // curves evaluated, all pixels
	uint64_t pixels = 0;
};

// Every pixel center of a grid whose longer side has `pixels` pixels over the box of the
// shape's local curves.
inline CurvesPerPixel curvesPerPixel(const render::Sampler& sampler, uint32_t pixels = 64) {
	CurvesPerPixel result;
	const CurveExtent box = exactExtent(sampler.curves());
	const double side = std::max(box.maxX - box.minX, box.maxY - box.minY);

	if(!(side > 0)) return result;

	const double ppu = double(pixels) / side;
	const auto columns = uint32_t(std::max(1.0, std::ceil((box.maxX - box.minX) * ppu)));
	const auto rows = uint32_t(std::max(1.0, std::ceil((box.maxY - box.minY) * ppu)));

	for(uint32_t row = 0; row < rows; row++) {
		for(uint32_t col = 0; col < columns; col++) {
			const slug_t x = cv(box.minX + (col + 0.5) / ppu);
			const slug_t y = cv(box.minY + (row + 0.5) / ppu);
			const uint32_t iters = sampler.renderLocalBanded(x, y, cv(ppu)).iters;

			result.total += iters;
			result.worst = std::max(result.worst, iters);
			result.pixels++;
		}
	}

	result.mean = double(result.total) / double(result.pixels);

	return result;
}

} // namespace slughorn::test
