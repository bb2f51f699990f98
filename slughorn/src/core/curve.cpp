#include "slughorn/curve.hpp"

#include <algorithm>
#include <cmath>

namespace slughorn {

namespace {

// Extent of one coordinate of a quadratic: the endpoints and, when the derivative vanishes
// inside (0, 1), the extremum there. Computed and then selected, not branched on: lines (zero
// denominator: t is infinite or NaN, so not inside) and curves alternate unpredictably.
void axisExtent(double p1, double p2, double p3, double& lo, double& hi) {
	const double denominator = p1 - 2.0 * p2 + p3;
	const double t = (p1 - p2) / denominator;
	const bool inside = (t > 0.0) & (t < 1.0);
	const double s = 1.0 - t;
	const double value = s * s * p1 + 2.0 * s * t * p2 + t * t * p3;

	lo = std::min(p1, p3);
	hi = std::max(p1, p3);
	lo = inside ? std::min(lo, value) : lo;
	hi = inside ? std::max(hi, value) : hi;
}

} // namespace

CurveExtent exactExtent(const Curve& curve) {
	CurveExtent e;

	axisExtent(curve.x1, curve.x2, curve.x3, e.minX, e.maxX);
	axisExtent(curve.y1, curve.y2, curve.y3, e.minY, e.maxY);

	return e;
}

CurveExtent exactExtent(const Curves& curves) {
	if(curves.empty()) return {};

	CurveExtent total = exactExtent(curves.front());

	for(const Curve& curve : curves) {
		const CurveExtent e = exactExtent(curve);

		total.minX = std::min(total.minX, e.minX);
		total.minY = std::min(total.minY, e.minY);
		total.maxX = std::max(total.maxX, e.maxX);
		total.maxY = std::max(total.maxY, e.maxY);
	}

	return total;
}

Contours splitContours(const Curves& curves) {
	Contours contours;

	for(std::size_t i = 0; i < curves.size(); i++) {
		const bool continues = i > 0 && curves[i - 1].x3 == curves[i].x1 && curves[i - 1].y3 == curves[i].y1;

		if(!continues) contours.emplace_back();

		contours.back().push_back(curves[i]);
	}

	return contours;
}

} // namespace slughorn
