#include "bidi.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include <fribidi.h>

namespace slughorn::text::detail {

Bidi resolveBidi(const std::vector<uint32_t>& codepoints, Direction base) {
	const auto length = FriBidiStrIndex(codepoints.size());
	std::vector<FriBidiCharType> types(codepoints.size());
	std::vector<FriBidiBracketType> brackets(codepoints.size());
	std::vector<FriBidiLevel> levels(codepoints.size());
	Bidi bidi;

	if(codepoints.empty()) {
		bidi.baseLevel = base == Direction::RightToLeft ? 1 : 0;

		return bidi;
	}

	fribidi_get_bidi_types(codepoints.data(), length, types.data());
	fribidi_get_bracket_types(codepoints.data(), length, types.data(), brackets.data());

	FriBidiParType direction = base == Direction::LeftToRight ? FRIBIDI_PAR_LTR : base == Direction::RightToLeft ? FRIBIDI_PAR_RTL : FRIBIDI_PAR_ON;

	if(fribidi_get_par_embedding_levels_ex(types.data(), brackets.data(), length, &direction, levels.data()) == 0)
		throw std::runtime_error("slughorn::text::layout: FriBiDi could not resolve the levels of a paragraph of " + std::to_string(codepoints.size()) + " characters");

	bidi.baseLevel = FRIBIDI_IS_RTL(direction) ? 1 : 0;
	bidi.levels.assign(levels.begin(), levels.end());
	bidi.trailingSpaces.resize(codepoints.size());

	for(std::size_t i = 0; i < codepoints.size(); i++) bidi.trailingSpaces[i] = FRIBIDI_IS_EXPLICIT_OR_BN_OR_WS(types[i]) || FRIBIDI_IS_ISOLATE(types[i]);

	return bidi;
}

std::vector<uint8_t> lineLevels(const Bidi& bidi, std::size_t first, std::size_t last) {
	std::vector<uint8_t> levels(bidi.levels.begin() + std::ptrdiff_t(first), bidi.levels.begin() + std::ptrdiff_t(last));

	for(std::size_t i = last; i > first && bidi.trailingSpaces[i - 1]; i--) levels[i - 1 - first] = bidi.baseLevel;

	return levels;
}

std::vector<std::size_t> visualOrder(const std::vector<uint8_t>& levels) {
	std::vector<std::size_t> order(levels.size());

	std::iota(order.begin(), order.end(), std::size_t(0));

	if(levels.empty()) return order;

	const uint8_t highest = *std::max_element(levels.begin(), levels.end());
	const uint8_t lowest = *std::min_element(levels.begin(), levels.end());
	const auto lowestOdd = uint8_t(lowest % 2 ? lowest : lowest + 1);

	// From the highest level down to the lowest odd one, reverse every stretch at that level or higher.
	for(int level = highest; level >= lowestOdd; level--) {
		for(std::size_t i = 0; i < order.size();) {
			if(levels[order[i]] < level) {
				i++;
				continue;
			}

			std::size_t end = i;

			while(end < order.size() && levels[order[end]] >= level) end++;

			std::reverse(order.begin() + std::ptrdiff_t(i), order.begin() + std::ptrdiff_t(end));
			i = end;
		}
	}

	return order;
}

} // namespace slughorn::text::detail
