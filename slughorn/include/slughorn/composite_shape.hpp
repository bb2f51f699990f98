#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "key.hpp"
#include "layer.hpp"
#include "scalar.hpp"
#include "quad.hpp"

namespace slughorn {

class Atlas;

// An ordered group of layers (drawn first to last) with one layout advance.
struct CompositeShape {
	std::vector<Layer> layers;
	// Horizontal advance in em-space, for text layout.
	slug_t advance = 0;

	// The first layer drawing `key`; throws std::out_of_range when there is none.
	Layer& layer(const Key& key);
	const Layer& layer(const Key& key) const;

	Layer& operator[](std::size_t index) { return layers[index]; }
	const Layer& operator[](std::size_t index) const { return layers[index]; }

	std::size_t size() const noexcept { return layers.size(); }
	bool empty() const noexcept { return layers.empty(); }

	// World-space box of all visible layers whose shapes exist in `atlas` and are not empty
	// (each layer's shape box placed by its transform and scale, no expand); nothing if none.
	std::optional<Quad> boundingBox(const Atlas& atlas) const;

	friend bool operator==(const CompositeShape&, const CompositeShape&) = default;
};

} // namespace slughorn
