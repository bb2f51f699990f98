#include "band_cells.hpp"

#include <algorithm>

namespace slughorn {

uint32_t CellClassifier::classify(const Curves& localCurves, const ShapeBands& bands, FillRule rule, std::vector<CellState>& cells) {
	const uint32_t bandsX = bands.x.count;
	const uint32_t bandsY = bands.y.count;

	cells.assign(std::size_t(bandsX) * bandsY, CellState::Empty);

	if(localCurves.empty()) return 0;

	// A cell that a curve's extent reaches (margin included, as for the band lists) is crossed.
	for(std::size_t i = 0; i < localCurves.size(); i++) {
		const auto [firstX, lastX] = bands.vertical.reach[i];
		const auto [firstY, lastY] = bands.horizontal.reach[i];

		for(uint32_t bx = firstX; bx <= lastX && firstY <= lastY; bx++) {
			for(uint32_t by = firstY; by <= lastY; by++) cells[std::size_t(bx) * bandsY + by] = CellState::Crossed;
		}
	}

	uint32_t constant = 0;

	// The winding of the other cells, row by row (skipping rows whose cells are all crossed): a
	// horizontal line through the row crosses only curves of that row's list (a curve along the
	// line adds nothing), and the winding at a cell is the sum of the crossings to its right.
	for(uint32_t by = 0; by < bandsY; by++) {
		bool open = false;

		for(uint32_t bx = 0; bx < bandsX && !open; bx++) open = cells[std::size_t(bx) * bandsY + by] != CellState::Crossed;

		if(!open) continue;

		const double y = 0.5 * (bands.y.lower[by] + bands.y.upper[by]);

		_crossings.clear();

		for(const uint32_t curve : bands.horizontal.band(by)) exact::appendCrossings(localCurves[curve], y, _crossings);

		std::sort(_crossings.begin(), _crossings.end(), [](const exact::Crossing& a, const exact::Crossing& b) { return a.x < b.x; });

		std::size_t right = _crossings.size();
		int winding = 0;

		for(uint32_t bx = bandsX; bx-- > 0;) {
			const double x = 0.5 * (bands.x.lower[bx] + bands.x.upper[bx]);

			while(right > 0 && _crossings[right - 1].x > x) winding += _crossings[--right].direction;

			CellState& cell = cells[std::size_t(bx) * bandsY + by];

			if(cell == CellState::Crossed) continue;

			const bool filled = rule == FillRule::EvenOdd ? (winding & 1) != 0 : winding != 0;

			cell = filled ? CellState::Full : CellState::Empty;
			constant++;
		}
	}

	return constant;
}

} // namespace slughorn
