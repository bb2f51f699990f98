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

} // namespace slughorn
