#include "bands/band_cells.hpp"

#include <algorithm>
#include <cmath>

namespace slughorn {

double bandCenter(const AxisBands& axis, uint32_t band) {
	// The band's range in index space (local * scale + offset): [band, band + 1) on a direct
	// axis, its slots on an indirect one.
	double lo = band;
	double hi = band + 1.0;

	if(axis.indirect) {
		uint32_t first = INDIRECTION_SLOT_COUNT;
		uint32_t last = 0;

		for(uint32_t slot = 0; slot < INDIRECTION_SLOT_COUNT; slot++) {
			if(axis.slotToBand[slot] != band) continue;

			first = std::min(first, slot);
			last = slot;
		}

		lo = first;
		hi = last + 1.0;
	}

	const double local = (0.5 * (lo + hi) - double(axis.offset)) / double(axis.scale);

	return std::isfinite(local) ? local : 0.0;
}

CellState constantState(const std::vector<exact::Crossing>& crossings, double x, FillRule rule) {
	int winding = 0;

	for(const exact::Crossing& c : crossings) winding += c.x > x ? c.direction : 0;

	const bool filled = rule == FillRule::EvenOdd ? (winding & 1) != 0 : winding != 0;

	return filled ? CellState::Full : CellState::Empty;
}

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

	// A group's winding from the horizontal line through its first cell's center: only curves of
	// that row's list can cross it (one along it adds nothing).
	const auto groupState = [&](uint32_t bx, uint32_t by) {
		const double y = bandCenter(bands.y, by);

		_crossings.clear();

		for(const uint32_t curve : bands.horizontal.band(by)) exact::appendCrossings(localCurves[curve], y, _crossings);

		return constantState(_crossings, bandCenter(bands.x, bx), rule);
	};

	_groups.forEachGroup(_open, bandsX, bandsY, groupState, [&](std::size_t cell, CellState state) {
		cells[cell] = state;
		constant++;
	});

	return constant;
}

} // namespace slughorn
