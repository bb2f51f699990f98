#include "serial/curve_texture.hpp"

#include <algorithm>

#include "atlas/curve_texels.hpp"
#include "slughorn/detail/parallel_chunks.hpp"

namespace slughorn::serial::detail {

Atlas::TextureData packCurveTexture(const std::vector<Shape>& shapes, uint32_t width, std::vector<std::size_t>& bases) {
	const std::vector<std::size_t> bounds =
		chunkBounds(shapes.size(), [&](std::size_t s) { return shapes[s].curves.size(); }, MIN_CURVES_PER_THREAD);
	// Each chunk's texels, and its shapes' bases counted from its start: chunk 0 writes straight
	// into the texture's bytes, the others are appended after it in order.
	std::vector<std::vector<uint8_t>> chunks(bounds.size() - 1);

	bases.resize(shapes.size());

	runChunks(chunks.size(), [&](std::size_t c) {
		// Chunk 0's buffer becomes the texture: room for every shape, pages never written cost
		// nothing. A run of n curves takes n + 1 texels: at most two per curve, plus the last
		// row's padding.
		const std::size_t from = c == 0 ? 0 : bounds[c];
		const std::size_t to = c == 0 ? shapes.size() : bounds[c + 1];
		std::size_t curves = 0;

		for(std::size_t s = from; s < to; s++) curves += shapes[s].curves.size();

		std::vector<uint8_t>& bytes = chunks[c];
		Curves local;

		bytes.reserve((2 * curves + width) * CURVE_TEXEL_BYTES);

		for(std::size_t s = bounds[c]; s < bounds[c + 1]; s++) {
			shapes[s].toLocal(local);
			bases[s] = bytes.size() / CURVE_TEXEL_BYTES;
			appendCurveTexels(local, curveRunCount(local), bytes, nullptr);
		}
	});

	std::vector<uint8_t> bytes = std::move(chunks[0]);

	for(std::size_t c = 1; c < chunks.size(); c++) {
		const std::size_t offset = bytes.size() / CURVE_TEXEL_BYTES;

		for(std::size_t s = bounds[c]; s < bounds[c + 1]; s++) bases[s] += offset;

		bytes.insert(bytes.end(), chunks[c].begin(), chunks[c].end());
	}

	const std::size_t texels = bytes.size() / CURVE_TEXEL_BYTES;
	const uint32_t height = static_cast<uint32_t>(std::max<std::size_t>(1, (texels + width - 1) / width));

	bytes.resize(std::size_t(width) * height * CURVE_TEXEL_BYTES, 0);

	return {width, height, Atlas::TextureFormat::RGBA32F, std::move(bytes)};
}

} // namespace slughorn::serial::detail
