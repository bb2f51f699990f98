#include "atlas/shape_packer.hpp"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

#include "atlas/curve_texels.hpp"
#include "slughorn/detail/texture_layout.hpp"

namespace slughorn {

namespace {

// Largest count or offset a 16-bit band header holds.
constexpr std::size_t MAX_HEADER_VALUE = 0xFFFF;

// Bytes of an RGBA16UI texel.
constexpr std::size_t BAND_TEXEL_BYTES = layout::CHANNELS * 2;

// An empty slot of the stored-list table.
constexpr uint32_t NO_LIST = ~uint32_t(0);

std::string describe(const Key& key) {
	return "'" + key.str() + "'";
}

uint16_t u16(uint32_t v) {
	return static_cast<uint16_t>(v);
}

// A list's length and three of its curves, mixed: lists of one shape rarely agree on all of
// them, and a match is compared in full anyway, so hashing every index would not pay.
uint64_t listHash(std::span<const uint32_t> list) {
	const uint64_t key = uint64_t(list.size()) << 48 ^ uint64_t(list.front()) << 32 ^ uint64_t(list[list.size() / 2]) << 16 ^ list.back();

	return (key * 0x9E3779B97F4A7C15ull) >> 32;
}

} // namespace

// Curve texture: the shape's local curves in runs (curve_texels.hpp).
void ShapePacker::packCurves(const Shape& shape, PackedChunk& chunk) {
	shape.toLocal(_local);

	const uint32_t runs = curveRunCount(_local);
	const std::size_t texels = _local.size() + runs;

	if(texels > Atlas::MAX_SHAPE_CURVE_TEXELS) {
		throw std::length_error("Atlas::build: shape " + describe(shape.key) + " needs " + std::to_string(texels) +
			" curve texels; a shape may use at most " + std::to_string(Atlas::MAX_SHAPE_CURVE_TEXELS));
	}

	appendCurveTexels(_local, runs, chunk.curveBytes, &_curveRef);
	chunk.stats.contourRuns += runs;
	chunk.stats.curves += static_cast<uint32_t>(_local.size());
}

// Gives a band's list its place in the current block (texel-aligned, after the lists placed
// before it) unless an identical list has one; returns its offset from the block start (0 for
// an empty list).
uint32_t ShapePacker::placeList(const Shape& shape, std::span<const uint32_t> list, PackedChunk& chunk) {
	if(list.empty()) return 0;

	const uint64_t hash = listHash(list);
	const std::size_t mask = _slots.size() - 1;
	std::size_t slot = hash & mask;

	// Open addressing over the stored lists (the table has room for every band's list).
	for(; _slots[slot] != NO_LIST; slot = (slot + 1) & mask) {
		const StoredList& stored = _stored[_slots[slot]];

		if(stored.hash == hash && std::equal(list.begin(), list.end(), stored.curves.begin(), stored.curves.end())) {
			chunk.stats.sharedBandLists++;
			return stored.offset;
		}
	}

	const uint32_t offset = _blockTexels;

	if(list.size() > MAX_HEADER_VALUE || offset > MAX_HEADER_VALUE) {
		throw std::length_error("Atlas::build: shape " + describe(shape.key) +
			" has a band list beyond the 16-bit count/offset limit (" + std::to_string(list.size()) +
			" curves at texel " + std::to_string(offset) + ")");
	}

	_blockTexels += static_cast<uint32_t>((list.size() + layout::REFS_PER_TEXEL - 1) / layout::REFS_PER_TEXEL);
	chunk.stats.bandListEntries += static_cast<uint32_t>(list.size());
	_slots[slot] = static_cast<uint32_t>(_stored.size());
	_stored.push_back({hash, list, offset});

	return offset;
}

// The band block: indirection tables, headers, the cell table when some cell is constant, then
// the lists (FORMAT.md). The lists are placed first, so the block is sized once and written in
// one go.
bool ShapePacker::packBandBlock(const Shape& shape, const ShapeBands& bands, PackedChunk& chunk) {
	const uint32_t bandCount = bands.y.count + bands.x.count;
	const uint32_t headerBase = layout::headerStart(bands.x.indirect, bands.y.indirect);
	const uint32_t cellBase = headerBase + layout::headerTexels(bandCount);
	const bool constantCells = _cellClassifier.classify(_local, bands, shape.fillRule);
	const uint32_t cellTexels = constantCells ? layout::cellTexels(bands.x.count * bands.y.count) : 0;

	_stored.clear();
	_slots.assign(std::bit_ceil(std::size_t(2) * bandCount), NO_LIST);
	_headers.clear();
	_blockTexels = cellBase + cellTexels;

	for(const BandLists* lists : {&bands.horizontal, &bands.vertical}) {
		for(uint32_t band = 0; band < lists->bandCount(); band++) {
			const std::span<const uint32_t> list = lists->band(band);
			// Neighbouring bands often hold the same curves: that list is found without a hash.
			const bool repeated = band > 0 && !list.empty() && std::ranges::equal(list, lists->band(band - 1));

			if(repeated) chunk.stats.sharedBandLists++;

			_headers.push_back({static_cast<uint32_t>(list.size()), repeated ? _headers.back().offset : placeList(shape, list, chunk)});
		}
	}

	if(_blockTexels > Atlas::MAX_BAND_BLOCK_TEXELS) {
		throw std::length_error("Atlas::build: shape " + describe(shape.key) + " needs " + std::to_string(_blockTexels) +
			" band texels; a shape may use at most " + std::to_string(Atlas::MAX_BAND_BLOCK_TEXELS));
	}

	// The block is laid out in a buffer kept from shape to shape (cleared with a constant zero,
	// which compiles to a memset, unlike the chunk vector's value fill), then appended.
	const std::size_t channelCount = std::size_t(_blockTexels) * layout::CHANNELS;

	if(_block.size() < channelCount) _block.resize(channelCount);

	uint16_t* block = _block.data();
	uint32_t tableAt = 0;

	std::fill_n(block, channelCount, uint16_t{0});

	for(const AxisBands* axis : {&bands.y, &bands.x}) {
		if(!axis->indirect) continue;

		for(uint32_t slot = 0; slot < layout::INDIRECTION_SLOTS; slot++)
			block[tableAt * layout::CHANNELS + slot] = axis->slotToBand[slot];

		tableAt += layout::INDIRECTION_TEXELS;
		chunk.stats.indirectionTables++;
	}

	for(std::size_t h = 0; h < _headers.size(); h++) {
		uint16_t* header = block + (headerBase + h / layout::HEADERS_PER_TEXEL) * layout::CHANNELS +
			(h % layout::HEADERS_PER_TEXEL) * 2;

		header[0] = u16(_headers[h].count);
		header[1] = u16(_headers[h].offset);
	}

	if(cellTexels > 0) _cellClassifier.writeTable(block + std::size_t(cellBase) * layout::CHANNELS);

	for(const StoredList& stored : _stored) {
		uint16_t* refs = block + std::size_t(stored.offset) * layout::CHANNELS;

		for(std::size_t k = 0; k < stored.curves.size(); k++) refs[k] = u16(_curveRef[stored.curves[k]]);
	}

	// As texture bytes, so that a chunk's bytes can become the texture itself.
	if constexpr(std::endian::native == std::endian::little) {
		const auto* bytes = reinterpret_cast<const uint8_t*>(block);

		chunk.bandBytes.insert(chunk.bandBytes.end(), bytes, bytes + channelCount * 2);
	}

	else {
		for(std::size_t i = 0; i < channelCount; i++) {
			chunk.bandBytes.push_back(static_cast<uint8_t>(block[i] & 0xFF));
			chunk.bandBytes.push_back(static_cast<uint8_t>(block[i] >> 8));
		}
	}

	chunk.stats.bands += bandCount;
	chunk.stats.bandHeaderTexels += layout::headerTexels(bandCount);
	chunk.stats.axisParallelDropped += bands.axisParallelDropped;

	return cellTexels > 0;
}

void addShapeCounters(Atlas::PackingStats& total, const Atlas::PackingStats& chunk) {
	total.emptyShapes += chunk.emptyShapes;
	total.curves += chunk.curves;
	total.contourRuns += chunk.contourRuns;
	total.bands += chunk.bands;
	total.indirectionTables += chunk.indirectionTables;
	total.bandHeaderTexels += chunk.bandHeaderTexels;
	total.bandListEntries += chunk.bandListEntries;
	total.sharedBandLists += chunk.sharedBandLists;
	total.axisParallelDropped += chunk.axisParallelDropped;
}

void ShapePacker::pack(const Shape& shape, uint32_t numBandsX, uint32_t numBandsY, PackedChunk& chunk) {
	ShapePlacement placement;

	placement.curveStart = static_cast<uint32_t>(chunk.curveBytes.size() / CURVE_TEXEL_BYTES);
	placement.bandStart = static_cast<uint32_t>(chunk.bandBytes.size() / BAND_TEXEL_BYTES);

	packCurves(shape, chunk);

	const ShapeBands& bands = _bandBuilder.build(_local, {shape.splitsX, numBandsX}, {shape.splitsY, numBandsY});

	placement.windingOverlaps = _overlapTest.overlaps(_local, bands.extent);

	placement.bandCells = packBandBlock(shape, bands, chunk);

	placement.bandMaxX = (bands.x.indirect ? layout::INDIRECTION_SLOTS : bands.x.count) - 1;
	placement.bandMaxY = (bands.y.indirect ? layout::INDIRECTION_SLOTS : bands.y.count) - 1;
	placement.bandScaleX = bands.x.scale;
	placement.bandScaleY = bands.y.scale;
	placement.bandOffsetX = bands.x.offset;
	placement.bandOffsetY = bands.y.offset;
	placement.bandIndirectX = bands.x.indirect;
	placement.bandIndirectY = bands.y.indirect;
	placement.splitsX = bands.x.splits;
	placement.splitsY = bands.y.splits;
	chunk.placements.push_back(std::move(placement));

	if(shape.curves.empty()) chunk.stats.emptyShapes++;
}

} // namespace slughorn
