#pragma once

// A 2D affine map in double precision, for composing nested SVG transforms before one rounding
// to slughorn::Matrix (float).

#include "slughorn/matrix.hpp"
#include "slughorn/scalar.hpp"

namespace slughorn::svg {

// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
	double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

	// this * other: other applies first.
	Affine operator*(const Affine& o) const {
		return {a * o.a + c * o.b, b * o.a + d * o.b, a * o.c + c * o.d, b * o.c + d * o.d, a * o.e + c * o.f + e,
			b * o.e + d * o.f + f};
	}

	Matrix toMatrix() const { return {cv(a), cv(b), cv(c), cv(d), cv(e), cv(f)}; }

	static Affine translation(double x, double y) { return {1, 0, 0, 1, x, y}; }
	static Affine scaling(double x, double y) { return {x, 0, 0, y, 0, 0}; }
};

} // namespace slughorn::svg
