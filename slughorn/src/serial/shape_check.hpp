#pragma once

// What a read shape must satisfy beyond what Atlas::restore() checks (its frame, band
// parameters, positions and band block, through the one band-block decoder): the stored splits.

#include <cstddef>
#include <string>
#include <vector>

#include "slughorn/scalar.hpp"

namespace slughorn::serial::detail {

// Throws ReadError naming `source` and "shapes[index].<field>[i]" (field "splits_x" or
// "splits_y") for a split outside (0, 1). For stored splits only: the uniform splits a reader
// rebuilds lie inside by construction.
void checkSplits(const std::vector<slug_t>& splits, std::size_t index, const char* field, const std::string& source);

} // namespace slughorn::serial::detail
