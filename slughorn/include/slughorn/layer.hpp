#pragma once

#include <cstdint>

#include "color.hpp"
#include "key.hpp"
#include "scalar.hpp"
#include "transform.hpp"

namespace slughorn {

// The default em-space margin a quad is grown by on every side (see Shape::computeQuad).
inline constexpr slug_t DEFAULT_EXPAND = static_cast<slug_t>(0.01);

// One placed instance of a Shape.
struct Layer {
	// Which Shape to draw.
	Key key{};
	// Flat RGBA; with a gradient only color.a stays active, as an opacity multiplier.
	Color color{1, 1, 1, 1};
	// World position of the shape's local origin; z is a depth offset.
	Transform transform{};
	// Em-to-world scale (the font size for text; 1 for Canvas/SVG geometry).
	slug_t scale = 1;
	// Renderer-defined effect policy; 0 is a plain fill.
	uint32_t effectId = 0;
	// 0 = flat color; otherwise the 1-based id returned by Atlas::addGradient().
	uint32_t gradientId = 0;
	// Em-space margin around the shape's quad.
	slug_t expand = DEFAULT_EXPAND;
	// False: the layer is a source of curve data (a motion path, say), not part of the picture.
	bool visible = true;
	// A free parameter for the effect (the SSBO's effectData.w).
	slug_t effectParam = 0;

	friend bool operator==(const Layer&, const Layer&) = default;
};

} // namespace slughorn
