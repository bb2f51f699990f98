#pragma once

#include <cstdint>

#include "slughorn/atlas.hpp"
#include "slughorn/composite_render.hpp"
#include "slughorn/composite_shape.hpp"

namespace slughorn::cli {

// render::renderComposite of `composite` laid out in pixel units (world x right, y up, the image's
// bottom left corner at the origin: the frame {0, height, 1, width, height}), with each layer
// evaluated only over the pixels its curves' extent, grown by two pixels, covers. The pixels are
// those of renderComposite (pixel centers in whole-pixel frames land on the same doubles, and no
// layer reaches farther than half a pixel), at a cost that grows with the ink instead of with
// layers times image: text and sheets have hundreds of layers.
render::ColorGrid renderPixelComposite(const Atlas& atlas, const CompositeShape& composite, uint32_t width, uint32_t height);

} // namespace slughorn::cli
