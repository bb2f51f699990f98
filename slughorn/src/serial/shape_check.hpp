#pragma once

// What a read shape must satisfy beyond what Atlas::restore() checks (its frame, band
// parameters, positions and band block, through the one band-block decoder): the stored splits.

#include <cstddef>
#include <string>

#include "slughorn/shape.hpp"

namespace slughorn::serial::detail {

// Throws ReadError naming `source` and "shapes[index].splits_x/y[i]" for a split outside (0, 1).
void checkShape(const Shape& shape, std::size_t index, const std::string& source);

} // namespace slughorn::serial::detail
