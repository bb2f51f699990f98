#include "slughorn/matrix.hpp"

#include <cmath>

namespace slughorn {

Matrix Matrix::translation(slug_t tx, slug_t ty) {
	return {1, 0, 0, 1, tx, ty};
}

Matrix Matrix::scaling(slug_t sx, slug_t sy) {
	return {sx, 0, 0, sy, 0, 0};
}

Matrix Matrix::rotation(slug_t radians) {
	const double c = std::cos(static_cast<double>(radians));
	const double s = std::sin(static_cast<double>(radians));

	return {cv(c), cv(s), cv(-s), cv(c), 0, 0};
}

void Matrix::apply(slug_t x, slug_t y, slug_t& outX, slug_t& outY) const {
	const double dx = x;
	const double dy = y;

	outX = cv(double(xx) * dx + double(xy) * dy + double(x0));
	outY = cv(double(yx) * dx + double(yy) * dy + double(y0));
}

slug_t Matrix::determinant() const {
	return cv(double(xx) * double(yy) - double(xy) * double(yx));
}

bool Matrix::isFinite() const {
	return std::isfinite(xx) && std::isfinite(yx) && std::isfinite(xy) && std::isfinite(yy) &&
		std::isfinite(x0) && std::isfinite(y0);
}

std::optional<Matrix> Matrix::inverse() const {
	const double det = double(xx) * double(yy) - double(xy) * double(yx);

	if(!isFinite() || det == 0.0 || !std::isfinite(det)) return std::nullopt;

	const double ixx = double(yy) / det;
	const double iyx = -double(yx) / det;
	const double ixy = -double(xy) / det;
	const double iyy = double(xx) / det;

	Matrix inv{cv(ixx), cv(iyx), cv(ixy), cv(iyy),
		cv(-(ixx * double(x0) + ixy * double(y0))),
		cv(-(iyx * double(x0) + iyy * double(y0)))};

	if(!inv.isFinite()) return std::nullopt;

	return inv;
}

Matrix operator*(const Matrix& a, const Matrix& b) {
	const auto mul = [](slug_t p, slug_t q, slug_t r, slug_t s) { return cv(double(p) * double(q) + double(r) * double(s)); };

	return {
		mul(a.xx, b.xx, a.xy, b.yx),
		mul(a.yx, b.xx, a.yy, b.yx),
		mul(a.xx, b.xy, a.xy, b.yy),
		mul(a.yx, b.xy, a.yy, b.yy),
		cv(double(a.xx) * double(b.x0) + double(a.xy) * double(b.y0) + double(a.x0)),
		cv(double(a.yx) * double(b.x0) + double(a.yy) * double(b.y0) + double(a.y0)),
	};
}

} // namespace slughorn
