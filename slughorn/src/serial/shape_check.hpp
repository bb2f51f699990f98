#pragma once

// What a read shape must agree on with the textures, checked once per shape at the cost of one
// pass over its band block: everything render::decode and the shaders rely on.

#include <cstddef>
#include <string>

#include "slughorn/atlas.hpp"

namespace slughorn::serial::detail {

// Throws ReadError naming `source` and "shapes[index].<field>" when the shape's frame, splits,
// band parameters, band block (indirection tables, headers, lists inside the texture and the
// block limit) or curve references (inside the curve texture) are wrong.
void checkShape(const Shape& shape, const Atlas::Textures& textures, std::size_t index, const std::string& source);

} // namespace slughorn::serial::detail
