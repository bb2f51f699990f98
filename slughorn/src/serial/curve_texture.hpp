#pragma once

// Atlas files do not store the curve texture: it is the shapes' em-space curves in shape-local
// units (Shape::toLocal, the rounding Atlas::build uses), packed in runs as FORMAT.md ("Curve
// texture") describes, so rebuilding it is exact and cheaper than reading 16 bytes per texel.

#include <cstdint>
#include <vector>

#include "slughorn/atlas.hpp"

namespace slughorn::serial::detail {

// The curve texture of `shapes` at `width` texels wide (whole rows, at least one), and the first
// texel of each shape in `bases`. The height may exceed Atlas::MAX_TEXTURE_HEIGHT; callers check.
Atlas::TextureData packCurveTexture(const std::vector<Shape>& shapes, uint32_t width, std::vector<std::size_t>& bases);

} // namespace slughorn::serial::detail
