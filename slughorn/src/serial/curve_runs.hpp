#pragma once

// The em-space curves of all shapes as one compact buffer (FORMAT.md, "Curve runs"): per shape,
// runs of endpoint-sharing curves storing each shared point once, as 16-bit integers scaled by a
// power of two when that is exact, else as float32. Decoding gives back every bit.

#include <cstdint>
#include <span>
#include <vector>

#include "serial/field.hpp"
#include "slughorn/shape.hpp"

namespace slughorn::serial::detail {

// The curves of `shapes`, in order.
std::vector<uint8_t> encodeCurveRuns(const std::vector<Shape>& shapes);

// The curves of `shapeCount` shapes from `bytes`, checked against what is present; `view` (the
// bufferView's metadata) names the buffer in errors.
std::vector<Curves> decodeCurveRuns(std::span<const uint8_t> bytes, std::size_t shapeCount, const Field& view);

} // namespace slughorn::serial::detail
