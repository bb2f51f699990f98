#include "slughorn/render.hpp"

#include <algorithm>
#include <cstring>
#include <set>
#include <stdexcept>

#include "render/coverage_math.hpp"
#include "slughorn/detail/texture_layout.hpp"

namespace slughorn::render {

namespace {

using coverage::vec2;
using coverage::vec4;

[[noreturn]] void fail(const Shape& shape, const std::string& what) {
	throw std::runtime_error("render::decode: shape '" + shape.key.str() + "': " + what);
}

// Checks a texture's dimensions and byte count against its format.
void checkTexture(const Shape& shape, const Atlas::TextureData& texture, Atlas::TextureFormat format, std::size_t texelBytes, const char* name) {
	const std::string what = std::string(name) + " texture ";

	if(texture.format != format) fail(shape, what + "has the wrong format");

	if(texture.width == 0 || (texture.width & (texture.width - 1)) != 0)
		fail(shape, what + "width " + std::to_string(texture.width) + " is not a power of two");

	if(texture.bytes.size() != std::size_t(texture.width) * texture.height * texelBytes)
		fail(shape, what + "holds " + std::to_string(texture.bytes.size()) + " bytes, not " + std::to_string(texture.width) + " x " + std::to_string(texture.height) + " texels");
}

// Both rays' coverage under the fill rule, combined.
Sample finish(const coverage::RayState& state, bool evenOdd) {
	const float xcov = coverage::rayCoverage(state.x, evenOdd);
	const float ycov = coverage::rayCoverage(state.y, evenOdd);

	return {coverage::combine(xcov, ycov, state), xcov, ycov, state.x.wgt, state.y.wgt, state.iters};
}

uint16_t readU16(const std::vector<uint8_t>& bytes, std::size_t channel) {
	return static_cast<uint16_t>(bytes[2 * channel] | (bytes[2 * channel + 1] << 8));
}

} // namespace

Sampler decode(const Atlas& atlas, const Key& key) {
	if(!atlas.is_built()) throw std::logic_error("render::decode: the atlas is not built");

	const Shape* shape = atlas.getShape(key);

	if(!shape) throw std::out_of_range("render::decode: no shape '" + key.str() + "' in the atlas");

	return decode(*shape, atlas.getCurveTextureData(), atlas.getBandTextureData());
}

Sampler decode(const Shape& shape, const Atlas::TextureData& curveTexture, const Atlas::TextureData& bandTexture) {
	checkTexture(shape, curveTexture, Atlas::TextureFormat::RGBA32F, 16, "curve");
	checkTexture(shape, bandTexture, Atlas::TextureFormat::RGBA16UI, 8, "band");

	const std::size_t bandTexels = std::size_t(bandTexture.width) * bandTexture.height;
	const std::size_t curveTexels = std::size_t(curveTexture.width) * curveTexture.height;

	// An empty shape reads nothing: Atlas::build() may leave it just past the last texel.
	if(shape.empty()) {
		Sampler sampler;

		sampler._shape = shape;

		return sampler;
	}

	if(shape.bandTexX >= bandTexture.width || shape.bandTexY >= bandTexture.height) fail(shape, "band block position is outside the band texture");
	if(shape.curveTexX >= curveTexture.width || shape.curveTexY >= curveTexture.height) fail(shape, "curve position is outside the curve texture");
	if(shape.bandMaxX >= Atlas::MAX_BANDS || shape.bandMaxY >= Atlas::MAX_BANDS) fail(shape, "band count exceeds " + std::to_string(Atlas::MAX_BANDS));
	if((shape.bandIndirectX && shape.bandMaxX != layout::INDIRECTION_SLOTS - 1) || (shape.bandIndirectY && shape.bandMaxY != layout::INDIRECTION_SLOTS - 1))
		fail(shape, "an indirect axis must address 32 slots");
	if(!(shape.frameSize > 0)) fail(shape, "frameSize must be > 0");

	const std::size_t blockBase = std::size_t(shape.bandTexY) * bandTexture.width + shape.bandTexX;
	const std::size_t blockLimit = std::min(bandTexels - blockBase, std::size_t(Atlas::MAX_BAND_BLOCK_TEXELS));
	const auto channel = [&](std::size_t texel, uint32_t component) {
		if(texel >= blockLimit) fail(shape, "band data at block texel " + std::to_string(texel) + " is outside the band texture or the block limit");

		return readU16(bandTexture.bytes, (blockBase + texel) * layout::CHANNELS + component);
	};

	Sampler sampler;

	sampler._shape = shape;

	// Band counts: direct axes from bandMax, indirect ones from their table.
	const auto axisBands = [&](bool indirect, uint32_t max, uint32_t tableTexel) {
		if(!indirect) return max + 1;

		uint32_t previous = 0;

		for(uint32_t slot = 0; slot < layout::INDIRECTION_SLOTS; slot++) {
			const uint32_t band = channel(tableTexel + slot / layout::CHANNELS, slot % layout::CHANNELS);

			if(band < previous || band > previous + 1 || (slot == 0 && band != 0)) fail(shape, "indirection table is not a run of consecutive bands");

			previous = band;
		}

		return previous + 1;
	};

	sampler._tableX = shape.bandIndirectY ? layout::INDIRECTION_TEXELS : 0;
	sampler._headerBase = layout::headerStart(shape.bandIndirectX, shape.bandIndirectY);
	sampler._bandsY = axisBands(shape.bandIndirectY, shape.bandMaxY, 0);

	const uint32_t bandsX = axisBands(shape.bandIndirectX, shape.bandMaxX, sampler._tableX);
	const uint32_t headers = sampler._bandsY + bandsX;
	std::size_t blockEnd = sampler._headerBase + layout::headerTexels(headers);
	std::set<uint32_t> refs;

	for(uint32_t h = 0; h < headers; h++) {
		const std::size_t at = sampler._headerBase + h / layout::HEADERS_PER_TEXEL;
		const uint32_t component = (h % layout::HEADERS_PER_TEXEL) * 2;
		const uint32_t count = channel(at, component);
		const uint32_t offset = channel(at, component + 1);

		if(count == 0) continue;

		const std::size_t listEnd = std::size_t(offset) + (count + layout::REFS_PER_TEXEL - 1) / layout::REFS_PER_TEXEL;

		for(uint32_t i = 0; i < count; i++) refs.insert(channel(offset + i / layout::REFS_PER_TEXEL, i % layout::REFS_PER_TEXEL));

		blockEnd = std::max(blockEnd, listEnd);
	}

	if(shape.bandCells) {
		const uint32_t cells = bandsX * sampler._bandsY;

		sampler._cellBase = sampler._headerBase + layout::headerTexels(headers);

		for(uint32_t k = 0; k * layout::CELLS_PER_CHANNEL < cells; k++) {
			const int bad = layout::invalidCell(channel(sampler._cellBase + k / layout::CHANNELS, k % layout::CHANNELS));

			if(bad >= 0) fail(shape, "cell " + std::to_string(k * layout::CELLS_PER_CHANNEL + uint32_t(bad)) + " of the cell table has the unknown state 2");
		}

		blockEnd = std::max(blockEnd, std::size_t(sampler._cellBase) + layout::cellTexels(cells));
	}

	sampler._bands.resize(blockEnd * layout::CHANNELS);

	for(std::size_t i = 0; i < sampler._bands.size(); i++) sampler._bands[i] = readU16(bandTexture.bytes, blockBase * layout::CHANNELS + i);

	// Curve texels: every referenced curve needs its texel and the next (p3).
	const std::size_t curveBase = std::size_t(shape.curveTexY) * curveTexture.width + shape.curveTexX;
	const std::size_t curveSpan = refs.empty() ? 0 : std::size_t(*refs.rbegin()) + 2;

	if(curveBase + curveSpan > curveTexels) fail(shape, "curve reference " + std::to_string(curveSpan - 2) + " reads past the curve texture");

	sampler._curveTexels.resize(curveSpan * layout::CHANNELS);

	if(curveSpan > 0) std::memcpy(sampler._curveTexels.data(), curveTexture.bytes.data() + curveBase * 16, curveSpan * 16);

	for(uint32_t ref : refs) {
		const float* t = &sampler._curveTexels[std::size_t(ref) * layout::CHANNELS];

		sampler._curves.push_back({t[0], t[1], t[2], t[3], t[4], t[5]});
	}

	return sampler;
}

uint32_t Sampler::bandIndex(slug_t local, slug_t scale, slug_t offset, uint32_t max, bool indirect, uint32_t tableTexel) const {
	const uint32_t index = static_cast<uint32_t>(glm::clamp(local * scale + offset, 0.0f, cv(max)));

	return indirect ? slotBand(index, tableTexel) : index;
}

uint32_t Sampler::slotBand(uint32_t slot, uint32_t tableTexel) const {
	return _bands[tableTexel * layout::CHANNELS + slot];
}

Sampler::BandHeader Sampler::header(uint32_t index) const {
	const std::size_t at = (_headerBase + index / layout::HEADERS_PER_TEXEL) * layout::CHANNELS + (index % layout::HEADERS_PER_TEXEL) * 2;

	return {_bands[at], _bands[at + 1]};
}

slug_t Sampler::constantCell(uint32_t bandX, uint32_t bandY) const {
	const uint32_t cell = bandX * _bandsY + bandY;
	const uint32_t state = uint32_t(_bands[_cellBase * layout::CHANNELS + cell / layout::CELLS_PER_CHANNEL]) >> (cell % layout::CELLS_PER_CHANNEL * 2) & 3u;

	return state == 0 ? -1.0f : cv(state >> 1);
}

uint32_t Sampler::curveRef(uint32_t listTexel, uint32_t i) const {
	return _bands[(listTexel + i / layout::REFS_PER_TEXEL) * layout::CHANNELS + i % layout::REFS_PER_TEXEL];
}

Sample Sampler::renderLocal(slug_t localX, slug_t localY, slug_t pixelsPerUnit) const {
	coverage::RayState state;

	state.keep = _shape.windingOverlaps;

	const vec4 at(localX, localY, localX, localY);

	for(const Curve& c : _curves) {
		const vec4 p12 = vec4(c.x1, c.y1, c.x2, c.y2) - at;
		const vec2 p3 = vec2(c.x3, c.y3) - vec2(localX, localY);

		coverage::addHorizontal(state, p12, p3, pixelsPerUnit);
		coverage::addVertical(state, p12, p3, pixelsPerUnit);
		state.iters += 2;
	}

	return finish(state, _shape.fillRule == FillRule::EvenOdd);
}

Sample Sampler::renderLocalBanded(slug_t localX, slug_t localY, slug_t pixelsPerUnit) const {
	if(_shape.empty()) return {};

	coverage::RayState state;

	state.keep = _shape.windingOverlaps;

	const vec2 at(localX, localY);
	const uint32_t bandY = bandIndex(localY, _shape.bandScaleY, _shape.bandOffsetY, _shape.bandMaxY, _shape.bandIndirectY, 0);
	const uint32_t bandX = bandIndex(localX, _shape.bandScaleX, _shape.bandOffsetX, _shape.bandMaxX, _shape.bandIndirectX, _tableX);

	// A constant cell: when the filter window (half a pixel each way on both rays) stays in it, no
	// curve can cross the window and both rays would find the cell's winding. The window's ends
	// are compared by band index or slot; slots are looked up only when they differ.
	if(_cellBase != 0) {
		const auto inCell = [&](slug_t local, slug_t scale, slug_t offset, uint32_t max, bool indirect, uint32_t tableTexel) {
			const slug_t index = local * scale + offset;
			const slug_t reach = 0.5f * scale / pixelsPerUnit;

			// A window wider than half a band (or slot) seldom fits: not worth the lookups.
			if(reach > 0.25f) return false;

			const auto lo = uint32_t(glm::clamp(index - reach, 0.0f, cv(max)));
			const auto hi = uint32_t(glm::clamp(index + reach, 0.0f, cv(max)));

			return lo == hi || (indirect && slotBand(lo, tableTexel) == slotBand(hi, tableTexel));
		};
		const bool inX = inCell(localX, _shape.bandScaleX, _shape.bandOffsetX, _shape.bandMaxX, _shape.bandIndirectX, _tableX);
		const bool inY = inCell(localY, _shape.bandScaleY, _shape.bandOffsetY, _shape.bandMaxY, _shape.bandIndirectY, 0);
		const slug_t fill = inX && inY ? constantCell(bandX, bandY) : -1.0f;

		if(fill >= 0) return {fill, fill, fill, 0, 0, 0};
	}

	const auto curveTexel = [&](uint32_t ref) {
		const float* t = &_curveTexels[std::size_t(ref) * layout::CHANNELS];

		return vec4(t[0], t[1], t[2], t[3]);
	};

	const BandHeader h = header(bandY);

	for(uint32_t i = 0; i < h.count; i++) {
		const uint32_t ref = curveRef(h.offset, i);
		const vec4 p12 = curveTexel(ref) - vec4(at, at);
		const vec2 p3 = vec2(curveTexel(ref + 1)) - at;

		if(coverage::behindRay(glm::max(glm::max(p12.x, p12.z), p3.x), pixelsPerUnit)) break;

		coverage::addHorizontal(state, p12, p3, pixelsPerUnit);
		state.iters++;
	}

	const BandHeader v = header(_bandsY + bandX);

	for(uint32_t i = 0; i < v.count; i++) {
		const uint32_t ref = curveRef(v.offset, i);
		const vec4 p12 = curveTexel(ref) - vec4(at, at);
		const vec2 p3 = vec2(curveTexel(ref + 1)) - at;

		if(coverage::behindRay(glm::max(glm::max(p12.y, p12.w), p3.y), pixelsPerUnit)) break;

		coverage::addVertical(state, p12, p3, pixelsPerUnit);
		state.iters++;
	}

	return finish(state, _shape.fillRule == FillRule::EvenOdd);
}

Sample Sampler::renderSample(slug_t x, slug_t y, slug_t pixelsPerEm) const {
	slug_t lx = 0;
	slug_t ly = 0;

	_shape.toLocal(x, y, lx, ly);

	return renderLocal(lx, ly, pixelsPerEm * _shape.frameSize);
}

Sample Sampler::renderSampleBanded(slug_t x, slug_t y, slug_t pixelsPerEm) const {
	slug_t lx = 0;
	slug_t ly = 0;

	_shape.toLocal(x, y, lx, ly);

	return renderLocalBanded(lx, ly, pixelsPerEm * _shape.frameSize);
}

GridFrame Sampler::fitFrame(uint32_t width, uint32_t height) const {
	double x0 = _shape.bearingX;
	double y1 = _shape.bearingY;
	double w = _shape.width;
	double h = _shape.height;

	// A shape without a box (empty) still gets a valid frame: one em.
	if(!(w > 0) || !(h > 0)) {
		w = std::max(w, 1.0);
		h = std::max(h, 1.0);
	}

	const double ppem = std::min(double(width) / w, double(height) / h);

	return {x0 - (double(width) / ppem - w) * 0.5, y1 + (double(height) / ppem - h) * 0.5, ppem, width, height};
}

Grid Sampler::renderGrid(uint32_t width, uint32_t height, bool banded) const {
	return renderFrame(fitFrame(width, height), banded);
}

Grid Sampler::renderFrame(const GridFrame& frame, bool banded) const {
	Grid grid;

	grid.width = frame.width;
	grid.height = frame.height;
	grid.pixels.resize(std::size_t(frame.width) * frame.height);

	const slug_t ppu = cv(frame.pixelsPerEm * double(_shape.frameSize));

	for(uint32_t row = 0; row < frame.height; row++) {
		const double y = frame.top - (double(row) + 0.5) / frame.pixelsPerEm;

		for(uint32_t col = 0; col < frame.width; col++) {
			const double x = frame.left + (double(col) + 0.5) / frame.pixelsPerEm;
			slug_t lx = 0;
			slug_t ly = 0;

			_shape.toLocal(x, y, lx, ly);
			grid.at(row, col) = (banded ? renderLocalBanded(lx, ly, ppu) : renderLocal(lx, ly, ppu)).fill;
		}
	}

	return grid;
}

} // namespace slughorn::render
