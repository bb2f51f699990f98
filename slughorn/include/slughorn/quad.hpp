#pragma once

#include "scalar.hpp"

namespace slughorn {

// An axis-aligned box: (x0, y0) bottom-left, (x1, y1) top-right.
struct Quad {
	slug_t x0 = 0;
	slug_t y0 = 0;
	slug_t x1 = 0;
	slug_t y1 = 0;

	slug_t width() const { return x1 - x0; }
	slug_t height() const { return y1 - y0; }

	friend bool operator==(const Quad&, const Quad&) = default;
};

} // namespace slughorn
