#pragma once

// viewBox and preserveAspectRatio: the map from a viewBox into a viewport.

#include <optional>
#include <string_view>

#include "svg/affine.hpp"

namespace slughorn::svg {

struct ViewBox {
	double x = 0, y = 0, width = 0, height = 0;
};

// The viewBox attribute (four numbers, positive width and height), or nothing.
std::optional<ViewBox> parseViewBox(std::string_view text);

// The transform that fits `box` into a viewport of `width` x `height` at the origin as
// `preserveAspectRatio` says (default xMidYMid meet); nothing when the value is malformed.
std::optional<Affine> viewBoxTransform(const ViewBox& box, double width, double height, std::string_view preserveAspectRatio);

} // namespace slughorn::svg
