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

uint32_t CellClassifier::classify(const Curves& localCurves, const ShapeBands& bands, FillRule rule, std::vector<CellState>& cells) {
	const uint32_t bandsX = bands.x.count;
	const uint32_t bandsY = bands.y.count;

	cells.assign(std::size_t(bandsX) * bandsY, CellState::Crossed);

	if(localCurves.empty()) return 0;

	// A cell that a curve's extent reaches (margin included, as for the band lists) is crossed;
	// the others are open.
	_open.reset(bandsX, bandsY);

	for(std::size_t i = 0; i < localCurves.size(); i++) {
		const auto [firstX, lastX] = bands.vertical.reach[i];
		const auto [firstY, lastY] = bands.horizontal.reach[i];

		if(firstX <= lastX && firstY <= lastY) _open.setRect(firstX, lastX, firstY, lastY);
	}

	_open.invert();
	_open.starts(_starts);
	_groups.build(_open);
	_states.assign(_groups.groupCount(), CellState::Crossed);
	_disagree.assign(_groups.groupCount(), 0);

	// A start is the first cell of its run. Only curves of a row's list can cross the horizontal
	// line through it (one along it adds nothing).
	for(std::size_t r = 0; r < _groups.runs().size(); r++) {
		const CellRun& run = _groups.runs()[r];

		if(!_starts.test(run.x, run.first)) continue;

		const double x = bandCenter(bands.x, run.x);
		const double y = bandCenter(bands.y, run.first);
		int winding = 0;

		for(const uint32_t curve : bands.horizontal.band(run.first)) winding += windingPart(localCurves[curve], x, y);

		const CellState state = constantState(winding, rule);
		const uint32_t g = _groups.groupOf(r);

		if(_states[g] == CellState::Crossed) _states[g] = state;
		else if(_states[g] != state) _disagree[g] = 1;
	}

	uint32_t constant = 0;

	for(std::size_t r = 0; r < _groups.runs().size(); r++) {
		const CellRun& run = _groups.runs()[r];
		const uint32_t g = _groups.groupOf(r);

		if(_disagree[g]) continue;

		for(uint32_t by = run.first; by <= run.last; by++) cells[std::size_t(run.x) * bandsY + by] = _states[g];

		constant += run.last - run.first + 1;
	}

	return constant;
}

} // namespace slughorn
