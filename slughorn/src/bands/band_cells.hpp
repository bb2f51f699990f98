#pragma once

// The cells of a shape's band grid (FORMAT.md, "Cell table"): cell (bandX, bandY) is where
// vertical band bandX meets horizontal band bandY, the outer bands reaching on to infinity as
// the shader's clamp has them. A cell that no curve reaches has one winding number throughout,
// so its coverage is known when the atlas is built and a sample whose filter window stays inside
// it needs no curve at all. The builder classifies the cells; the band-block decoder checks a
// stored table with the same group and winding rules.

#include <cstdint>
#include <vector>

#include "bands/band_builder.hpp"
#include "slughorn/exact_coverage.hpp"
#include "slughorn/shape.hpp"

namespace slughorn {

// Two bits per cell in the table; the high bit is the coverage of a constant cell.
enum class CellState : uint8_t { Crossed = 0, Empty = 1, Full = 3 };

// The local coordinate of the center of `band` on `axis`, from the index mapping a file stores
// (scale, offset and, on an indirect axis, the slot table), so that the builder and the decoder
// sample a cell's winding at the same point; 0 where that is not finite (an axis of no extent).
double bandCenter(const AxisBands& axis, uint32_t band);

// The state of a constant cell whose center is at `x` on the line of `crossings` (the analytic
// crossings of the horizontal line through it by the curves of its row's list): the fill rule
// applied to the winding number, the sum of the directions of the crossings right of x.
CellState constantState(const std::vector<exact::Crossing>& crossings, double x, FillRule rule);

// Cells that share a side and that no curve reaches have the same winding number, so each
// 4-connected group of them needs it once.
class CellGroups {
public:
	// For each group of open cells (open[c] != 0, cell c = bandX * bandsY + bandY), in the order
	// of their first cells: calls groupState(bandX, bandY) of its first cell, then
	// assign(cell, state) for each of its cells. Leaves `open` all 0.
	template<typename GroupState, typename Assign>
	void forEachGroup(std::vector<uint8_t>& open, uint32_t bandsX, uint32_t bandsY, GroupState groupState, Assign assign);

private:
	std::vector<std::size_t> _group;
};

class CellClassifier {
public:
	// Sets cells[bandX * bandsY + bandY] for every cell of `bands` (built from `localCurves`)
	// and returns how many are constant (Empty or Full).
	uint32_t classify(const Curves& localCurves, const ShapeBands& bands, FillRule rule, std::vector<CellState>& cells);

private:
	std::vector<exact::Crossing> _crossings;
	// Per cell: open (1) until its winding is known.
	std::vector<uint8_t> _open;
	CellGroups _groups;
};

template<typename GroupState, typename Assign>
void CellGroups::forEachGroup(std::vector<uint8_t>& open, uint32_t bandsX, uint32_t bandsY, GroupState groupState, Assign assign) {
	for(std::size_t first = 0; first < open.size(); first++) {
		if(!open[first]) continue;

		const CellState state = groupState(static_cast<uint32_t>(first / bandsY), static_cast<uint32_t>(first % bandsY));

		open[first] = 0;
		_group.assign(1, first);

		while(!_group.empty()) {
			const std::size_t cell = _group.back();
			const auto cx = static_cast<uint32_t>(cell / bandsY);
			const auto cy = static_cast<uint32_t>(cell % bandsY);
			const auto visit = [&](std::size_t next) {
				if(open[next]) {
					open[next] = 0;
					_group.push_back(next);
				}
			};

			_group.pop_back();
			assign(cell, state);

			if(cy > 0) visit(cell - 1);
			if(cy + 1 < bandsY) visit(cell + 1);
			if(cx > 0) visit(cell - bandsY);
			if(cx + 1 < bandsX) visit(cell + bandsY);
		}
	}
}

} // namespace slughorn
