#include "bands/band_cells.hpp"

namespace slughorn {

uint32_t CellClassifier::classify(const Curves& localCurves, const ShapeBands& bands, FillRule rule, std::vector<CellState>& cells) {
	const uint32_t bandsX = bands.x.count;
	const uint32_t bandsY = bands.y.count;

	cells.assign(std::size_t(bandsX) * bandsY, CellState::Crossed);

	if(localCurves.empty()) return 0;

	// A cell that a curve's extent reaches (margin included, as for the band lists) is crossed;
	// the others are open until their winding is known.
	_open.assign(cells.size(), 1);

	for(std::size_t i = 0; i < localCurves.size(); i++) {
		const auto [firstX, lastX] = bands.vertical.reach[i];
		const auto [firstY, lastY] = bands.horizontal.reach[i];

		for(uint32_t bx = firstX; bx <= lastX && firstY <= lastY; bx++) {
			for(uint32_t by = firstY; by <= lastY; by++) _open[std::size_t(bx) * bandsY + by] = 0;
		}
	}

	uint32_t constant = 0;

	// Open cells that share a side share their winding (no curve separates them), so each
	// 4-connected group needs one: from the analytic crossings of a horizontal line through the
	// first cell's center (only curves of its row's list can cross it; one along it adds nothing),
	// the sum of those to the right of the center.
	for(std::size_t first = 0; first < cells.size(); first++) {
		if(!_open[first]) continue;

		const auto bx = static_cast<uint32_t>(first / bandsY);
		const auto by = static_cast<uint32_t>(first % bandsY);
		const double x = 0.5 * (bands.x.lower[bx] + bands.x.upper[bx]);
		const double y = 0.5 * (bands.y.lower[by] + bands.y.upper[by]);

		_crossings.clear();

		for(const uint32_t curve : bands.horizontal.band(by)) exact::appendCrossings(localCurves[curve], y, _crossings);

		int winding = 0;

		for(const exact::Crossing& c : _crossings) winding += c.x > x ? c.direction : 0;

		const bool filled = rule == FillRule::EvenOdd ? (winding & 1) != 0 : winding != 0;
		const CellState state = filled ? CellState::Full : CellState::Empty;

		_open[first] = 0;
		_group.assign(1, first);

		while(!_group.empty()) {
			const std::size_t cell = _group.back();
			const auto cx = static_cast<uint32_t>(cell / bandsY);
			const auto cy = static_cast<uint32_t>(cell % bandsY);
			const auto visit = [&](std::size_t next) {
				if(_open[next]) {
					_open[next] = 0;
					_group.push_back(next);
				}
			};

			_group.pop_back();
			cells[cell] = state;
			constant++;

			if(cy > 0) visit(cell - 1);
			if(cy + 1 < bandsY) visit(cell + 1);
			if(cx > 0) visit(cell - bandsY);
			if(cx + 1 < bandsX) visit(cell + bandsY);
		}
	}

	return constant;
}

} // namespace slughorn
