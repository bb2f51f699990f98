#pragma once

// The shapes of a .slugb file as one bufferView of fixed-size little-endian records, read
// without a JSON value per shape (FORMAT.md, "Shape table").

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "serial/field.hpp"
#include "slughorn/shape.hpp"

namespace slughorn::serial::detail {

// The table of `shapes` (built: every position fits 16 bits).
std::vector<uint8_t> encodeShapeTable(const std::vector<Shape>& shapes);

// `count` shapes from a table (curves and curve texture positions are the caller's); `view`
// (the bufferView's metadata) names the buffer, "shapes[i].<field>" a bad record. Values are
// range-checked, stored splits included (checkSplits()).
std::vector<Shape> decodeShapeTable(std::span<const uint8_t> bytes, uint32_t count, const Field& view, const std::string& source);

} // namespace slughorn::serial::detail
