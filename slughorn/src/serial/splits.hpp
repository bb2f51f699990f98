#pragma once

// Band splits in atlas files: an axis with uniform bands (every direct axis Atlas::build makes)
// has the splits of Atlas::computeUniformSplits, which files leave out and readers rebuild.

#include <array>
#include <cstdint>
#include <vector>

#include "slughorn/atlas.hpp"

namespace slughorn::serial::detail {

// The splits of bandMax + 1 uniform bands (bandMax < Atlas::MAX_BANDS), computed once per count:
// a reader asks for them twice per shape.
inline const std::vector<slug_t>& uniformSplits(uint32_t bandMax) {
	static const std::array<std::vector<slug_t>, Atlas::MAX_BANDS> table = [] {
		std::array<std::vector<slug_t>, Atlas::MAX_BANDS> splits;

		for(uint32_t max = 0; max < Atlas::MAX_BANDS; max++) splits[max] = Atlas::computeUniformSplits({}, max + 1, 0).first;

		return splits;
	}();

	return table.at(bandMax);
}

// Whether `splits` are bit for bit those uniformSplits(bandMax) rebuilds.
inline bool hasUniformSplits(const std::vector<slug_t>& splits, uint32_t bandMax) {
	return splits.size() == bandMax && bandMax < Atlas::MAX_BANDS && splits == uniformSplits(bandMax);
}

} // namespace slughorn::serial::detail
