#pragma once

// Band splits in atlas files: an axis with uniform bands (every direct axis Atlas::build makes)
// has the splits of Atlas::computeUniformSplits, which files leave out and readers rebuild.

#include <cstdint>
#include <vector>

#include "slughorn/atlas.hpp"

namespace slughorn::serial::detail {

// The splits of bandMax + 1 uniform bands.
inline std::vector<slug_t> uniformSplits(uint32_t bandMax) {
	return Atlas::computeUniformSplits({}, bandMax + 1, 0).first;
}

// Whether `splits` are bit for bit those uniformSplits(bandMax) rebuilds.
inline bool hasUniformSplits(const std::vector<slug_t>& splits, uint32_t bandMax) {
	return splits.size() == bandMax && splits == uniformSplits(bandMax);
}

} // namespace slughorn::serial::detail
