#pragma once

// Which way a sample's rays walk a shape's band lists (slughorn/FORMAT.md, "Walking a list
// backwards"). The lists are sorted for rays toward +x and +y, which stop at the first curve
// behind the sample; a sample near a shape's low side would walk nearly the whole list. It casts
// that ray backwards instead (toward -x or -y), walking the list from its end, where the curves
// reaching least far lie: it stops at the first curve whose reach, less the span, lies more than
// half a pixel ahead of it (every curve before it starts ahead of the sample too). Both
// directions give the same coverage: on a closed outline the crossings of a whole line cancel,
// so those behind a sample sum to minus those ahead of it. Derived from the textures; files do not
// store it.

#include <limits>

#include "slughorn/atlas.hpp"

namespace slughorn {

struct RayWalk {
	// A sample whose local x (y) is below splitX (splitY) casts its horizontal (vertical) ray
	// backwards: where a forward and a backward walk pass as many of the axis' list curves, or
	// the lowest float where the outline is open (its crossings need not cancel), so that every
	// ray goes forward.
	slug_t splitX = std::numeric_limits<slug_t>::lowest();
	slug_t splitY = std::numeric_limits<slug_t>::lowest();

	// The longest extent along x (y) of one curve that horizontal (vertical) lists hold, in
	// local units: how far before its reach a curve can start.
	slug_t spanX = 0;
	slug_t spanY = 0;

	friend bool operator==(const RayWalk&, const RayWalk&) = default;
};

// The walk of shape-local curves (each once).
RayWalk rayWalk(const Curve* localCurves, std::size_t count);

// The walk of a built shape, from the curves its band lists reference in the textures of its
// atlas (built or restored: the block is not checked again).
RayWalk rayWalk(const Shape& shape, const Atlas::TextureData& curveTexture, const Atlas::TextureData& bandTexture);

} // namespace slughorn
