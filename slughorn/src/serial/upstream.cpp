// Import of slughorn 1.x atlas files (../shared/docs/upstream-format.md; FORMAT.md, "slughorn
// 1.x import"): 1.x stores no curves, so they are recovered from its band lists and curve
// texture, then packed again in this library's layout; its gradients and composites are mapped
// onto this library's, and what has no equivalent is left out with a warning.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>
#include <variant>

#include "serial/document.hpp"
#include "serial/upstream_gradient.hpp"
#include "slughorn/serial.hpp"

namespace slughorn::serial::detail {

namespace {

// 1.x block layout: 32 Y then 32 X indirection texels before the band headers.
constexpr uint32_t UPSTREAM_INDIRECTION_TEXELS = 2 * 32;
constexpr uint32_t CURVE_TEXEL_BYTES = 16;
constexpr uint32_t BAND_TEXEL_BYTES = 8;

uint16_t channel(const TextureView& band, std::size_t texel, uint32_t component) {
	const std::size_t at = texel * BAND_TEXEL_BYTES + component * 2;

	return static_cast<uint16_t>(band.bytes[at] | band.bytes[at + 1] << 8);
}

float curveChannel(const TextureView& curves, std::size_t texel, uint32_t component) {
	float value = 0;

	std::memcpy(&value, curves.bytes.data() + texel * CURVE_TEXEL_BYTES + component * 4, sizeof(value));

	return value;
}

// The curves one 1.x shape's band lists reference, in texture order (the order 1.x wrote them,
// which keeps contours contiguous). `budget` caps the list entries read in the whole file.
Curves recoverCurves(const Field& f, const TextureView& band, const TextureView& curves, std::size_t& budget) {
	const uint32_t width = band.width;
	const std::size_t bandTexels = std::size_t(width) * band.height;
	const std::size_t curveTexels = std::size_t(width) * curves.height;
	const uint32_t texX = f["band_tex_x"].u32(width - 1);
	const uint32_t texY = f["band_tex_y"].u32(band.height ? band.height - 1 : 0);
	const uint32_t bands = f["band_max_x"].u32(Atlas::MAX_BANDS - 1) + f["band_max_y"].u32(Atlas::MAX_BANDS - 1) + 2;
	const std::size_t blockStart = std::size_t(texY) * width + texX;

	if(blockStart + UPSTREAM_INDIRECTION_TEXELS + bands > bandTexels)
		f["band_tex_y"].fail("the band block (" + std::to_string(UPSTREAM_INDIRECTION_TEXELS + bands) + " texels from texel " +
			std::to_string(blockStart) + ") runs past the band texture (" + std::to_string(bandTexels) + " texels)");

	std::set<std::pair<uint32_t, uint32_t>> listsRead;
	std::vector<std::size_t> starts;

	for(uint32_t h = 0; h < bands; h++) {
		const std::size_t header = blockStart + UPSTREAM_INDIRECTION_TEXELS + h;
		const uint32_t count = channel(band, header, 0);
		const uint32_t offset = channel(band, header, 1);

		if(count == 0 || !listsRead.emplace(offset, count).second) continue;

		if(blockStart + offset + count > bandTexels)
			f.fail("band header " + std::to_string(h) + " lists " + std::to_string(count) + " curves at offset " + std::to_string(offset) +
				", past the band texture");
		if(count > budget)
			f.fail("band header " + std::to_string(h) + " lists " + std::to_string(count) +
				" curves; the file's band lists would reference more entries than its band texture has texels");

		budget -= count;

		for(uint32_t i = 0; i < count; i++) {
			const std::size_t entry = blockStart + offset + i;
			const uint32_t x = channel(band, entry, 0);
			const uint32_t y = channel(band, entry, 1);

			if(x + 1 >= width || std::size_t(y) * width + x + 1 >= curveTexels)
				f.fail("band header " + std::to_string(h) + " entry " + std::to_string(i) + " points at curve texel (" + std::to_string(x) +
					", " + std::to_string(y) + "), outside the curve texture or straddling a row");

			starts.push_back(std::size_t(y) * width + x);
		}
	}

	std::sort(starts.begin(), starts.end());
	starts.erase(std::unique(starts.begin(), starts.end()), starts.end());

	Curves out;

	out.reserve(starts.size());

	for(std::size_t start : starts) {
		const Curve c{curveChannel(curves, start, 0), curveChannel(curves, start, 1), curveChannel(curves, start, 2),
			curveChannel(curves, start, 3), curveChannel(curves, start + 1, 0), curveChannel(curves, start + 1, 1)};

		if(!isFinite(c)) f.fail("curve texel " + std::to_string(start) + " holds a non-finite coordinate");

		out.push_back(c);
	}

	return out;
}

// 1.x draw modes: Visible 0, Hidden 1 (no draw call), Geometry 2 (a path source, never drawn),
// Mask 3 (reserved in 1.x).
constexpr uint32_t DRAW_VISIBLE = 0, DRAW_GEOMETRY = 2, DRAW_MASK = 3;
// 1.x blend mode SrcOver (its default; the only one composited here).
constexpr uint32_t BLEND_SRC_OVER = 0;

// Logs a warning about `field` of file `source`, worded as a ReadError.
void warn(const LogCallback& log, const std::string& source, const std::string& field, const std::string& message) {
	if(log) log(LOG_WARN, ReadError(source, field, message).what());
}

CompositeShape compositeOf(const Field& f, const std::vector<uint32_t>& gradients, const LogCallback& log) {
	CompositeShape composite;
	const Field layers = f["layers"];
	const std::size_t n = layers.size();

	composite.advance = f["advance"].f32();

	for(std::size_t i = 0; i < n; i++) {
		const Field l = layers.at(i);
		const Field color = l["color"];
		const Field transform = l["transform"];

		if(color.size() != 4) color.fail("has " + std::to_string(color.size()) + " components, not 4");
		if(transform.size() != 3) transform.fail("has " + std::to_string(transform.size()) + " components, not 3");

		Layer layer;
		const uint32_t gradientId = l["gradient_id"].u32(static_cast<uint32_t>(gradients.size()));
		const uint32_t drawMode = l.has("draw_mode") ? l["draw_mode"].u32() : DRAW_VISIBLE;
		const uint32_t blendMode = l.has("blend_mode") ? l["blend_mode"].u32() : BLEND_SRC_OVER;

		layer.key = l["key"].key();
		layer.color = {color.at(0).f32(), color.at(1).f32(), color.at(2).f32(), color.at(3).f32()};
		layer.transform = {transform.at(0).f32(), transform.at(1).f32(), transform.at(2).f32()};
		layer.effectId = l["effect_id"].u32();
		layer.effectParam = l["effect_param"].f32();
		layer.gradientId = gradientId ? gradients[gradientId - 1] : 0;
		layer.visible = drawMode == DRAW_VISIBLE;

		if(gradientId && !layer.gradientId) {
			warn(log, l.source(), l.path(), "left out: its gradient " + std::to_string(gradientId) + " is not imported");
			continue;
		}
		if(drawMode > DRAW_GEOMETRY) {
			warn(log, l.source(), l["draw_mode"].path(), "is " + std::to_string(drawMode) + (drawMode == DRAW_MASK ? " (Mask)" : "") +
				", which has no equivalent here; the layer is left out");
			continue;
		}
		if(blendMode != BLEND_SRC_OVER) {
			warn(log, l.source(), l["blend_mode"].path(), "is " + std::to_string(blendMode) +
				": layers composite source over here, nothing else; the layer is left out");
			continue;
		}

		composite.layers.push_back(layer);
	}

	return composite;
}

// Adds the 1.x gradients that have an equivalent to `atlas` and warns about the others; returns
// the id here of each 1.x gradient, 0 where it is not imported.
std::vector<uint32_t> importGradients(const Field& root, Atlas& atlas, const LogCallback& log) {
	std::vector<uint32_t> imported;

	if(!root.has("gradients")) return imported;

	const Field gradients = root["gradients"];
	const std::size_t n = gradients.size(Atlas::MAX_TEXTURE_HEIGHT);

	for(std::size_t i = 0; i < n; i++) {
		auto gradient = importGradient(gradients.at(i));

		if(const NoEquivalent* refused = std::get_if<NoEquivalent>(&gradient)) {
			warn(log, root.source(), refused->field, refused->problem + "; gradient " + std::to_string(i + 1) + " is not imported");
			imported.push_back(0);
		} else {
			imported.push_back(atlas.addGradient(std::get<GradientInfo>(std::move(gradient))));
		}
	}

	return imported;
}

} // namespace

Atlas importUpstream(const Document& document, const std::string& source, const LogCallback& log) {
	const Field root(document.json, source);
	const uint32_t width = root["tex_width"].u32(Atlas::MAX_TEXTURE_WIDTH);

	if(width < 16 || (width & (width - 1)) != 0) root["tex_width"].fail("is " + std::to_string(width) + ", not a power of two in [16, 16384]");

	const TextureView curves = textureView(document, root["curve_texture"], "RGBA32F", CURVE_TEXEL_BYTES, width);
	const TextureView band = textureView(document, root["band_texture"], "RGBA16UI", BAND_TEXEL_BYTES, width);
	const Field shapes = root["shapes"];
	const std::size_t shapeCount = shapes.size();
	std::size_t budget = std::size_t(band.width) * band.height;
	Atlas atlas(width);

	for(std::size_t i = 0; i < shapeCount; i++) {
		const Field f = shapes.at(i);
		Atlas::ShapeInfo info;
		const Key key = f["key"].key();

		info.autoMetrics = false;
		info.bearingX = f["bearing_x"].f32();
		info.bearingY = f["bearing_y"].f32();
		info.width = f["width"].f32();
		info.height = f["height"].f32();

		// 1.x gives an empty glyph (a space: no extent) the band position of another shape's
		// block; only shapes with an extent have curves.
		if(info.width != 0 || info.height != 0) info.curves = recoverCurves(f, band, curves, budget);

		info.advance = f["advance"].f32();

		// 1.x glyphs keep their curves relative to the glyph origin (origin 0, 0); a shifted shape
		// would need its shift carried, which 1.x files of glyphs never hold.
		if(f["origin_x"].f32() != 0 || f["origin_y"].f32() != 0)
			f["origin_x"].fail("is not 0: shapes shifted to a local origin are not imported from 1.x files");

		if(!atlas.addShape(key, std::move(info))) f["key"].fail("'" + key.str() + "' appears twice");
	}

	const std::vector<uint32_t> gradients = importGradients(root, atlas, log);
	const Field composites = root["composites"];
	const std::size_t compositeCount = composites.size();

	for(std::size_t i = 0; i < compositeCount; i++) {
		const Key key = composites.at(i)["key"].key();

		if(!atlas.addComposite(key, compositeOf(composites.at(i), gradients, log))) composites.at(i)["key"].fail("'" + key.str() + "' appears twice");
	}

	try {
		atlas.build();
	} catch(const std::length_error& error) {
		throw ReadError(source, "", std::string("cannot be packed again: ") + error.what());
	}

	return atlas;
}

} // namespace slughorn::serial::detail
