#pragma once

// The transform attribute (and gradientTransform): a list of matrix, translate, scale, rotate,
// skewX and skewY, applied right to left as SVG composes them.

#include <optional>
#include <string_view>

#include "svg/affine.hpp"

namespace slughorn::svg {

// The composed transform, or nothing for a malformed list (the caller reports it and uses none).
std::optional<Affine> parseTransformList(std::string_view text);

} // namespace slughorn::svg
