#include "slughorn/shape.hpp"

namespace slughorn {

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
