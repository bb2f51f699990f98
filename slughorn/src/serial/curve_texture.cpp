#include "serial/curve_texture.hpp"

#include <algorithm>

#include "atlas/curve_texels.hpp"

namespace slughorn::serial::detail {

Atlas::TextureData packCurveTexture(const std::vector<Shape>& shapes, uint32_t width, std::vector<std::size_t>& bases) {
	std::size_t curveCount = 0;

	for(const Shape& shape : shapes) curveCount += shape.curves.size();

	// A run of n curves takes n + 1 texels: at most two per curve, plus the last row's padding.
	std::vector<uint8_t> bytes;
	Curves local;

	bytes.reserve((2 * curveCount + width) * CURVE_TEXEL_BYTES);
	bases.clear();
	bases.reserve(shapes.size());

	for(const Shape& shape : shapes) {
		shape.toLocal(local);
		bases.push_back(bytes.size() / CURVE_TEXEL_BYTES);
		appendCurveTexels(local, curveRunCount(local), bytes, nullptr);
	}

	const std::size_t texels = bytes.size() / CURVE_TEXEL_BYTES;
	const uint32_t height = static_cast<uint32_t>(std::max<std::size_t>(1, (texels + width - 1) / width));

	bytes.resize(std::size_t(width) * height * CURVE_TEXEL_BYTES, 0);

	return {width, height, Atlas::TextureFormat::RGBA32F, std::move(bytes)};
}

} // namespace slughorn::serial::detail
