#pragma once

#include "scalar.hpp"

namespace slughorn {

// Where a shape's local origin sits in world space; z is a depth offset for 3D placement.
struct Transform {
	slug_t x = 0;
	slug_t y = 0;
	slug_t z = 0;

	friend bool operator==(const Transform&, const Transform&) = default;
};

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
