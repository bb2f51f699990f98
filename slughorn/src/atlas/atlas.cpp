#include "slughorn/atlas.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>

#include "bands/band_block.hpp"
#include "bands/band_builder.hpp"
#include "atlas/curve_texels.hpp"
#include "atlas/gradient_ramp.hpp"
#include "slughorn/detail/parallel_chunks.hpp"
#include "atlas/shape_packer.hpp"
#include "slughorn/detail/texture_layout.hpp"

namespace slughorn {

namespace {

// The largest float <= v (and the smallest >= v): boxes rounded outward never cut a curve.
slug_t floatBelow(double v) {
	slug_t f = cv(v);

	if(double(f) > v) f = std::nextafter(f, -std::numeric_limits<slug_t>::infinity());

	return f;
}

slug_t floatAbove(double v) {
	slug_t f = cv(v);

	if(double(f) < v) f = std::nextafter(f, std::numeric_limits<slug_t>::infinity());

	return f;
}

// Subtracts (dx, dy) from every curve point, rounding each result once.
Curves shifted(const Curves& curves, double dx, double dy) {
	Curves out;

	out.reserve(curves.size());

	for(const Curve& c : curves) {
		out.push_back({cv(double(c.x1) - dx), cv(double(c.y1) - dy), cv(double(c.x2) - dx),
			cv(double(c.y2) - dy), cv(double(c.x3) - dx), cv(double(c.y3) - dy)});
	}

	return out;
}

std::string describe(const Key& key) {
	return "'" + key.str() + "'";
}

// Checks splits for one axis: finite values strictly inside (0, 1).
void validateSplits(const Key& key, const char* axis, const std::vector<slug_t>& splits) {
	for(slug_t s : splits) {
		if(!std::isfinite(s) || s <= 0 || s >= 1) {
			std::ostringstream why;

			why << "Atlas::addShape: shape " << describe(key) << " has split" << axis << " " << s
				<< ", outside (0, 1)";

			throw std::invalid_argument(why.str());
		}
	}
}

// Makes `bytes` hold `total` bytes: the chunks' bytes (`chunkBytes` of each) back to back from
// byte `at` (<= bytes.size()), over what is there and on past the end, then zeros. Each new
// byte is written once (no zero fill under a copy), and the one allocation comes before any
// change. Into a texture with nothing built, the first chunk's buffer is moved, not copied.
void writeTexels(std::vector<uint8_t>& bytes, std::size_t at, std::size_t total, std::vector<PackedChunk>& chunks,
	std::vector<uint8_t> PackedChunk::*chunkBytes) {
	std::size_t first = 0;

	if(bytes.empty()) {
		std::vector<uint8_t>& moved = chunks.front().*chunkBytes;

		moved.reserve(total);
		bytes = std::move(moved);
		at = bytes.size();
		first = 1;
	}

	bytes.reserve(total);

	for(std::size_t c = first; c < chunks.size(); c++) {
		const std::vector<uint8_t>& data = chunks[c].*chunkBytes;
		const std::size_t over = std::min(data.size(), bytes.size() - at);

		if(over > 0) std::memcpy(bytes.data() + at, data.data(), over);

		bytes.insert(bytes.end(), data.begin() + std::ptrdiff_t(over), data.end());
		at += data.size();
	}

	bytes.resize(total, 0);
}

// The first of the chunks' shapes (counted over all chunks) whose texels, starting at `start`
// and ending where the next shape's start (the last one's at `texels`), reach past `capacity`.
std::size_t firstPastCapacity(const std::vector<PackedChunk>& chunks, uint32_t ShapePlacement::*start, std::size_t texels, std::size_t capacity) {
	std::vector<std::size_t> ends;

	for(const PackedChunk& chunk : chunks)
		for(const ShapePlacement& placement : chunk.placements) ends.push_back(placement.*start);

	if(!ends.empty()) ends.erase(ends.begin());

	ends.push_back(texels);

	return std::size_t(std::find_if(ends.begin(), ends.end(), [&](std::size_t end) { return end > capacity; }) - ends.begin());
}

// [begin, end), or the empty Range when they are equal.
Atlas::Range range(std::size_t begin, std::size_t end) {
	return begin == end ? Atlas::Range{} : Atlas::Range{static_cast<uint32_t>(begin), static_cast<uint32_t>(end)};
}

// addShape's line for a key already present.
std::string alreadyPresent(const Key& key) {
	return "Atlas::addShape: shape " + describe(key) + " is already present; the new one is skipped";
}

// Band texels to make room for per curve: the DejaVu atlases use 3.2 (charmap) to 3.7 (ASCII).
// Curve texels are at most 2 per curve (one per curve and one per contour run).
constexpr std::size_t BAND_TEXELS_PER_CURVE = 4;

// Shape index bounds of contiguous chunks with about equal curve counts (chunkBounds).
std::vector<std::size_t> shapeChunkBounds(std::span<const Shape> shapes) {
	return chunkBounds(shapes.size(), [&](std::size_t s) { return shapes[s].curves.size(); }, MIN_CURVES_PER_THREAD);
}

} // namespace

Atlas::Atlas(uint32_t width): _width(width) {
	if(width < 16 || width > MAX_TEXTURE_WIDTH || (width & (width - 1)) != 0) {
		throw std::invalid_argument("slughorn::Atlas: width " + std::to_string(width) +
			" must be a power of two in [16, " + std::to_string(MAX_TEXTURE_WIDTH) + "]");
	}
}

void Atlas::log(int level, const std::string& message) const {
	if(_log) _log(level, message);
}

struct Atlas::CheckedShape {
	Shape shape;
	Transform transform;
	BandRequest bands;
	// Splits that snap together (logged when stored).
	bool mergedSplits = false;
};

Atlas::CheckedShape Atlas::check(const Key& key, ShapeInfo info) {
	// A sum of floats cannot overflow a double, so it is finite exactly when every coordinate is;
	// only then is each curve looked at, for the message.
	double sum = 0;

	for(const Curve& c : info.curves) sum += double(c.x1) + double(c.y1) + double(c.x2) + double(c.y2) + double(c.x3) + double(c.y3);

	for(std::size_t i = 0; !std::isfinite(sum) && i < info.curves.size(); i++) {
		if(!isFinite(info.curves[i])) {
			throw std::invalid_argument("Atlas::addShape: shape " + describe(key) + " curve " + std::to_string(i) +
				" has a non-finite coordinate");
		}
	}

	validateSplits(key, "X", info.splitsX);
	validateSplits(key, "Y", info.splitsY);

	if(info.numBandsX > MAX_BANDS || info.numBandsY > MAX_BANDS) {
		throw std::invalid_argument("Atlas::addShape: shape " + describe(key) + " asks for more than " +
			std::to_string(MAX_BANDS) + " bands on an axis");
	}

	if(!std::isfinite(info.advance) || !std::isfinite(info.bearingX) || !std::isfinite(info.bearingY) ||
		!std::isfinite(info.width) || !std::isfinite(info.height) || !std::isfinite(info.origin.x) ||
		!std::isfinite(info.origin.y)) {
		throw std::invalid_argument("Atlas::addShape: shape " + describe(key) + " has a non-finite metric or origin");
	}

	CheckedShape checked;
	Shape& shape = checked.shape;
	Transform& transform = checked.transform;
	CurveExtent stored = exactExtent(info.curves);

	shape.key = key;
	shape.advance = info.advance;
	shape.fillRule = info.fillRule;

	if(info.autoMetrics) {
		transform = info.origin.resolve(stored);
		shape.curves = shifted(info.curves, double(transform.x), double(transform.y));
		stored = exactExtent(shape.curves);
	}

	else shape.curves = std::move(info.curves);

	const bool givenMetrics = !info.autoMetrics && (info.width != 0 || info.height != 0);

	if(givenMetrics) {
		shape.bearingX = info.bearingX;
		shape.bearingY = info.bearingY;
		shape.width = info.width;
		shape.height = info.height;
	}

	else if(!shape.curves.empty()) {
		shape.bearingX = floatBelow(stored.minX);
		shape.bearingY = floatAbove(stored.maxY);
		shape.width = floatAbove(stored.maxX - double(shape.bearingX));
		shape.height = floatAbove(double(shape.bearingY) - stored.minY);
	}

	shape.originX = transform.x;
	shape.originY = transform.y;

	// The local frame: the exact extent, largest side 1.
	if(!shape.curves.empty()) {
		shape.frameX = floatBelow(stored.minX);
		shape.frameY = floatBelow(stored.minY);

		const double size = std::max(stored.maxX - double(shape.frameX), stored.maxY - double(shape.frameY));

		shape.frameSize = size > 0 ? floatAbove(size) : 1;
	}

	shape.splitsX = info.splitsX;
	shape.splitsY = info.splitsY;

	for(const auto* splits : {&info.splitsX, &info.splitsY})
		if(splits->size() != snapSplits(*splits).size()) checked.mergedSplits = true;

	checked.bands = {info.numBandsX, info.numBandsY};

	return checked;
}

Transform Atlas::store(CheckedShape checked) {
	Shape& shape = checked.shape;

	if(checked.mergedSplits) {
		log(LOG_NOTICE, "Atlas::addShape: shape " + describe(shape.key) +
			": splits that snap to an edge or to the same 1/32 slot are merged");
	}

	shape.index = static_cast<uint32_t>(_shapes.size());
	_shapeIndex.emplace(shape.key, _shapes.size());
	_shapes.push_back(std::move(shape));
	_bandRequests.push_back(checked.bands);

	return checked.transform;
}

std::optional<Transform> Atlas::addShape(const Key& key, ShapeInfo info) {
	if(_shapeIndex.count(key)) {
		log(LOG_NOTICE, alreadyPresent(key));
		return std::nullopt;
	}

	return store(check(key, std::move(info)));
}

std::vector<std::optional<Transform>> Atlas::addShapes(std::vector<std::pair<Key, ShapeInfo>> entries) {
	std::size_t curves = 0;

	for(const auto& entry : entries) curves += entry.second.curves.size();

	// Checked ahead, each in its own slot; a shape already present is skipped unchecked, as
	// addShape skips it (one repeated within the batch is checked, then skipped below).
	std::vector<std::optional<CheckedShape>> checked(entries.size());
	std::vector<std::exception_ptr> failures(entries.size());
	const std::size_t chunks = chunkCount(curves, MIN_CURVES_PER_THREAD);

	runChunks(chunks, [&](std::size_t c) {
		const auto [begin, end] = chunkRange(entries.size(), chunks, c);

		for(std::size_t i = begin; i < end; i++) {
			if(_shapeIndex.count(entries[i].first)) continue;

			try {
				checked[i] = check(entries[i].first, std::move(entries[i].second));
			} catch(...) {
				failures[i] = std::current_exception();
			}
		}
	});

	std::vector<std::optional<Transform>> results;

	results.reserve(entries.size());

	// A batch larger than what is stored (a charmap's thousands of shapes) gets its room up front,
	// so the index is not rehashed nor the shapes moved while it is stored on this one thread;
	// growth stays geometric for one shape at a time.
	if(entries.size() > _shapes.size()) {
		_shapes.reserve(_shapes.size() + entries.size());
		_bandRequests.reserve(_bandRequests.size() + entries.size());
		_shapeIndex.reserve(_shapeIndex.size() + entries.size());
	}

	for(std::size_t i = 0; i < entries.size(); i++) {
		const Key& key = entries[i].first;

		if(_shapeIndex.count(key)) {
			log(LOG_NOTICE, alreadyPresent(key));
			results.push_back(std::nullopt);
			continue;
		}

		if(failures[i]) std::rethrow_exception(failures[i]);

		results.push_back(store(std::move(*checked[i])));
	}

	return results;
}

bool Atlas::addComposite(const Key& key, CompositeShape composite) {
	if(_composites.count(key)) {
		log(LOG_NOTICE, "Atlas::addComposite: composite " + describe(key) + " is already present; the new one is skipped");
		return false;
	}

	_compositeKeys.push_back(key);
	_composites.emplace(key, std::move(composite));

	return true;
}

uint32_t Atlas::addGradient(GradientInfo gradient) {
	const std::string problem = validateGradient(gradient);

	if(!problem.empty()) {
		throw std::invalid_argument("Atlas::addGradient: gradient " + std::to_string(_gradients.size() + 1) +
			" is unusable: " + problem);
	}

	_gradients.push_back(std::move(gradient));

	return static_cast<uint32_t>(_gradients.size());
}

const Shape* Atlas::getShape(const Key& key) const {
	const auto it = _shapeIndex.find(key);

	return it == _shapeIndex.end() ? nullptr : &_shapes[it->second];
}

Atlas::Contours Atlas::getShapeContours(const Key& key) const {
	const Shape* shape = getShape(key);

	return shape ? splitContours(shape->curves) : Contours{};
}

const CompositeShape* Atlas::getComposite(const Key& key) const {
	const auto it = _composites.find(key);

	return it == _composites.end() ? nullptr : &it->second;
}

bool Atlas::hasPendingChanges() const noexcept {
	return !_built || _shapes.size() > _builtShapes || _compositeKeys.size() > _builtComposites || _gradients.size() > _builtGradients;
}

void Atlas::setMaxTextureHeight(uint32_t rows) {
	const uint32_t built = std::max({_textures.curveTexture.height, _textures.bandTexture.height, _textures.gradientTexture.height});

	if(rows < 1 || rows > MAX_TEXTURE_HEIGHT || rows < built) {
		throw std::invalid_argument("Atlas::setMaxTextureHeight: " + std::to_string(rows) + " rows must be in [" +
			std::to_string(std::max(1u, built)) + ", " + std::to_string(MAX_TEXTURE_HEIGHT) + "]" +
			(built > 1 ? " (the built textures have " + std::to_string(built) + ")" : ""));
	}

	_maxTextureHeight = rows;
}

const Atlas::Textures& Atlas::build() {
	try {
		buildPending();
	} catch(const std::length_error& error) {
		discardPending();
		throw std::length_error(std::string(error.what()) + " (what was added since the last build() is removed again)");
	} catch(...) {
		discardPending();
		throw;
	}

	return _textures;
}

void Atlas::discardPending() {
	for(std::size_t s = _builtShapes; s < _shapes.size(); s++) _shapeIndex.erase(_shapes[s].key);
	for(std::size_t c = _builtComposites; c < _compositeKeys.size(); c++) _composites.erase(_compositeKeys[c]);

	_shapes.resize(_builtShapes);
	_bandRequests.clear();
	_compositeKeys.resize(_builtComposites);
	_gradients.resize(_builtGradients);
}

void Atlas::buildPending() {
	const uint32_t shift = layout::widthShift(_width);
	const std::span<const Shape> pending(_shapes.data() + _builtShapes, _shapes.size() - _builtShapes);
	const std::vector<std::size_t> bounds = shapeChunkBounds(pending);
	std::vector<PackedChunk> chunks(bounds.size() - 1);

	runChunks(chunks.size(), [&](std::size_t c) {
		ShapePacker packer;
		// Room up front: a buffer that grows copies itself at each doubling, and a large one
		// touches fresh pages each time. The first chunk's buffers become the textures of an
		// atlas with nothing built, so they get room for every chunk; pages never written cost
		// nothing.
		const std::size_t from = c == 0 && _builtShapes == 0 ? 0 : bounds[c];
		const std::size_t to = c == 0 && _builtShapes == 0 ? pending.size() : bounds[c + 1];
		std::size_t curves = 0;

		for(std::size_t s = from; s < to; s++) curves += pending[s].curves.size();

		chunks[c].curveBytes.reserve((2 * curves + _width) * CURVE_TEXEL_BYTES);
		chunks[c].bandBytes.reserve((BAND_TEXELS_PER_CURVE * curves + _width) * layout::CHANNELS * 2);

		for(std::size_t s = bounds[c]; s < bounds[c + 1]; s++)
			packer.pack(pending[s], _bandRequests[s].numBandsX, _bandRequests[s].numBandsY, chunks[c]);
	});

	// The chunks in order after what is built: each chunk's texels follow the previous one's.
	PackingStats stats = _stats;
	const std::size_t builtCurveTexels = stats.curveTexels;
	const std::size_t builtBandTexels = stats.bandTexels;
	std::size_t curveTexels = builtCurveTexels;
	std::size_t bandTexels = builtBandTexels;

	for(PackedChunk& chunk : chunks) {
		for(ShapePlacement& placement : chunk.placements) {
			placement.curveStart += static_cast<uint32_t>(curveTexels);
			placement.bandStart += static_cast<uint32_t>(bandTexels);
		}

		curveTexels += chunk.curveBytes.size() / CURVE_TEXEL_BYTES;
		bandTexels += chunk.bandBytes.size() / (layout::CHANNELS * 2);
	}

	// Whole rows; at least one so every texture is valid to upload, and never fewer than built. A
	// texture past the cap names the first shape that does not fit.
	const auto rows = [&](std::size_t texels, const TextureData& built, const char* what, uint32_t ShapePlacement::*start) {
		const std::size_t height = std::max<std::size_t>({1, (texels + _width - 1) >> shift, built.height});

		if(height <= _maxTextureHeight) return static_cast<uint32_t>(height);

		const std::size_t first = firstPastCapacity(chunks, start, texels, std::size_t(_maxTextureHeight) << shift);

		throw std::length_error("Atlas::build: shape " + describe(pending[first].key) + " does not fit: the " + what +
			" texture would need " + std::to_string(height) + " rows at width " + std::to_string(_width) + ", more than " +
			std::to_string(_maxTextureHeight) + "; use a wider atlas or a second one");
	};

	const uint32_t curveHeight = rows(curveTexels, _textures.curveTexture, "curve", &ShapePlacement::curveStart);
	const uint32_t bandHeight = rows(bandTexels, _textures.bandTexture, "band", &ShapePlacement::bandStart);

	if(_gradients.size() > _maxTextureHeight) {
		throw std::length_error("Atlas::build: gradient " + std::to_string(_maxTextureHeight + 1) + " does not fit: the gradient texture has at most " +
			std::to_string(_maxTextureHeight) + " rows");
	}

	// Nothing can fail from here on: the textures grow in place.
	for(const PackedChunk& chunk : chunks) addShapeCounters(stats, chunk.stats);

	stats.shapes = static_cast<uint32_t>(_shapes.size());
	stats.composites = static_cast<uint32_t>(_composites.size());
	stats.gradients = static_cast<uint32_t>(_gradients.size());
	stats.textureWidth = _width;
	stats.curveTexels = static_cast<uint32_t>(curveTexels);
	stats.bandTexels = static_cast<uint32_t>(bandTexels);
	stats.curveTextureHeight = curveHeight;
	stats.bandTextureHeight = bandHeight;

	BuildChanges changes;
	const auto changedRows = [&](std::size_t builtTexels, std::size_t texels, uint32_t height) {
		if(!_built) return range(0, height);

		return texels > builtTexels ? range(builtTexels >> shift, height) : Range{};
	};

	changes.curveRows = changedRows(builtCurveTexels, curveTexels, curveHeight);
	changes.bandRows = changedRows(builtBandTexels, bandTexels, bandHeight);
	changes.shapes = range(_builtShapes, _shapes.size());
	changes.gradients = range(_builtGradients, _gradients.size());
	changes.gradientRows = changes.gradients;

	Textures& textures = _textures;

	textures.curveTexture.width = textures.bandTexture.width = _width;
	textures.curveTexture.format = TextureFormat::RGBA32F;
	textures.bandTexture.format = TextureFormat::RGBA16UI;
	textures.curveTexture.height = curveHeight;
	textures.bandTexture.height = bandHeight;
	writeTexels(textures.curveTexture.bytes, builtCurveTexels * CURVE_TEXEL_BYTES, std::size_t(_width) * curveHeight * CURVE_TEXEL_BYTES,
		chunks, &PackedChunk::curveBytes);
	writeTexels(textures.bandTexture.bytes, builtBandTexels * layout::CHANNELS * 2, std::size_t(_width) * bandHeight * layout::CHANNELS * 2,
		chunks, &PackedChunk::bandBytes);

	textures.gradientTexture.width = GRADIENT_RAMP_WIDTH;
	textures.gradientTexture.height = static_cast<uint32_t>(_gradients.size());
	textures.gradientTexture.format = TextureFormat::RGBA8;

	for(std::size_t g = _builtGradients; g < _gradients.size(); g++) appendGradientRamp(_gradients[g], textures.gradientTexture.bytes);

	// Everything is packed: only now do the new shapes get their GPU fields.
	for(std::size_t c = 0; c < chunks.size(); c++) {
		for(std::size_t s = bounds[c]; s < bounds[c + 1]; s++) {
			Shape& shape = _shapes[_builtShapes + s];
			ShapePlacement& placement = chunks[c].placements[s - bounds[c]];

			shape.curveTexX = placement.curveStart & (_width - 1);
			shape.curveTexY = placement.curveStart >> shift;
			shape.bandTexX = placement.bandStart & (_width - 1);
			shape.bandTexY = placement.bandStart >> shift;
			shape.bandMaxX = placement.bandMaxX;
			shape.bandMaxY = placement.bandMaxY;
			shape.bandScaleX = placement.bandScaleX;
			shape.bandScaleY = placement.bandScaleY;
			shape.bandOffsetX = placement.bandOffsetX;
			shape.bandOffsetY = placement.bandOffsetY;
			shape.bandIndirectX = placement.bandIndirectX;
			shape.bandIndirectY = placement.bandIndirectY;
			shape.bandCells = placement.bandCells;
			shape.windingOverlaps = placement.windingOverlaps;
			shape.splitsX = std::move(placement.splitsX);
			shape.splitsY = std::move(placement.splitsY);
		}
	}

	_stats = stats;
	_changes = changes;
	_bandRequests.clear();
	_builtShapes = _shapes.size();
	_builtComposites = _compositeKeys.size();
	_builtGradients = _gradients.size();
	_built = true;
}

Atlas Atlas::restore(BuiltParts parts) {
	Atlas atlas(parts.width);
	const auto fail = [](const std::string& what) { throw std::invalid_argument("Atlas::restore: " + what); };
	const auto checkTexture = [&](const TextureData& t, TextureFormat format, uint32_t width, const char* name) {
		const std::string problem = textureProblem(t, format, name);

		if(!problem.empty()) fail(problem);
		if(t.width != width) fail(std::string("the ") + name + " texture is " + std::to_string(t.width) + " wide, not " + std::to_string(width));
	};

	checkTexture(parts.textures.curveTexture, TextureFormat::RGBA32F, parts.width, "curve");
	checkTexture(parts.textures.bandTexture, TextureFormat::RGBA16UI, parts.width, "band");
	checkTexture(parts.textures.gradientTexture, TextureFormat::RGBA8, GRADIENT_RAMP_WIDTH, "gradient");

	if(parts.textures.curveTexture.height == 0 || parts.textures.curveTexture.height > MAX_TEXTURE_HEIGHT ||
		parts.textures.bandTexture.height == 0 || parts.textures.bandTexture.height > MAX_TEXTURE_HEIGHT)
		fail("texture heights must be in [1, " + std::to_string(MAX_TEXTURE_HEIGHT) + "]");

	if(parts.textures.gradientTexture.height != parts.gradients.size())
		fail("the gradient texture has " + std::to_string(parts.textures.gradientTexture.height) + " rows for " +
			std::to_string(parts.gradients.size()) + " gradients");

	// Named only when something fails: a read restores thousands of good shapes.
	const auto name = [](const Shape& shape) { return "shape " + describe(shape.key); };

	atlas._shapeIndex.reserve(parts.shapes.size());

	for(std::size_t i = 0; i < parts.shapes.size(); i++) {
		const Shape& shape = parts.shapes[i];

		if(shape.index != i) fail(name(shape) + " has index " + std::to_string(shape.index) + " at position " + std::to_string(i));
		if(!atlas._shapeIndex.emplace(shape.key, i).second) fail(name(shape) + " appears twice");
	}

	// Each shape's curves and band block, the most of a read's time, chunk by chunk in parallel:
	// a chunk stops at its first bad shape, and runChunks rethrows the lowest chunk's error, so
	// the first bad shape is named whatever the CPU count. Then where the texels end.
	const std::vector<std::size_t> bounds = shapeChunkBounds(parts.shapes);
	std::vector<std::pair<std::size_t, std::size_t>> ends(bounds.size() - 1, {0, 0});

	runChunks(ends.size(), [&](std::size_t c) {
		for(std::size_t i = bounds[c]; i < bounds[c + 1]; i++) {
			const Shape& shape = parts.shapes[i];

			for(const Curve& curve : shape.curves)
				if(!isFinite(curve)) fail(name(shape) + " has a non-finite curve");

			try {
				const BandBlockLayout block = decodeBandBlock(shape, parts.textures.curveTexture, parts.textures.bandTexture,
					parts.checkCellTables ? CellTables::Check : CellTables::Trust);

				ends[c].first = std::max(ends[c].first, block.curveBase + block.curveTexels);
				ends[c].second = std::max(ends[c].second, block.blockBase + block.texels);
			} catch(const BandBlockError& error) {
				throw BandBlockError(shape, error.field(), error.problem(), "Atlas::restore");
			}
		}
	});

	std::size_t curveEnd = 0;
	std::size_t bandEnd = 0;

	for(const auto& [curve, band] : ends) {
		curveEnd = std::max(curveEnd, curve);
		bandEnd = std::max(bandEnd, band);
	}

	// Where build() appends next: the counters, unless some shape's texels reach past them.
	const auto appendAt = [&](uint32_t counted, std::size_t used, const TextureData& texture, const char* name) {
		if(counted > std::size_t(texture.width) * texture.height)
			fail(std::string("packing stats count ") + std::to_string(counted) + " " + name + " texels; the " + name + " texture holds " +
				std::to_string(std::size_t(texture.width) * texture.height));

		return static_cast<uint32_t>(std::max<std::size_t>(counted, used));
	};

	parts.stats.curveTexels = appendAt(parts.stats.curveTexels, curveEnd, parts.textures.curveTexture, "curve");
	parts.stats.bandTexels = appendAt(parts.stats.bandTexels, bandEnd, parts.textures.bandTexture, "band");

	for(std::size_t i = 0; i < parts.gradients.size(); i++) {
		const std::string problem = validateGradient(parts.gradients[i]);

		if(!problem.empty()) fail("gradient " + std::to_string(i + 1) + " is unusable: " + problem);
	}

	for(auto& [key, composite] : parts.composites) {
		if(atlas._composites.count(key)) fail("composite " + describe(key) + " appears twice");

		atlas._compositeKeys.push_back(key);
		atlas._composites.emplace(key, std::move(composite));
	}

	atlas._shapes = std::move(parts.shapes);
	atlas._gradients = std::move(parts.gradients);
	atlas._textures = std::move(parts.textures);
	atlas._stats = parts.stats;
	atlas._builtShapes = atlas._shapes.size();
	atlas._builtComposites = atlas._compositeKeys.size();
	atlas._builtGradients = atlas._gradients.size();
	atlas._built = true;

	return atlas;
}

} // namespace slughorn
