#include "slughorn/render.hpp"

#include <algorithm>
#include <cstring>
#include <set>
#include <stdexcept>
#include <tuple>

#include "bands/band_block.hpp"
#include "render/coverage_math.hpp"
#include "slughorn/detail/texture_layout.hpp"

namespace slughorn::render {

namespace {

using coverage::vec2;
using coverage::vec4;

// Both rays' coverage under the fill rule, combined.
Sample finish(const coverage::RayState& state, bool evenOdd) {
	const float xcov = coverage::rayCoverage(state.x, evenOdd);
	const float ycov = coverage::rayCoverage(state.y, evenOdd);

	return {coverage::combine(xcov, ycov, state), xcov, ycov, state.x.wgt, state.y.wgt, state.iters};
}

// The end of a list's walk: its first curve more than half a pixel behind the ray (every later
// one is too). On the curves' precomputed maxima: rounding is monotonic, so max(p) - at is
// exactly the shader's max(p - at).
uint32_t walkEnd(const slug_t* reach, uint32_t begin, uint32_t end, slug_t at, slug_t ppu) {
	while(begin != end && !coverage::behindRay(reach[begin] - at, ppu)) begin++;

	return begin;
}

// Both rays through the curves [h, hEnd) of a horizontal list and [v, vEnd) of a vertical one,
// as the shader walks them. `Keep` is Shape::windingOverlaps as a constant: most shapes have
// none, and their loops then carry no crossing slots. Flattened: every call inlined, so that the
// constant reaches the slot code.
template <bool Keep>
[[gnu::flatten]] Sample listCoverage(const Curve* h, const Curve* hEnd, const Curve* v, const Curve* vEnd, vec2 at, slug_t ppu, bool evenOdd) {
	coverage::RayState state;

	state.keep = Keep;
	state.iters = uint32_t((hEnd - h) + (vEnd - v));

	for(; h != hEnd; h++) coverage::addHorizontal(state, vec4(h->x1, h->y1, h->x2, h->y2) - vec4(at, at), vec2(h->x3, h->y3) - at, ppu);

	for(; v != vEnd; v++) coverage::addVertical(state, vec4(v->x1, v->y1, v->x2, v->y2) - vec4(at, at), vec2(v->x3, v->y3) - at, ppu);

	return finish(state, evenOdd);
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
	BandBlockLayout block;

	try {
		for(const auto& [texture, format, name] : {std::tuple{&curveTexture, Atlas::TextureFormat::RGBA32F, "curve"},
				std::tuple{&bandTexture, Atlas::TextureFormat::RGBA16UI, "band"}}) {
			const std::string problem = textureProblem(*texture, format, name);

			if(!problem.empty()) throw BandBlockError(shape, "", problem);
		}

		block = decodeBandBlock(shape, curveTexture, bandTexture);
	} catch(const BandBlockError& error) {
		throw std::runtime_error("render::decode: " + std::string(error.what()));
	}

	Sampler sampler;

	sampler._shape = shape;
	sampler._tableX = block.tableX;
	sampler._headerBase = block.headerBase;
	sampler._bandsY = block.bandsY;
	sampler._cellBase = block.cellBase;
	sampler._bands.resize(std::size_t(block.texels) * layout::CHANNELS);

	for(std::size_t i = 0; i < sampler._bands.size(); i++) sampler._bands[i] = readU16(bandTexture.bytes, block.blockBase * layout::CHANNELS + i);

	// A reference names the texel of (p1, p2); p3 is the next texel's first two channels.
	const auto curveAt = [&](uint32_t ref) {
		float t[6];

		std::memcpy(t, curveTexture.bytes.data() + (block.curveBase + ref) * 16, sizeof t);

		return Curve{t[0], t[1], t[2], t[3], t[4], t[5]};
	};
	std::set<uint32_t> refs;

	sampler._listStart.push_back(0);

	for(uint32_t h = 0; h < block.bandsY + block.bandsX; h++) {
		const Sampler::BandHeader list = sampler.header(h);

		for(uint32_t i = 0; i < list.count; i++) {
			const uint32_t ref = sampler.curveRef(list.offset, i);
			const Curve c = curveAt(ref);

			refs.insert(ref);
			sampler._listCurves.push_back(c);
			sampler._listReach.push_back(h < block.bandsY ? glm::max(glm::max(c.x1, c.x2), c.x3) : glm::max(glm::max(c.y1, c.y2), c.y3));
		}

		sampler._listStart.push_back(uint32_t(sampler._listCurves.size()));
	}

	for(uint32_t ref : refs) sampler._curves.push_back(curveAt(ref));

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

	const bool evenOdd = _shape.fillRule == FillRule::EvenOdd;
	const Curve* const list = _listCurves.data();
	const uint32_t h = _listStart[bandY];
	const uint32_t v = _listStart[_bandsY + bandX];
	const uint32_t hEnd = walkEnd(_listReach.data(), h, _listStart[bandY + 1], localX, pixelsPerUnit);
	const uint32_t vEnd = walkEnd(_listReach.data(), v, _listStart[_bandsY + bandX + 1], localY, pixelsPerUnit);

	return _shape.windingOverlaps ? listCoverage<true>(list + h, list + hEnd, list + v, list + vEnd, vec2(localX, localY), pixelsPerUnit, evenOdd) :
		listCoverage<false>(list + h, list + hEnd, list + v, list + vEnd, vec2(localX, localY), pixelsPerUnit, evenOdd);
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
