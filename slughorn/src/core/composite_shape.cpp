#include "slughorn/composite_shape.hpp"

#include <algorithm>
#include <stdexcept>

#include "slughorn/atlas.hpp"

namespace slughorn {

Layer& CompositeShape::layer(const Key& key) {
	return const_cast<Layer&>(static_cast<const CompositeShape&>(*this).layer(key));
}

const Layer& CompositeShape::layer(const Key& key) const {
	for(const Layer& l : layers)
		if(l.key == key) return l;

	throw std::out_of_range("CompositeShape::layer: no layer draws '" + key.str() + "'");
}

std::optional<Quad> CompositeShape::boundingBox(const Atlas& atlas) const {
	std::optional<Quad> box;

	for(const Layer& l : layers) {
		const Shape* shape = l.visible ? atlas.getShape(l.key) : nullptr;

		if(!shape || shape->empty()) continue;

		Quad q = shape->computeQuad(l.transform, l.scale, 0);

		// A negative layer scale mirrors the quad; keep the box ordered.
		if(q.x0 > q.x1) std::swap(q.x0, q.x1);
		if(q.y0 > q.y1) std::swap(q.y0, q.y1);

		if(!box) box = q;

		else box = Quad{std::min(box->x0, q.x0), std::min(box->y0, q.y0), std::max(box->x1, q.x1), std::max(box->y1, q.y1)};
	}

	return box;
}

} // namespace slughorn
