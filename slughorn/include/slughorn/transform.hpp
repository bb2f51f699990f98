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

} // namespace slughorn
