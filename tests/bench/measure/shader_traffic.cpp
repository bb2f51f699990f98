#include "shader_traffic.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <slughorn/detail/texture_layout.hpp>

namespace slughorn::bench {

namespace {

// slug_bandIndex's first step: the band (direct axis) or slot (indirect axis) of a coordinate.
uint32_t indexOf(slug_t local, slug_t scale, slug_t offset, uint32_t max) {
	return uint32_t(std::clamp(local * scale + offset, 0.0f, cv(max)));
}

} // namespace

std::string_view fetchName(Fetch kind) {
	switch(kind) {
	case Fetch::IndirectionSlot: return "slot";
	case Fetch::CellState: return "cell";
	case Fetch::BandHeader: return "header";
	case Fetch::CurveList: return "list";
	case Fetch::CurveTexel: return "curve";
	case Fetch::GradientRamp: return "ramp";
	case Fetch::Count: break;
	}

	return "?";
}

uint32_t Traffic::totalFetches() const {
	uint32_t total = 0;

	for(uint32_t n : fetches) total += n;

	return total;
}

void SceneTraffic::add(const Traffic& fragment) {
	fragments++;

	for(std::size_t k = 0; k < FETCH_KINDS; k++) fetches[k] += fragment.fetches[k];

	curves += fragment.curves;
	chainSum += fragment.chain;
	longestChain = std::max(longestChain, fragment.chain);
}

uint64_t SceneTraffic::totalFetches() const {
	uint64_t total = 0;

	for(uint64_t n : fetches) total += n;

	return total;
}

double SceneTraffic::fetchesPerFragment() const {
	return fragments ? double(totalFetches()) / double(fragments) : 0.0;
}

double SceneTraffic::fetchesPerFragment(Fetch kind) const {
	return fragments ? double(fetches[std::size_t(kind)]) / double(fragments) : 0.0;
}

double SceneTraffic::curvesPerFragment() const {
	return fragments ? double(curves) / double(fragments) : 0.0;
}

double SceneTraffic::meanChain() const {
	return fragments ? double(chainSum) / double(fragments) : 0.0;
}

ShaderTrafficModel::ShaderTrafficModel(const Atlas& atlas): _atlas(atlas) {
	if(!atlas.is_built()) throw std::logic_error("ShaderTrafficModel: the atlas is not built");

	for(const Shape& shape : atlas.shapes()) _walks.push_back(rayWalk(shape, atlas.getCurveTextureData(), atlas.getBandTextureData()));
}

uint32_t ShaderTrafficModel::bandChannel(std::size_t texel, uint32_t channel) const {
	const std::vector<uint8_t>& bytes = _atlas.getBandTextureData().bytes;
	const std::size_t at = (texel * layout::CHANNELS + channel) * 2;

	if(at + 1 >= bytes.size()) throw std::out_of_range("ShaderTrafficModel: band texel " + std::to_string(texel) + " is outside the band texture");

	return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8;
}

float ShaderTrafficModel::curveChannel(std::size_t texel, uint32_t channel) const {
	const std::vector<uint8_t>& bytes = _atlas.getCurveTextureData().bytes;
	const std::size_t at = (texel * layout::CHANNELS + channel) * sizeof(float);
	float value = 0;

	if(at + sizeof(float) > bytes.size()) throw std::out_of_range("ShaderTrafficModel: curve texel " + std::to_string(texel) + " is outside the curve texture");

	std::memcpy(&value, bytes.data() + at, sizeof value);

	return value;
}

Traffic ShaderTrafficModel::coverage(const Shape& shape, slug_t localX, slug_t localY, slug_t ppuX, slug_t ppuY) const {
	return traverse(shape, localX, localY, ppuX, ppuY, FragmentMode::Plain);
}

Traffic ShaderTrafficModel::traverse(const Shape& shape, slug_t localX, slug_t localY, slug_t ppuX, slug_t ppuY, FragmentMode mode) const {
	Traffic traffic;

	if(shape.empty()) return traffic;

	// slug_exactCoverage gives a shape whose windings overlap to slug_coverage first thing.
	if(mode == FragmentMode::Exact && shape.windingOverlaps) mode = FragmentMode::Plain;

	const bool textGrid = mode == FragmentMode::Text;

	const std::size_t block = std::size_t(shape.bandTexY) * _atlas.getBandTextureData().width + shape.bandTexX;
	const std::size_t curveBase = std::size_t(shape.curveTexY) * _atlas.getCurveTextureData().width + shape.curveTexX;
	const uint32_t tableX = layout::tableXStart(shape.bandIndirectY);
	const uint32_t headerBase = layout::headerStart(shape.bandIndirectX, shape.bandIndirectY);
	const auto blockChannel = [&](uint32_t texel, uint32_t channel) { return bandChannel(block + texel, channel); };
	const auto slotBand = [&](uint32_t tableTexel, uint32_t slot) { return blockChannel(tableTexel + slot / layout::CHANNELS, slot % layout::CHANNELS); };

	// Counts a fetch that waits for values of level `after` (0: none fetched) and returns its level.
	const auto fetch = [&](Fetch kind, uint32_t after) {
		traffic.fetches[std::size_t(kind)]++;
		traffic.chain = std::max(traffic.chain, after + 1);

		return after + 1;
	};

	// slug_findBands: each axis' band, through its table on an indirect axis.
	const uint32_t slotY = indexOf(localY, shape.bandScaleY, shape.bandOffsetY, shape.bandMaxY);
	const uint32_t slotX = indexOf(localX, shape.bandScaleX, shape.bandOffsetX, shape.bandMaxX);
	const uint32_t bandY = shape.bandIndirectY ? slotBand(0, slotY) : slotY;
	const uint32_t bandX = shape.bandIndirectX ? slotBand(tableX, slotX) : slotX;
	const uint32_t levelY = shape.bandIndirectY ? fetch(Fetch::IndirectionSlot, 0) : 0u;
	const uint32_t levelX = shape.bandIndirectX ? fetch(Fetch::IndirectionSlot, 0) : 0u;
	// The level of the fetched values that decide whether the band lists are read at all.
	uint32_t gate = 0;

	// slug_constantCell. The shape record's band counts and cell base are per-vertex values.
	if(shape.bandCells) {
		const slug_t reachX = 0.5f * shape.bandScaleX / ppuX;
		const slug_t reachY = 0.5f * shape.bandScaleY / ppuY;

		if(!(std::max(reachX, reachY) > 0.25f)) {
			const auto inCell = [&](slug_t local, slug_t scale, slug_t offset, slug_t reach, uint32_t max, bool indirect, uint32_t tableTexel) {
				const slug_t index = local * scale + offset;
				const auto lo = uint32_t(std::clamp(index - reach, 0.0f, cv(max)));
				const auto hi = uint32_t(std::clamp(index + reach, 0.0f, cv(max)));

				if(lo == hi) return true;
				if(!indirect) return false;

				gate = std::max(gate, fetch(Fetch::IndirectionSlot, 0));
				fetch(Fetch::IndirectionSlot, 0);

				return slotBand(tableTexel, lo) == slotBand(tableTexel, hi);
			};
			const bool inX = inCell(localX, shape.bandScaleX, shape.bandOffsetX, reachX, shape.bandMaxX, shape.bandIndirectX, tableX);
			const bool inY = inCell(localY, shape.bandScaleY, shape.bandOffsetY, reachY, shape.bandMaxY, shape.bandIndirectY, 0);

			if(inX && inY) {
				const uint32_t bandsY = layout::bandCount(shape.bandIndirectY, shape.bandMaxY, 0, blockChannel);
				const uint32_t bandsX = layout::bandCount(shape.bandIndirectX, shape.bandMaxX, tableX, blockChannel);
				const uint32_t cellBase = layout::cellTableStart(shape.bandIndirectX, shape.bandIndirectY, bandsX, bandsY);
				const uint32_t cell = bandX * bandsY + bandY;
				const uint32_t state = (bandChannel(block + cellBase + cell / layout::CELLS_PER_TEXEL, cell / layout::CELLS_PER_CHANNEL % layout::CHANNELS) >>
					(cell % layout::CELLS_PER_CHANNEL * 2)) & 3u;

				gate = fetch(Fetch::CellState, std::max({levelX, levelY, gate}));

				if(state != 0) return traffic;
			}
		}
	}

	const uint32_t bandsY = layout::bandCount(shape.bandIndirectY, shape.bandMaxY, 0, blockChannel);
	// Text mode's rays are filtered over half a pixel and shared by two samples half a pixel
	// apart: a curve is behind them both a whole filter unit behind the ray's origin.
	const slug_t walkPpuX = textGrid ? ppuX * 2.0f : ppuX;
	const slug_t walkPpuY = textGrid ? ppuY * 2.0f : ppuY;
	const slug_t window = textGrid ? 1.0f : 0.5f;
	const RayWalk& rays = _walks.at(shape.index);

	// One band's list from `origin` along the ray, walked until its count or the first curve
	// wholly behind the ray; backwards (slug_walkList) from its end until the first curve whose
	// reach less the span is ahead of it.
	const auto walk = [&](uint32_t header, uint32_t bandLevel, bool horizontal, slug_t origin) {
		const std::size_t headerTexel = block + headerBase + header / layout::HEADERS_PER_TEXEL;
		const uint32_t channel = header % layout::HEADERS_PER_TEXEL * 2;
		const uint32_t count = bandChannel(headerTexel, channel);
		const uint32_t list = bandChannel(headerTexel, channel + 1);
		const uint32_t headerLevel = fetch(Fetch::BandHeader, std::max(bandLevel, gate));
		const slug_t ppu = horizontal ? walkPpuX : walkPpuY;
		const bool back = origin < (horizontal ? rays.splitX : rays.splitY);
		const slug_t span = horizontal ? rays.spanX : rays.spanY;
		// The level of the value that decided the walk goes on: the count, then each curve.
		uint32_t decided = headerLevel;

		// slug_walkList: a texel of four references where the walk enters it (once the walk goes
		// on), then each curve's two texels.
		uint32_t refsLevel = 0;

		for(uint32_t i = 0; i < count; i++) {
			const uint32_t entry = back ? count - 1 - i : i;
			const std::size_t curve = curveBase + bandChannel(block + list + entry / layout::REFS_PER_TEXEL, entry % layout::REFS_PER_TEXEL);
			const uint32_t first = horizontal ? 0u : 1u;

			if(i == 0 || entry % layout::REFS_PER_TEXEL == (back ? layout::REFS_PER_TEXEL - 1 : 0)) refsLevel = fetch(Fetch::CurveList, decided);

			// (p1, p2) and p3: two fetches, side by side.
			decided = fetch(Fetch::CurveTexel, std::max(refsLevel, decided));
			fetch(Fetch::CurveTexel, decided - 1);

			// coverage::behindRay (aheadOfRay backwards) on max(p1, p2, p3) along the ray, relative to its origin.
			const slug_t along = std::max({curveChannel(curve, first) - origin, curveChannel(curve, first + 2) - origin, curveChannel(curve + 1, first) - origin});

			if(back ? (along - span) * ppu > window : along * ppu < -window) return;

			traffic.curves++;
		}
	};

	if(mode == FragmentMode::Plain) {
		walk(bandY, levelY, true, localX);
		walk(bandsY + bandX, levelX, false, localY);

		return traffic;
	}

	// slug_exactCoverage: the slots the pixel's rows overlap in runs of one band (each slot's
	// band looked up as the shader does: once to start a run, once per comparison extending it),
	// a horizontal walk per run.
	if(mode == FragmentMode::Exact) {
		const slug_t half = 0.5f / ppuY;
		const uint32_t last = indexOf(localY + half, shape.bandScaleY, shape.bandOffsetY, shape.bandMaxY);
		const auto rowBand = [&](uint32_t slot, uint32_t& level) {
			if(!shape.bandIndirectY) return slot;

			level = std::max(level, fetch(Fetch::IndirectionSlot, 0));

			return slotBand(0, slot);
		};

		for(uint32_t slot = indexOf(localY - half, shape.bandScaleY, shape.bandOffsetY, shape.bandMaxY); slot <= last;) {
			uint32_t level = 0;
			const uint32_t band = rowBand(slot, level);
			uint32_t end = slot;

			while(end < last && rowBand(end + 1, level) == band) end++;

			walk(band, level, true, localX);
			slot = end + 1;
		}

		return traffic;
	}

	// slug_textGridCoverage: a horizontal ray from each of two rows a quarter pixel below and
	// above the sample, a vertical one from each of two columns left and right of it, each in
	// the band of its own row or column.
	for(const slug_t side : {-0.25f, 0.25f}) {
		const uint32_t slot = indexOf(localY + side / ppuY, shape.bandScaleY, shape.bandOffsetY, shape.bandMaxY);
		const uint32_t level = shape.bandIndirectY ? fetch(Fetch::IndirectionSlot, 0) : 0u;

		walk(shape.bandIndirectY ? slotBand(0, slot) : slot, level, true, localX);
	}

	for(const slug_t side : {-0.25f, 0.25f}) {
		const uint32_t slot = indexOf(localX + side / ppuX, shape.bandScaleX, shape.bandOffsetX, shape.bandMaxX);
		const uint32_t level = shape.bandIndirectX ? fetch(Fetch::IndirectionSlot, 0) : 0u;

		walk(bandsY + (shape.bandIndirectX ? slotBand(tableX, slot) : slot), level, false, localY);
	}

	return traffic;
}

Traffic ShaderTrafficModel::fragment(const Shape& shape, slug_t localX, slug_t localY, slug_t ppu, FragmentMode mode) const {
	return traverse(shape, localX, localY, ppu, ppu, mode);
}

void ShaderTrafficModel::addComposite(SceneTraffic& scene, const CompositeShape& composite, double originX, double originY, uint32_t width,
	uint32_t height, FragmentMode mode) const {
	for(const Layer& layer : composite.layers) {
		const Shape* shape = _atlas.getShape(layer.key);

		if(!shape || shape->empty() || !layer.visible || !(layer.scale > 0)) continue;

		// ShapeDrawable's em box grown by the layer's expand, on screen, dilated.
		const double scale = layer.scale;
		const double dilation = DILATION_PIXELS;
		const double left = originX + double(layer.transform.x) + (double(shape->bearingX) - double(layer.expand)) * scale - dilation;
		const double right = originX + double(layer.transform.x) + (double(shape->bearingX) + double(shape->width) + double(layer.expand)) * scale + dilation;
		const double bottom = originY + double(layer.transform.y) + (double(shape->bearingY) - double(shape->height) - double(layer.expand)) * scale - dilation;
		const double top = originY + double(layer.transform.y) + (double(shape->bearingY) + double(layer.expand)) * scale + dilation;
		// Pixels whose centers c satisfy low <= c < high.
		const auto first = [](double low, uint32_t size) { return uint32_t(std::clamp(std::ceil(low - 0.5), 0.0, double(size))); };
		const slug_t ppu = cv(scale * double(shape->frameSize));

		for(uint32_t row = first(bottom, height); row < first(top, height); row++) {
			for(uint32_t col = first(left, width); col < first(right, width); col++) {
				slug_t localX = 0;
				slug_t localY = 0;

				shape->toLocal((double(col) + 0.5 - originX - double(layer.transform.x)) / scale, (double(row) + 0.5 - originY - double(layer.transform.y)) / scale,
					localX, localY);

				Traffic traffic = fragment(*shape, localX, localY, ppu, mode);

				if(layer.gradientId != 0) {
					traffic.fetches[std::size_t(Fetch::GradientRamp)]++;
					traffic.chain = std::max(traffic.chain, 1u);
				}

				scene.add(traffic);
			}
		}
	}
}

} // namespace slughorn::bench
