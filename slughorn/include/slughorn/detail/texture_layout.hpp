#pragma once

// The atlas texture layout shared by the packer (Atlas::build), the decoders (render.cpp, the
// file readers) and osgSlug's shader records; slughorn/FORMAT.md describes it in full and
// shaders/ mirror it.

#include <cstdint>

namespace slughorn::layout {

// RGBA channels per texel in both textures.
inline constexpr uint32_t CHANNELS = 4;

// Band texture: two band headers (count, offset) per texel.
inline constexpr uint32_t HEADERS_PER_TEXEL = 2;

// Band texture: four 16-bit curve references per texel.
inline constexpr uint32_t REFS_PER_TEXEL = 4;

// Band texture: one 32-slot indirection table = 32 u16 band indices = 8 texels.
inline constexpr uint32_t INDIRECTION_SLOTS = 32;
inline constexpr uint32_t INDIRECTION_TEXELS = INDIRECTION_SLOTS / CHANNELS;

// Texels before the band headers of a block: the Y table then the X table, each only if used.
constexpr uint32_t headerStart(bool indirectX, bool indirectY) {
	return (indirectY ? INDIRECTION_TEXELS : 0) + (indirectX ? INDIRECTION_TEXELS : 0);
}

// Texels holding `bandCount` headers.
constexpr uint32_t headerTexels(uint32_t bandCount) {
	return (bandCount + HEADERS_PER_TEXEL - 1) / HEADERS_PER_TEXEL;
}

// The texel of a block's X table: after the Y table when that is used.
constexpr uint32_t tableXStart(bool indirectY) {
	return indirectY ? INDIRECTION_TEXELS : 0;
}

// An axis' band count: bandMax + 1, or on an indirect axis its table's last slot + 1 (the table
// at block texel `tableTexel`). `blockChannel(texel, channel)` reads a u16 of the block.
template <class BlockChannel>
uint32_t bandCount(bool indirect, uint32_t bandMax, uint32_t tableTexel, BlockChannel&& blockChannel) {
	return indirect ? uint32_t(blockChannel(tableTexel + INDIRECTION_TEXELS - 1, CHANNELS - 1)) + 1 : bandMax + 1;
}

// The texel of a block's cell table: after the tables and all headers.
constexpr uint32_t cellTableStart(bool indirectX, bool indirectY, uint32_t bandsX, uint32_t bandsY) {
	return headerStart(indirectX, indirectY) + headerTexels(bandsX + bandsY);
}

// Band texture: the cell table's 2-bit states, 8 per channel, 32 per texel.
inline constexpr uint32_t CELLS_PER_CHANNEL = 8;
inline constexpr uint32_t CELLS_PER_TEXEL = CELLS_PER_CHANNEL * CHANNELS;

// Texels holding the states of `cellCount` cells.
constexpr uint32_t cellTexels(uint32_t cellCount) {
	return (cellCount + CELLS_PER_TEXEL - 1) / CELLS_PER_TEXEL;
}

// log2 of a power-of-two texture width.
constexpr uint32_t widthShift(uint32_t width) {
	uint32_t shift = 0;

	while((1u << shift) < width) shift++;

	return shift;
}

} // namespace slughorn::layout
