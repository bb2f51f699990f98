#pragma once

// The cells of a shape's band grid (FORMAT.md, "Cell table"): cell (bandX, bandY) is where
// vertical band bandX meets horizontal band bandY, the outer bands reaching on to infinity as
// the shader's clamp has them. A cell that no curve reaches has one winding number throughout,
// so its coverage is known when the atlas is built and a sample whose filter window stays inside
// it needs no curve at all.

#include <cstdint>
#include <vector>

#include "bands/band_builder.hpp"
#include "slughorn/exact_coverage.hpp"
#include "slughorn/shape.hpp"

namespace slughorn {

// Two bits per cell in the table; the high bit is the coverage of a constant cell.
enum class CellState : uint8_t { Crossed = 0, Empty = 1, Full = 3 };

class CellClassifier {
public:
	// Sets cells[bandX * bandsY + bandY] for every cell of `bands` (built from `localCurves`)
	// and returns how many are constant (Empty or Full).
	uint32_t classify(const Curves& localCurves, const ShapeBands& bands, FillRule rule, std::vector<CellState>& cells);

private:
	std::vector<exact::Crossing> _crossings;
	// Per cell: open (1) until its winding is known; the cells of the group being filled.
	std::vector<uint8_t> _open;
	std::vector<std::size_t> _group;
};

} // namespace slughorn
