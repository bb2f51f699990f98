#pragma once

// A shape's band block (FORMAT.md, "Band texture") decoded from the textures and checked: the
// one decoder of the layout, used by the CPU renderer (render::decode) and Atlas::restore(),
// and so by the file readers. It checks, in one pass over the block, everything the renderers
// and shaders rely on: the frame, the band parameters, the positions, the indirection tables,
// every header and list (inside the texture and the block limit), every curve reference (inside
// the curve texture) and (unless told to trust it) the cell table against the lists.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "slughorn/atlas.hpp"

namespace slughorn {

// A shape whose fields disagree with the textures: the field at fault as files name it
// ("band_tex_x", "band_cells"; empty for the block as a whole) and what is wrong with it.
class BandBlockError : public std::invalid_argument {
public:
	// The message is "<context>: shape '<key>': <field>: <problem>" (context and field when given).
	BandBlockError(const Shape& shape, std::string field, std::string problem, const std::string& context = "");

	uint32_t shapeIndex() const noexcept { return _shapeIndex; }
	const std::string& field() const noexcept { return _field; }
	const std::string& problem() const noexcept { return _problem; }

private:
	uint32_t _shapeIndex;
	std::string _field;
	std::string _problem;
};

// Where the parts of a shape's band block lie, in texels from its start, and how far its curve
// references reach.
struct BandBlockLayout {
	std::size_t blockBase = 0;  // linear band texel of the block
	std::size_t curveBase = 0;  // linear curve texel of the shape's first curve
	uint32_t bandsX = 1;
	uint32_t bandsY = 1;
	uint32_t tableX = 0;        // the X indirection table (the Y table, when used, is at 0)
	uint32_t headerBase = 0;    // the first band header
	uint32_t cellBase = 0;      // the cell table; 0 when the shape has none
	uint32_t texels = 0;        // texels in use: tables, headers, cell table and every list
	uint32_t curveTexels = 0;   // curve texels the lists read: largest reference + 2 (0: none)
};

// What is wrong with `texture` as a texture of `format` (a power-of-two width, exactly width x
// height texels of bytes), naming it `name` ("band"); empty when nothing is.
std::string textureProblem(const Atlas::TextureData& texture, Atlas::TextureFormat format, const char* name);

// Whether decodeBandBlock checks a cell table against the band lists and curves (about half of
// a .slugb read) or only that it lies inside the block and holds no unknown state: a table is
// trusted only where its bytes are known to be the builder's (a file whose content digest matched).
enum class CellTables { Check, Trust };

// The layout of `shape`'s band block in textures that textureProblem() accepts. Throws
// BandBlockError for the first field that disagrees with them.
BandBlockLayout decodeBandBlock(const Shape& shape, const Atlas::TextureData& curveTexture, const Atlas::TextureData& bandTexture,
	CellTables cellTables = CellTables::Check);

} // namespace slughorn
