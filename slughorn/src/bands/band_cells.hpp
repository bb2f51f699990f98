#pragma once

// The cells of a shape's band grid (FORMAT.md, "Cell table"): cell (bandX, bandY) is where
// vertical band bandX meets horizontal band bandY, the outer bands reaching on to infinity as
// the shader's clamp has them. A cell that no curve reaches has one winding number throughout,
// so its coverage is known when the atlas is built and a sample whose filter window stays inside
// it needs no curve at all. Cells that share a side and that no curve reaches share their
// winding number, so each 4-connected group of them has one state, taken from the winding number
// at the centers of its group starts (CellMask::starts). The builder classifies the cells with
// these rules; the band-block decoder checks a stored table with the same ones.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "bands/band_builder.hpp"
#include "slughorn/shape.hpp"

namespace slughorn {

// Two bits per cell in the table; the high bit is the coverage of a constant cell.
enum class CellState : uint8_t { Crossed = 0, Empty = 1, Full = 3 };

// The local coordinate of the center of `band` on `axis`, from the index mapping a file stores
// (scale, offset and, on an indirect axis, the slot table); 0 where that is not finite (an axis
// of no extent).
double bandCenter(const AxisBands& axis, uint32_t band);

// Cells of a band grid as bits, one mask per column: bit bandY of column bandX.
class CellMask {
public:
	static constexpr uint32_t WORD_BITS = 64;

	// bandsX x bandsY cells, all clear.
	void reset(uint32_t bandsX, uint32_t bandsY);

	// Sets bands firstY..lastY of columns firstX..lastX; sets band bandY of column bandX.
	void setRect(uint32_t firstX, uint32_t lastX, uint32_t firstY, uint32_t lastY);
	void set(uint32_t bandX, uint32_t bandY) { _bits[std::size_t(bandX) * _words + bandY / WORD_BITS] |= uint64_t(1) << (bandY % WORD_BITS); }
	void clear(uint32_t bandX, uint32_t bandY) { _bits[std::size_t(bandX) * _words + bandY / WORD_BITS] &= ~(uint64_t(1) << (bandY % WORD_BITS)); }

	// Words per column of `bandsY` bands.
	static constexpr uint32_t wordsFor(uint32_t bandsY) { return (bandsY + WORD_BITS - 1) / WORD_BITS; }

	// Sets the clear cells and clears the set ones.
	void invert();

	uint32_t bandsX() const noexcept { return _bandsX; }
	uint32_t bandsY() const noexcept { return _bandsY; }
	uint32_t words() const noexcept { return _words; }
	std::span<uint64_t> column(uint32_t bandX) noexcept { return {_bits.data() + std::size_t(bandX) * _words, _words}; }
	std::span<const uint64_t> column(uint32_t bandX) const noexcept { return {_bits.data() + std::size_t(bandX) * _words, _words}; }

	bool test(uint32_t bandX, uint32_t bandY) const noexcept { return (_bits[std::size_t(bandX) * _words + bandY / WORD_BITS] >> (bandY % WORD_BITS)) & 1; }

	// The set cells whose lower (bandY - 1) and left (bandX - 1) neighbours are clear: every
	// 4-connected group of set cells has at least one, its first cell in cell order among them.
	void starts(CellMask& out) const;

	// Word `word` of column bandX holding at bit b the cell below band b (b - 1), or above it.
	uint64_t below(uint32_t bandX, uint32_t word) const noexcept {
		const uint64_t* words = _bits.data() + std::size_t(bandX) * _words;

		return words[word] << 1 | (word > 0 ? words[word - 1] >> (WORD_BITS - 1) : 0);
	}

	uint64_t above(uint32_t bandX, uint32_t word) const noexcept {
		const uint64_t* words = _bits.data() + std::size_t(bandX) * _words;

		return words[word] >> 1 | (word + 1 < _words ? words[word + 1] << (WORD_BITS - 1) : 0);
	}

private:
	uint32_t _bandsX = 0;
	uint32_t _bandsY = 0;
	uint32_t _words = 0;
	std::vector<uint64_t> _bits;
};

// A vertical run of cells: column x, bands first..last.
struct CellRun {
	uint32_t x = 0;
	uint32_t first = 0;
	uint32_t last = 0;
};

// The 4-connected groups of a mask's cells, found from their vertical runs (runs of neighbouring
// columns that overlap join), so the cost grows with the runs, not the cells.
class CellGroups {
public:
	// Groups the set cells of `cells`.
	void build(const CellMask& cells);

	// The runs, by column and then band; the group of each (numbered in that order).
	const std::vector<CellRun>& runs() const noexcept { return _runs; }
	uint32_t groupOf(std::size_t run) const noexcept { return _group[run]; }
	uint32_t groupCount() const noexcept { return _groups; }

private:
	uint32_t root(uint32_t run);

	std::vector<CellRun> _runs;
	std::vector<uint32_t> _columnStart;
	std::vector<uint32_t> _parent;
	std::vector<uint32_t> _group;
	uint32_t _groups = 0;
};

// The part of a curve of a row's list in the winding number at the center (x, y) of a cell of
// that row that no curve reaches: such a curve lies wholly left or right of the cell, and one
// right of it adds its net crossings of the line at y (+1 rising, -1 falling; an end at y counts
// as above), which its ends alone give. No roots to solve: a closed contour right of the point
// adds 0, one around it +-1, like the analytic crossings.
inline int windingPart(const Curve& c, double x, double y) {
	return double(c.x1) > x ? int(double(c.y3) >= y) - int(double(c.y1) >= y) : 0;
}

// The state of a constant cell of winding number `winding`.
inline CellState constantState(int winding, FillRule rule) {
	const bool filled = rule == FillRule::EvenOdd ? (winding & 1) != 0 : winding != 0;

	return filled ? CellState::Full : CellState::Empty;
}

// Classifies the cells of a shape's band grid into two masks: the constant cells, and the
// constant cells of coverage 1.
class CellClassifier {
public:
	// Classifies every cell of `bands` (built from `localCurves`); true when some cell is
	// constant. Each cell that no curve reaches gets the state of the winding number at its
	// center; when some neighbouring constant cells then disagree (only open contours do that),
	// a group is constant only when the winding numbers at its starts agree, and takes theirs.
	bool classify(const Curves& localCurves, const ShapeBands& bands, FillRule rule);

	// The cell table (FORMAT.md): cell bandX * bandsY + bandY in bits 2k, 2k + 1 of the channels
	// (k = the cell's index), CELLS_PER_CHANNEL cells per channel; `table` is zero-filled and holds
	// every cell's channel.
	void writeTable(uint16_t* table) const;

private:
	// Returns whether some cell stays constant.
	bool groupStates();

	CellMask _constant;
	CellMask _full;
	CellMask _starts;
	CellGroups _groups;
	// Per curve of a row's list that crosses the row's center line: its first vertical band
	// (the winding number left of it includes its part) and its part.
	std::vector<std::pair<uint32_t, int>> _steps;
	// Per group: its state, Crossed until a start gives it one, or when its starts disagree.
	std::vector<CellState> _states;
	std::vector<uint8_t> _disagree;
};

} // namespace slughorn
