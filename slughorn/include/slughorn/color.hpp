#pragma once

#include "scalar.hpp"

namespace slughorn {

// Straight (not premultiplied) RGBA, each channel in [0, 1].
struct Color {
	slug_t r = 0;
	slug_t g = 0;
	slug_t b = 0;
	slug_t a = 1;

	friend bool operator==(const Color&, const Color&) = default;
};

} // namespace slughorn
