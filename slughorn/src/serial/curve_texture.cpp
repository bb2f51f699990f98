#include "serial/curve_texture.hpp"

#include <algorithm>
#include <cstring>

#include "slughorn/detail/texture_layout.hpp"

namespace slughorn::serial::detail {

namespace {

constexpr std::size_t TEXEL_BYTES = 16;

} // namespace

Atlas::TextureData packCurveTexture(const std::vector<Shape>& shapes, uint32_t width, std::vector<std::size_t>& bases) {
	std::size_t curveCount = 0;

	for(const Shape& shape : shapes) curveCount += shape.curves.size();

	// A run of n curves takes n + 1 texels: at most two per curve, plus the last row's padding.
	std::vector<uint8_t> bytes;
	std::vector<slug_t> local;

	bytes.reserve((2 * curveCount + width) * TEXEL_BYTES);
	bases.clear();
	bases.reserve(shapes.size());

	for(const Shape& shape : shapes) {
		const Curves& curves = shape.curves;

		// Local points, six per curve.
		local.resize(6 * curves.size());

		for(std::size_t i = 0; i < curves.size(); i++) {
			const Curve& c = curves[i];
			slug_t* l = &local[6 * i];

			shape.toLocal(c.x1, c.y1, l[0], l[1]);
			shape.toLocal(c.x2, c.y2, l[2], l[3]);
			shape.toLocal(c.x3, c.y3, l[4], l[5]);
		}

		// One texel (p1, p2) per curve, and a closing texel (p3, 0, 0) wherever the next curve's p1
		// differs from this p3 (compared as Atlas::build compares them) and after the last curve.
		std::size_t texels = curves.size();

		for(std::size_t i = 0; i < curves.size(); i++)
			if(i + 1 == curves.size() || local[6 * i + 4] != local[6 * i + 6] || local[6 * i + 5] != local[6 * i + 7]) texels++;

		bases.push_back(bytes.size() / TEXEL_BYTES);
		bytes.resize(bytes.size() + texels * TEXEL_BYTES);

		uint8_t* out = bytes.data() + bases.back() * TEXEL_BYTES;

		for(std::size_t i = 0; i < curves.size(); i++) {
			const slug_t* l = &local[6 * i];

			std::memcpy(out, l, TEXEL_BYTES);
			out += TEXEL_BYTES;

			if(i + 1 == curves.size() || l[4] != l[6] || l[5] != l[7]) {
				const slug_t closing[layout::CHANNELS] = {l[4], l[5], 0, 0};

				std::memcpy(out, closing, TEXEL_BYTES);
				out += TEXEL_BYTES;
			}
		}
	}

	const std::size_t texels = bytes.size() / TEXEL_BYTES;
	const uint32_t height = static_cast<uint32_t>(std::max<std::size_t>(1, (texels + width - 1) / width));

	bytes.resize(std::size_t(width) * height * TEXEL_BYTES, 0);

	return {width, height, Atlas::TextureFormat::RGBA32F, std::move(bytes)};
}

} // namespace slughorn::serial::detail
