#include "slughorn/render.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <tuple>

#include "bands/band_block.hpp"
#include "render/coverage_math.hpp"
#include "render/exact_area_math.hpp"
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

// One band list as a ray walks it: its curves [begin, end) of `curves`, with their reach (the
// precomputed max(p) along the ray: rounding is monotonic, so max(p) - at is exactly the shader's
// max(p - at)), from `at` along the ray; `back`: from the list's end (RayWalk), `span` then the
// longest curve extent along the axis.
struct List {
	const Curve* curves;
	const slug_t* reach;
	uint32_t begin;
	uint32_t end;
	slug_t at;
	slug_t span;
	bool back;
};

// The shader's walk of a list (slug_walkList): `add` gets each curve in turn, with its reach
// relative to the sample (alongMax() of its coordinates there), until the first more than half
// a pixel behind the ray (every later one is too), or walking back, until the first whose reach
// less `span` is more than half a pixel ahead (every earlier one starts ahead too). Returns how
// many it got.
template <class Add>
[[gnu::always_inline]] inline uint32_t walkList(const List& l, slug_t ppu, Add add) {
	if(l.back) {
		uint32_t i = l.end;

		for(; i != l.begin; i--) {
			const slug_t along = l.reach[i - 1] - l.at;

			if(coverage::aheadOfRay(along, l.span, ppu)) break;

			add(l.curves[i - 1], along);
		}

		return l.end - i;
	}

	uint32_t i = l.begin;

	for(; i != l.end; i++) {
		const slug_t along = l.reach[i] - l.at;

		if(coverage::behindRay(along, ppu)) break;

		add(l.curves[i], along);
	}

	return i - l.begin;
}

// A curve of a band list that crosses the ray line of a frame's row (horizontal list) or
// column (vertical list): what addHorizontal() or addVertical() finds across that line, the
// same for every sample on it, and its roots.
struct LineCurve {
	const Curve* curve;
	coverage::Across q;
	vec2 t;
};

// The curves of one list solved across `line` (the local y of a row, x of a column; `vertical`:
// a vertical list), those that cross it, appended to `out`.
void solveLine(const Curve* begin, const Curve* end, slug_t line, bool vertical, std::vector<LineCurve>& out) {
	for(const Curve* c = begin; c != end; c++) {
		LineCurve s{c, vertical ? coverage::across(c->x1 - line, c->x2 - line, c->x3 - line) : coverage::across(c->y1 - line, c->y2 - line, c->y3 - line),
			vec2(0.0f)};

		if(s.q.code != 0u && coverage::solveRoots(s.q.a, s.q.b, s.q.c, s.q.code, s.t)) out.push_back(s);
	}
}

// A line's solved roots, for addCurve().
struct LineRoots {
	const LineCurve* s;

	bool operator()(vec2& t) const {
		t = s->t;

		return true;
	}
};

// Both rays through the curves their walks visit, in the order the shader visits them. With
// `solved`, the lists' crossing curves solved for the sample's row [hs, hsEnd) and column
// [vs, vsEnd): the others add nothing. `Keep` is Shape::windingOverlaps as a constant: most
// shapes have none, and their loops then carry no crossing slots. Flattened: every call
// inlined, so that the constant reaches the slot code.
template <bool Keep>
[[gnu::flatten]] Sample listCoverage(const List& h, const List& v, bool solved, const LineCurve* hs, const LineCurve* hsEnd, const LineCurve* vs, const LineCurve* vsEnd,
	vec2 at, slug_t ppu, bool evenOdd) {
	coverage::RayState state;

	state.keep = Keep;

	if(solved) {
		// The walks' last curves, from their counts: the solved ones up to there are visited.
		const uint32_t hn = walkList(h, ppu, [](const Curve&, slug_t) {});
		const uint32_t vn = walkList(v, ppu, [](const Curve&, slug_t) {});
		const auto horizontal = [&](const LineCurve* c) {
			const slug_t x1 = c->curve->x1 - at.x;
			const slug_t x2 = c->curve->x2 - at.x;
			const slug_t x3 = c->curve->x3 - at.x;

			coverage::addHorizontal(state, c->q, x1, x2, x3, coverage::alongMax(x1, x2, x3), ppu, h.back, LineRoots{c});
		};
		const auto vertical = [&](const LineCurve* c) {
			const slug_t y1 = c->curve->y1 - at.y;
			const slug_t y2 = c->curve->y2 - at.y;
			const slug_t y3 = c->curve->y3 - at.y;

			coverage::addVertical(state, c->q, y1, y2, y3, coverage::alongMax(y1, y2, y3), ppu, v.back, LineRoots{c});
		};

		state.iters = hn + vn;

		if(h.back) for(const Curve* first = h.curves + (h.end - hn); hsEnd != hs && (hsEnd - 1)->curve >= first; hsEnd--) horizontal(hsEnd - 1);

		else for(const Curve* last = h.curves + (h.begin + hn); hs != hsEnd && hs->curve < last; hs++) horizontal(hs);

		if(v.back) for(const Curve* first = v.curves + (v.end - vn); vsEnd != vs && (vsEnd - 1)->curve >= first; vsEnd--) vertical(vsEnd - 1);

		else for(const Curve* last = v.curves + (v.begin + vn); vs != vsEnd && vs->curve < last; vs++) vertical(vs);
	}

	else {
		state.iters = walkList(h, ppu, [&](const Curve& c, slug_t hi) {
			coverage::addHorizontal(state, vec4(c.x1, c.y1, c.x2, c.y2) - vec4(at, at), vec2(c.x3, c.y3) - at, hi, ppu, h.back);
		});
		state.iters += walkList(v, ppu, [&](const Curve& c, slug_t hi) {
			coverage::addVertical(state, vec4(c.x1, c.y1, c.x2, c.y2) - vec4(at, at), vec2(c.x3, c.y3) - at, hi, ppu, v.back);
		});
	}

	return finish(state, evenOdd);
}

// The exact mode's sample: the summed area (of either sign: the winding's, 0 or one common +-1).
Sample exactSample(slug_t area, uint32_t iters) {
	const slug_t fill = glm::min(coverage::absOf(area), 1.0f);

	return {fill, fill, fill, 0, 0, iters};
}

// One curve's term of the exact sum (exact_area_math.hpp): its points from `at`, times `scale`
// (pixels per unit, x negated for a list walked backwards).
slug_t exactTerm(const Curve& c, vec2 at, vec2 scale, slug_t ya, slug_t yb) {
	return exact_area::curveArea((vec2(c.x1, c.y1) - at) * scale, (vec2(c.x2, c.y2) - at) * scale, (vec2(c.x3, c.y3) - at) * scale, ya, yb);
}

uint16_t readU16(const std::vector<uint8_t>& bytes, std::size_t channel) {
	return static_cast<uint16_t>(bytes[2 * channel] | (bytes[2 * channel + 1] << 8));
}

} // namespace

Sampler decode(const Atlas& atlas, const Key& key) {
	if(!atlas.is_built()) throw std::logic_error("render::decode: the atlas is not built");

	const Shape* shape = atlas.getShape(key);

	if(!shape) throw std::out_of_range("render::decode: no shape '" + key.str() + "' in the atlas");
	if(shape->index >= atlas.builtShapeCount())
		throw std::logic_error("render::decode: shape '" + key.str() + "' was added after the atlas' last build()");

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
	// The referenced curves, each once, in texel order.
	std::vector<uint32_t> refs;

	sampler._listStart.push_back(0);

	for(uint32_t h = 0; h < block.bandsY + block.bandsX; h++) {
		const Sampler::BandHeader list = sampler.header(h);

		for(uint32_t i = 0; i < list.count; i++) {
			const uint32_t ref = sampler.curveRef(list.offset, i);
			const Curve c = curveAt(ref);

			refs.push_back(ref);
			sampler._listCurves.push_back(c);
			sampler._listReach.push_back(h < block.bandsY ? coverage::alongMax(c.x1, c.x2, c.x3) : coverage::alongMax(c.y1, c.y2, c.y3));
		}

		sampler._listStart.push_back(uint32_t(sampler._listCurves.size()));
	}

	std::sort(refs.begin(), refs.end());
	refs.erase(std::unique(refs.begin(), refs.end()), refs.end());

	for(uint32_t ref : refs) sampler._curves.push_back(curveAt(ref));

	sampler._walk = rayWalk(sampler._curves.data(), sampler._curves.size());

	return sampler;
}

// The per-sample helpers are inlined into the flattened sample bodies.
[[gnu::always_inline]] inline uint32_t Sampler::bandIndex(slug_t local, slug_t scale, slug_t offset, uint32_t max, bool indirect, uint32_t tableTexel) const {
	const uint32_t index = static_cast<uint32_t>(glm::clamp(local * scale + offset, 0.0f, cv(max)));

	return indirect ? slotBand(index, tableTexel) : index;
}

[[gnu::always_inline]] inline uint32_t Sampler::slotBand(uint32_t slot, uint32_t tableTexel) const {
	return _bands[tableTexel * layout::CHANNELS + slot];
}

Sampler::BandHeader Sampler::header(uint32_t index) const {
	const std::size_t at = (_headerBase + index / layout::HEADERS_PER_TEXEL) * layout::CHANNELS + (index % layout::HEADERS_PER_TEXEL) * 2;

	return {_bands[at], _bands[at + 1]};
}

[[gnu::always_inline]] inline slug_t Sampler::constantCell(uint32_t bandX, uint32_t bandY) const {
	const uint32_t cell = bandX * _bandsY + bandY;
	const uint32_t state = uint32_t(_bands[_cellBase * layout::CHANNELS + cell / layout::CELLS_PER_CHANNEL]) >> (cell % layout::CELLS_PER_CHANNEL * 2) & 3u;

	return state == 0 ? -1.0f : cv(state >> 1);
}

[[gnu::always_inline]] inline uint32_t Sampler::rowBand(uint32_t slot) const {
	return _shape.bandIndirectY ? slotBand(slot, 0) : slot;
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

		coverage::addHorizontal(state, p12, p3, coverage::alongMax(p12.x, p12.z, p3.x), pixelsPerUnit, false);
		coverage::addVertical(state, p12, p3, coverage::alongMax(p12.y, p12.w, p3.y), pixelsPerUnit, false);
		state.iters += 2;
	}

	return finish(state, _shape.fillRule == FillRule::EvenOdd);
}

struct Sampler::Line {
	uint32_t band = 0;
	bool inCell = false;
	bool solved = false; // in a frame: [begin, end) are the list's curves that cross the line
	const LineCurve* begin = nullptr;
	const LineCurve* end = nullptr;
};

// Inlined into both callers, where `vertical` is a constant.
[[gnu::always_inline]] inline Sampler::Line Sampler::line(slug_t local, slug_t pixelsPerUnit, bool vertical) const {
	const slug_t scale = vertical ? _shape.bandScaleX : _shape.bandScaleY;
	const slug_t offset = vertical ? _shape.bandOffsetX : _shape.bandOffsetY;
	const uint32_t max = vertical ? _shape.bandMaxX : _shape.bandMaxY;
	const bool indirect = vertical ? _shape.bandIndirectX : _shape.bandIndirectY;
	const uint32_t table = vertical ? _tableX : 0;
	Line l;

	l.band = bandIndex(local, scale, offset, max, indirect, table);

	// A constant cell: when the filter window (half a pixel each way on both rays) stays in it, no
	// curve can cross the window and both rays would find the cell's winding. The window's ends
	// are compared by band index or slot; slots are looked up only when they differ.
	if(_cellBase != 0) {
		const slug_t index = local * scale + offset;
		const slug_t reach = 0.5f * scale / pixelsPerUnit;

		// A window wider than half a band (or slot) seldom fits: not worth the lookups.
		if(reach > 0.25f) return l;

		const auto lo = uint32_t(glm::clamp(index - reach, 0.0f, cv(max)));
		const auto hi = uint32_t(glm::clamp(index + reach, 0.0f, cv(max)));

		l.inCell = lo == hi || (indirect && slotBand(lo, table) == slotBand(hi, table));
	}

	return l;
}

// Flattened: one body per sample, from the band lookups to the coverage.
[[gnu::flatten]] Sample Sampler::renderLocalBanded(slug_t localX, slug_t localY, slug_t pixelsPerUnit) const {
	if(_shape.empty()) return {};

	return bandedSample(localX, localY, pixelsPerUnit, line(localY, pixelsPerUnit, false), line(localX, pixelsPerUnit, true));
}

[[gnu::always_inline]] inline Sample Sampler::bandedSample(slug_t localX, slug_t localY, slug_t pixelsPerUnit, const Line& row, const Line& column) const {
	const slug_t fill = row.inCell && column.inCell ? constantCell(column.band, row.band) : -1.0f;

	if(fill >= 0) return {fill, fill, fill, 0, 0, 0};

	const bool evenOdd = _shape.fillRule == FillRule::EvenOdd;
	const auto list = [&](uint32_t band, slug_t at, slug_t split, slug_t span) {
		return List{_listCurves.data(), _listReach.data(), _listStart[band], _listStart[band + 1], at, span, at < split};
	};
	const List h = list(row.band, localX, _walk.splitX, _walk.spanX);
	const List v = list(_bandsY + column.band, localY, _walk.splitY, _walk.spanY);
	const bool solved = row.solved && column.solved;
	const vec2 at(localX, localY);

	return _shape.windingOverlaps ? listCoverage<true>(h, v, solved, row.begin, row.end, column.begin, column.end, at, pixelsPerUnit, evenOdd) :
		listCoverage<false>(h, v, solved, row.begin, row.end, column.begin, column.end, at, pixelsPerUnit, evenOdd);
}

// shaders/slug_exact_area.glsl's slug_exactCoverage: the pixel's rows cut by the horizontal
// bands (runs of slots of one band) they overlap, each band's list walked over its rows.
Sample Sampler::renderLocalExact(slug_t localX, slug_t localY, slug_t pixelsPerUnit, bool banded) const {
	if(_shape.windingOverlaps) return banded ? renderLocalBanded(localX, localY, pixelsPerUnit) : renderLocal(localX, localY, pixelsPerUnit);

	const vec2 at(localX, localY);

	if(!banded) {
		slug_t area = 0;

		for(const Curve& c : _curves) area += exactTerm(c, at, vec2(pixelsPerUnit), -0.5f, 0.5f);

		return exactSample(area, uint32_t(_curves.size()));
	}

	if(_shape.empty()) return {};

	const Line row = line(localY, pixelsPerUnit, false);
	const Line column = line(localX, pixelsPerUnit, true);
	const slug_t fill = row.inCell && column.inCell ? constantCell(column.band, row.band) : -1.0f;

	if(fill >= 0) return {fill, fill, fill, 0, 0, 0};

	const slug_t half = 0.5f / pixelsPerUnit;
	const auto slotOf = [&](slug_t y) { return static_cast<uint32_t>(glm::clamp(y * _shape.bandScaleY + _shape.bandOffsetY, 0.0f, cv(_shape.bandMaxY))); };
	const uint32_t last = slotOf(localY + half);
	const bool back = localX < _walk.splitX;
	const vec2 scale = vec2(back ? -pixelsPerUnit : pixelsPerUnit, pixelsPerUnit);
	slug_t area = 0;
	slug_t ya = -0.5f;
	uint32_t iters = 0;

	for(uint32_t slot = slotOf(localY - half); slot <= last;) {
		const uint32_t band = rowBand(slot);
		uint32_t end = slot;

		while(end < last && rowBand(end + 1) == band) end++;

		const slug_t yb = end == last ? 0.5f : ((cv(end + 1) - _shape.bandOffsetY) / _shape.bandScaleY - localY) * pixelsPerUnit;
		const List l{_listCurves.data(), _listReach.data(), _listStart[band], _listStart[band + 1], localX, _walk.spanX, back};
		slug_t bandArea = 0;

		iters += walkList(l, pixelsPerUnit, [&](const Curve& c, slug_t) { bandArea += exactTerm(c, at, scale, ya, yb); });
		area += back ? -bandArea : bandArea;
		ya = yb;
		slot = end + 1;
	}

	return exactSample(area, iters);
}

Sample Sampler::renderSampleExact(slug_t x, slug_t y, slug_t pixelsPerEm) const {
	slug_t lx = 0;
	slug_t ly = 0;

	_shape.toLocal(x, y, lx, ly);

	return renderLocalExact(lx, ly, pixelsPerEm * _shape.frameSize);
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

Grid Sampler::renderGrid(uint32_t width, uint32_t height, bool banded, Quality quality) const {
	return renderFrame(fitFrame(width, height), banded, quality);
}

Grid Sampler::renderFrame(const GridFrame& frame, bool banded, Quality quality) const {
	Grid grid;

	grid.width = frame.width;
	grid.height = frame.height;
	grid.pixels.resize(std::size_t(frame.width) * frame.height);

	const slug_t ppu = cv(frame.pixelsPerEm * double(_shape.frameSize));
	const auto pixelX = [&](uint32_t col) { return frame.left + (double(col) + 0.5) / frame.pixelsPerEm; };

	const auto pixelY = [&](uint32_t row) { return frame.top - (double(row) + 0.5) / frame.pixelsPerEm; };

	if(!banded || quality == Quality::Exact) {
		for(uint32_t row = 0; row < frame.height; row++) {
			for(uint32_t col = 0; col < frame.width; col++) {
				slug_t lx = 0;
				slug_t ly = 0;

				_shape.toLocal(pixelX(col), pixelY(row), lx, ly);
				grid.at(row, col) = quality == Quality::Exact ? renderLocalExact(lx, ly, ppu, banded).fill : renderLocal(lx, ly, ppu).fill;
			}
		}

		return grid;
	}

	// An empty shape covers nothing: the pixels stay 0.
	if(_shape.empty()) return grid;

	// toLocal maps each axis alone: a row's samples share the local y, so the horizontal band and
	// everything across its ray line, and a column's the local x and the vertical band. Both are
	// found, and the lists' roots solved, once per row and column, not per sample.
	std::vector<Line> columns(frame.width);
	std::vector<LineCurve> columnCurves;
	std::vector<std::size_t> columnStart(std::size_t(frame.width) + 1, 0);
	std::vector<slug_t> columnX(frame.width);
	std::vector<LineCurve> rowCurves;
	const auto solve = [&](Line& l, bool vertical, slug_t local, std::vector<LineCurve>& out) {
		l = line(local, ppu, vertical);

		const uint32_t list = vertical ? _bandsY + l.band : l.band;

		solveLine(_listCurves.data() + _listStart[list], _listCurves.data() + _listStart[list + 1], local, vertical, out);
		l.solved = true;
	};

	for(uint32_t col = 0; col < frame.width; col++) {
		slug_t ly = 0;

		_shape.toLocal(pixelX(col), frame.top, columnX[col], ly);
		solve(columns[col], true, columnX[col], columnCurves);
		columnStart[col + 1] = columnCurves.size();
	}

	for(uint32_t col = 0; col < frame.width; col++) {
		columns[col].begin = columnCurves.data() + columnStart[col];
		columns[col].end = columnCurves.data() + columnStart[col + 1];
	}

	for(uint32_t row = 0; row < frame.height; row++) {
		slug_t lx = 0;
		slug_t ly = 0;
		Line r;

		_shape.toLocal(frame.left, pixelY(row), lx, ly);
		rowCurves.clear();
		solve(r, false, ly, rowCurves);
		r.begin = rowCurves.data();
		r.end = rowCurves.data() + rowCurves.size();

		for(uint32_t col = 0; col < frame.width; col++) grid.at(row, col) = bandedSample(columnX[col], ly, ppu, r, columns[col]).fill;
	}

	return grid;
}

} // namespace slughorn::render
