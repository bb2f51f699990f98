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

namespace {

// One em-space coordinate in shape-local units; inline, so the curve loop below has no call per
// point.
inline slug_t localCoordinate(double em, slug_t frameOrigin, slug_t frameSize) {
	return cv((em - double(frameOrigin)) / double(frameSize));
}

} // namespace

void Shape::toLocal(double emX, double emY, slug_t& localX, slug_t& localY) const {
	localX = localCoordinate(emX, frameX, frameSize);
	localY = localCoordinate(emY, frameY, frameSize);
}

void Shape::toLocal(Curves& localCurves) const {
	localCurves.resize(curves.size());

	for(std::size_t i = 0; i < curves.size(); i++) {
		const Curve& c = curves[i];

		localCurves[i] = {localCoordinate(c.x1, frameX, frameSize), localCoordinate(c.y1, frameY, frameSize),
			localCoordinate(c.x2, frameX, frameSize), localCoordinate(c.y2, frameY, frameSize),
			localCoordinate(c.x3, frameX, frameSize), localCoordinate(c.y3, frameY, frameSize)};
	}
}

} // namespace slughorn
