#pragma once

// Packs one shape's curve texels and band block (FORMAT.md). Every position a packed shape
// stores is relative to its own start, so consecutive shapes can be packed in independent
// chunks (one per thread) whose textures are simply concatenated.

#include <cstdint>
#include <vector>

#include "bands/band_builder.hpp"
#include "bands/band_cells.hpp"
#include "core/winding_overlaps.hpp"
#include "slughorn/atlas.hpp"

namespace slughorn {

// The GPU fields of a packed Shape, applied once the whole atlas is packed.
struct ShapePlacement {
	// First curve texel and first band texel, relative to the chunk.
	uint32_t curveStart = 0;
	uint32_t bandStart = 0;
	uint32_t bandMaxX = 0;
	uint32_t bandMaxY = 0;
	slug_t bandScaleX = 0;
	slug_t bandScaleY = 0;
	slug_t bandOffsetX = 0;
	slug_t bandOffsetY = 0;
	bool bandIndirectX = false;
	bool bandIndirectY = false;
	bool bandCells = false;
	bool windingOverlaps = false;
	std::vector<slug_t> splitsX;
	std::vector<slug_t> splitsY;
};

// Consecutive shapes packed together: their texels in order and one placement per shape.
struct PackedChunk {
	std::vector<uint8_t> curveBytes;    // RGBA32F texels
	std::vector<uint8_t> bandBytes;     // RGBA16UI texels (little-endian channels)
	std::vector<ShapePlacement> placements;
	// The per-shape counters (contour runs, curves, bands, lists, ...); the rest stay 0.
	Atlas::PackingStats stats;
};

// Adds a chunk's per-shape counters to `total`.
void addShapeCounters(Atlas::PackingStats& total, const Atlas::PackingStats& chunk);

// Packs shape after shape, keeping its buffers between shapes; one packer per thread.
class ShapePacker {
public:
	// Appends `shape` to `chunk`. Throws std::length_error naming the shape when it exceeds a
	// per-shape layout limit (curve texels, band texels, 16-bit list counts and offsets).
	void pack(const Shape& shape, uint32_t numBandsX, uint32_t numBandsY, PackedChunk& chunk);

private:
	void packCurves(const Shape& shape, PackedChunk& chunk);
	// Returns whether the block has a cell table.
	bool packBandBlock(const Shape& shape, const ShapeBands& bands, PackedChunk& chunk);
	uint32_t placeList(const Shape& shape, std::span<const uint32_t> list, PackedChunk& chunk);

	// A list stored in the current band block, found again by hash for sharing.
	struct StoredList {
		uint64_t hash;
		std::span<const uint32_t> curves;
		uint32_t offset;
	};

	// One band header of the current block: list length and offset.
	struct BandHeader {
		uint32_t count;
		uint32_t offset;
	};

	Curves _local;
	std::vector<uint32_t> _curveRef;
	WindingOverlapTest _overlapTest;
	BandBuilder _bandBuilder;
	CellClassifier _cellClassifier;
	std::vector<StoredList> _stored;
	// Hash table over _stored: indices, NO_LIST where empty.
	std::vector<uint32_t> _slots;
	std::vector<BandHeader> _headers;
	// The current block's channels before they are appended to the chunk.
	std::vector<uint16_t> _block;
	// Texels of the current block laid out so far.
	uint32_t _blockTexels = 0;
};

} // namespace slughorn
