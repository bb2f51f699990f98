#pragma once

#include <optional>

#include "scalar.hpp"

namespace slughorn {

// A 2D affine transform in Cairo's layout:
//   x' = xx * x + xy * y + x0
//   y' = yx * x + yy * y + y0
struct Matrix {
	slug_t xx = 1;
	slug_t yx = 0;
	slug_t xy = 0;
	slug_t yy = 1;
	slug_t x0 = 0;
	slug_t y0 = 0;

	static Matrix identity() { return {}; }
	static Matrix translation(slug_t tx, slug_t ty);
	static Matrix scaling(slug_t sx, slug_t sy);
	// Counter-clockwise by `radians` in a y-up space.
	static Matrix rotation(slug_t radians);

	// Applies this matrix to a point.
	void apply(slug_t x, slug_t y, slug_t& outX, slug_t& outY) const;

	// Determinant of the linear part.
	slug_t determinant() const;

	// The inverse, or nothing when the matrix is singular or not finite.
	std::optional<Matrix> inverse() const;

	bool isFinite() const;

	friend bool operator==(const Matrix&, const Matrix&) = default;
};

// a * b applies b first, then a.
Matrix operator*(const Matrix& a, const Matrix& b);

} // namespace slughorn
