#include "bands/band_cells.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace slughorn {

namespace {

constexpr uint32_t WORD_BITS = CellMask::WORD_BITS;

} // namespace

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

void CellMask::reset(uint32_t bandsX, uint32_t bandsY) {
	_bandsX = bandsX;
	_bandsY = bandsY;
	_words = wordsFor(bandsY);
	_bits.assign(std::size_t(bandsX) * _words, 0);
}

void CellMask::setRect(uint32_t firstX, uint32_t lastX, uint32_t firstY, uint32_t lastY) {
	// Each word's mask once, then into every column (most rows fit one word).
	for(uint32_t w = firstY / WORD_BITS; w <= lastY / WORD_BITS; w++) {
		const uint32_t lo = std::max(firstY, w * WORD_BITS) - w * WORD_BITS;
		const uint32_t hi = std::min(lastY, w * WORD_BITS + WORD_BITS - 1) - w * WORD_BITS;
		const uint64_t mask = (~uint64_t(0) >> (WORD_BITS - 1 - hi)) & (~uint64_t(0) << lo);

		for(uint32_t x = firstX; x <= lastX; x++) _bits[std::size_t(x) * _words + w] |= mask;
	}
}

void CellMask::invert() {
	const uint32_t tail = _bandsY % WORD_BITS;

	for(uint32_t x = 0; x < _bandsX; x++) {
		std::span<uint64_t> words = column(x);

		for(uint64_t& w : words) w = ~w;

		if(tail != 0) words[_words - 1] &= ~uint64_t(0) >> (WORD_BITS - tail);
	}
}

void CellMask::starts(CellMask& out) const {
	out.reset(_bandsX, _bandsY);

	for(uint32_t x = 0; x < _bandsX; x++) {
		for(uint32_t w = 0; w < _words; w++)
			out.column(x)[w] = column(x)[w] & ~below(x, w) & (x > 0 ? ~column(x - 1)[w] : ~uint64_t(0));
	}
}

uint32_t CellGroups::root(uint32_t run) {
	while(_parent[run] != run) run = _parent[run] = _parent[_parent[run]];

	return run;
}

void CellGroups::build(const CellMask& cells) {
	_runs.clear();

	// The runs of each column, and where each column's runs start.
	_columnStart.resize(cells.bandsX() + 1);

	for(uint32_t x = 0; x < cells.bandsX(); x++) {
		const std::span<const uint64_t> words = cells.column(x);
		// A run reaching a word's top bit goes on into the next word when that starts set.
		bool open = false;

		_columnStart[x] = static_cast<uint32_t>(_runs.size());

		for(uint32_t w = 0; w < words.size(); w++) {
			uint64_t bits = words[w];

			while(bits != 0) {
				const auto first = uint32_t(std::countr_zero(bits));
				const auto length = uint32_t(std::countr_one(bits >> first));
				const uint32_t last = w * WORD_BITS + first + length - 1;

				if(open && first == 0) _runs.back().last = last;
				else _runs.push_back({x, w * WORD_BITS + first, last});

				open = first + length == WORD_BITS;
				bits = first + length == WORD_BITS ? 0 : bits & (~uint64_t(0) << (first + length));
			}

			if(words[w] == 0) open = false;
		}
	}

	_columnStart[cells.bandsX()] = static_cast<uint32_t>(_runs.size());
	_parent.resize(_runs.size());

	for(uint32_t r = 0; r < _runs.size(); r++) _parent[r] = r;

	// Overlapping runs of neighbouring columns join, the later one under the earlier one's root.
	for(uint32_t x = 0; x + 1 < cells.bandsX(); x++) {
		uint32_t a = _columnStart[x];
		uint32_t b = _columnStart[x + 1];

		while(a < _columnStart[x + 1] && b < _columnStart[x + 2]) {
			if(_runs[a].first <= _runs[b].last && _runs[b].first <= _runs[a].last) {
				const uint32_t ra = root(a);
				const uint32_t rb = root(b);

				_parent[std::max(ra, rb)] = std::min(ra, rb);
			}

			_runs[a].last < _runs[b].last ? a++ : b++;
		}
	}

	// Dense group numbers in run order; a group's root is its first run.
	_group.resize(_runs.size());
	_groups = 0;

	for(uint32_t r = 0; r < _runs.size(); r++) {
		const uint32_t top = root(r);

		_group[r] = top == r ? _groups++ : _group[top];
	}
}

bool CellClassifier::classify(const Curves& localCurves, const ShapeBands& bands, FillRule rule) {
	const uint32_t bandsX = bands.x.count;
	const uint32_t bandsY = bands.y.count;

	_constant.reset(bandsX, bandsY);
	_full.reset(bandsX, bandsY);

	if(localCurves.empty()) return false;

	// A cell that a curve's extent reaches (margin included, as for the band lists) is crossed;
	// the others are constant.
	for(std::size_t i = 0; i < localCurves.size(); i++) {
		const auto [firstX, lastX] = bands.vertical.reach[i];
		const auto [firstY, lastY] = bands.horizontal.reach[i];

		if(firstX <= lastX && firstY <= lastY) _constant.setRect(firstX, lastX, firstY, lastY);
	}

	_constant.invert();

	// The winding number at the center (x, y) of each constant cell of a row is the sum of
	// windingPart() over the row's list. A listed curve does not reach the cell, so it lies right
	// of the center exactly when its first vertical band is right of the cell's column: the
	// winding number is constant between those bands, and is found for all the row's cells at once.
	for(uint32_t by = 0; by < bandsY; by++) {
		const double y = bandCenter(bands.y, by);
		int winding = 0;

		_steps.clear();

		// Backwards: the list runs by descending right end, so the first bands come out nearly
		// ascending for the sort below.
		const std::span<const uint32_t> list = bands.horizontal.band(by);

		for(auto it = list.rbegin(); it != list.rend(); ++it) {
			const uint32_t i = *it;
			const Curve& c = localCurves[i];
			const int part = int(double(c.y3) >= y) - int(double(c.y1) >= y);

			if(part == 0) continue;

			winding += part;
			_steps.push_back({bands.vertical.reach[i].first, part});
		}

		// Few steps per row, nearly sorted: an insertion sort by column.
		for(std::size_t k = 1; k < _steps.size(); k++) {
			const std::pair<uint32_t, int> step = _steps[k];
			std::size_t j = k;

			for(; j > 0 && step.first < _steps[j - 1].first; j--) _steps[j] = _steps[j - 1];

			_steps[j] = step;
		}

		uint32_t from = 0;

		for(std::size_t k = 0; k <= _steps.size(); k++) {
			const uint32_t to = k < _steps.size() ? _steps[k].first : bandsX;

			// Crossed cells too; they are cleared below.
			if(constantState(winding, rule) == CellState::Full)
				for(uint32_t bx = from; bx < to; bx++) _full.set(bx, by);

			if(k < _steps.size()) winding -= _steps[k].second;

			from = to;
		}
	}

	for(uint32_t bx = 0; bx < bandsX; bx++)
		for(uint32_t w = 0; w < _constant.words(); w++) _full.column(bx)[w] &= _constant.column(bx)[w];

	// Neighbouring constant cells (a side in common) of different states: group them.
	uint64_t constant = 0;

	for(uint32_t bx = 0; bx < bandsX; bx++) {
		for(uint32_t w = 0; w < _constant.words(); w++) {
			const uint64_t open = _constant.column(bx)[w];
			const uint64_t full = _full.column(bx)[w];
			const uint64_t up = open & _constant.above(bx, w) & (full ^ _full.above(bx, w));
			const uint64_t right = bx + 1 < bandsX ? open & _constant.column(bx + 1)[w] & (full ^ _full.column(bx + 1)[w]) : 0;

			if(up != 0 || right != 0) return groupStates();

			constant |= open;
		}
	}

	return constant != 0;
}

// The general rule: each 4-connected group of constant cells takes the state of its starts, or
// is crossed when they disagree.
bool CellClassifier::groupStates() {
	_constant.starts(_starts);
	_groups.build(_constant);
	_states.assign(_groups.groupCount(), CellState::Crossed);
	_disagree.assign(_groups.groupCount(), 0);

	bool constant = false;

	// A start is the first cell of its run.
	for(std::size_t r = 0; r < _groups.runs().size(); r++) {
		const CellRun& run = _groups.runs()[r];

		if(!_starts.test(run.x, run.first)) continue;

		const CellState state = _full.test(run.x, run.first) ? CellState::Full : CellState::Empty;
		const uint32_t g = _groups.groupOf(r);

		if(_states[g] == CellState::Crossed) _states[g] = state;
		else if(_states[g] != state) _disagree[g] = 1;
	}

	for(std::size_t r = 0; r < _groups.runs().size(); r++) {
		const CellRun& run = _groups.runs()[r];
		const uint32_t g = _groups.groupOf(r);

		for(uint32_t by = run.first; by <= run.last; by++) {
			if(_disagree[g]) _constant.clear(run.x, by);

			if(!_disagree[g] && _states[g] == CellState::Full) _full.set(run.x, by);
			else _full.clear(run.x, by);
		}

		constant = constant || !_disagree[g];
	}

	return constant;
}

void CellClassifier::writeTable(uint16_t* table) const {
	// Cell k's two bits (constant, and full) at bits 2k and 2k + 1 of a little-endian stream of
	// channels: 32 cells of a column at a time, their bits interleaved.
	const auto spread = [](uint64_t bits) {
		bits = (bits | bits << 16) & 0x0000FFFF0000FFFFu;
		bits = (bits | bits << 8) & 0x00FF00FF00FF00FFu;
		bits = (bits | bits << 4) & 0x0F0F0F0F0F0F0F0Fu;
		bits = (bits | bits << 2) & 0x3333333333333333u;

		return (bits | bits << 1) & 0x5555555555555555u;
	};
	constexpr uint32_t STEP = 32;
	// Bits not yet written: fewer than 16 between pushes, so a push of 32 fits.
	uint64_t pending = 0;
	uint32_t pendingBits = 0;
	const auto push = [&](uint64_t bits, uint32_t count) {
		pending |= bits << pendingBits;
		pendingBits += count;

		for(; pendingBits >= 16; pendingBits -= 16, pending >>= 16) *table++ = static_cast<uint16_t>(pending);
	};

	for(uint32_t bx = 0; bx < _constant.bandsX(); bx++) {
		for(uint32_t by = 0; by < _constant.bandsY(); by += STEP) {
			const uint32_t w = by / WORD_BITS;
			const uint32_t shift = by % WORD_BITS;
			const uint32_t cells = std::min(STEP, _constant.bandsY() - by);
			const uint64_t keep = (uint64_t(1) << cells) - 1;
			const uint64_t pairs = spread((_constant.column(bx)[w] >> shift) & keep) | spread((_full.column(bx)[w] >> shift) & keep) << 1;

			push(pairs & 0xFFFFFFFFu, std::min(2 * cells, 32u));

			if(cells > 16) push(pairs >> 32, 2 * cells - 32);
		}
	}

	if(pendingBits > 0) *table = static_cast<uint16_t>(pending);
}

} // namespace slughorn
