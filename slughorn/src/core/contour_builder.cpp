#include "slughorn/detail/contour_builder.hpp"

#include <utility>

namespace slughorn {

bool ContourBuilder::atCurrent(double x, double y) const {
	return cv(x) == cv(_x) && cv(y) == cv(_y);
}

void ContourBuilder::startIfClosed(double x, double y) {
	if(!_open) moveTo(x, y);
}

void ContourBuilder::moveTo(double x, double y) {
	close();
	_x = _startX = x;
	_y = _startY = y;
	_open = true;
}

void ContourBuilder::lineTo(double x, double y) {
	startIfClosed(x, y);

	if(!atCurrent(x, y)) _curves.push_back({cv(_x), cv(_y), cv((_x + x) * 0.5), cv((_y + y) * 0.5), cv(x), cv(y)});

	_x = x;
	_y = y;
}

void ContourBuilder::quadTo(double cx, double cy, double x, double y) {
	startIfClosed(cx, cy);

	if(!atCurrent(cx, cy) || !atCurrent(x, y)) _curves.push_back({cv(_x), cv(_y), cv(cx), cv(cy), cv(x), cv(y)});

	_x = x;
	_y = y;
}

void ContourBuilder::cubicTo(double c1x, double c1y, double c2x, double c2y, double x, double y, double tolerance) {
	startIfClosed(c1x, c1y);

	if(!atCurrent(c1x, c1y) || !atCurrent(c2x, c2y) || !atCurrent(x, y))
		appendCubicAsQuadratics(_curves, _x, _y, c1x, c1y, c2x, c2y, x, y, tolerance);

	_x = x;
	_y = y;
}

void ContourBuilder::close() {
	if(_open) lineTo(_startX, _startY);

	_open = false;
}

Curves ContourBuilder::finish() {
	close();

	Curves curves = std::move(_curves);

	_curves.clear();

	return curves;
}

} // namespace slughorn
