#include "slughorn/shape.hpp"

namespace slughorn {

Transform Origin::resolve(const CurveExtent& extent) const {
	switch(type) {
	case Type::Centered: return {cv(0.5 * (extent.minX + extent.maxX)), cv(0.5 * (extent.minY + extent.maxY))};
	case Type::Explicit: return {x, y};
	case Type::Corner: break;
	}

	return {cv(extent.minX), cv(extent.minY)};
}

Quad Shape::computeQuad(const Transform& transform, slug_t scale, slug_t expand) const {
	const double s = scale;
	const double e = expand;

	return {
		cv(double(transform.x) + (double(bearingX) - e) * s),
		cv(double(transform.y) + (double(bearingY) - double(height) - e) * s),
		cv(double(transform.x) + (double(bearingX) + double(width) + e) * s),
		cv(double(transform.y) + (double(bearingY) + e) * s),
	};
}

void Shape::toLocal(double emX, double emY, slug_t& localX, slug_t& localY) const {
	localX = cv((emX - double(frameX)) / double(frameSize));
	localY = cv((emY - double(frameY)) / double(frameSize));
}

void Shape::toLocal(Curves& localCurves) const {
	localCurves.resize(curves.size());

	for(std::size_t i = 0; i < curves.size(); i++) {
		const Curve& c = curves[i];
		Curve& l = localCurves[i];

		toLocal(c.x1, c.y1, l.x1, l.y1);
		toLocal(c.x2, c.y2, l.x2, l.y2);
		toLocal(c.x3, c.y3, l.x3, l.y3);
	}
}

} // namespace slughorn
