#include "SceneLayout.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include <osg/Notify>
#include <osgSlug/ShapeDrawable.hpp>

namespace osgSlugPlugin {

namespace {

using slughorn::cv;

// Every layer's position p becomes p * scale + (dx, dy), its em-to-world scale times `scale`.
void transformLayers(slughorn::CompositeShape& composite, double scale, double dx, double dy) {
	for(slughorn::Layer& layer : composite.layers) {
		layer.transform.x = cv(double(layer.transform.x) * scale + dx);
		layer.transform.y = cv(double(layer.transform.y) * scale + dy);
		layer.transform.z = cv(double(layer.transform.z) * scale);
		layer.scale = cv(double(layer.scale) * scale);
	}

	composite.advance = cv(double(composite.advance) * scale);
}

// One cell's content: a scaled composite and the box it draws (relative to its own origin).
struct GridItem {
	std::string name;
	slughorn::CompositeShape composite;
	slughorn::Quad box;
};

// Moves the items into rows of `columns` cells as large as the largest box, left to right from
// the top row down. sharedOrigin: every item's origin sits at the same place in its cell (one
// baseline per row, for glyphs); otherwise each item's box sits at its cell's lower-left corner.
void arrangeGrid(std::vector<GridItem>& items, std::optional<uint32_t> columns, bool sharedOrigin) {
	slughorn::Quad all = items.front().box;
	double cellWidth = 0;
	double cellHeight = 0;

	for(const GridItem& item : items) {
		all = {std::min(all.x0, item.box.x0), std::min(all.y0, item.box.y0), std::max(all.x1, item.box.x1), std::max(all.y1, item.box.y1)};
		cellWidth = std::max(cellWidth, double(item.box.width()));
		cellHeight = std::max(cellHeight, double(item.box.height()));
	}

	if(sharedOrigin) {
		cellWidth = all.width();
		cellHeight = all.height();
	}

	const std::size_t perRow = columns ? *columns : std::size_t(std::ceil(std::sqrt(double(items.size()))));
	const double gap = GRID_GAP * std::max(cellWidth, cellHeight);

	for(std::size_t i = 0; i < items.size(); i++) {
		const slughorn::Quad& anchor = sharedOrigin ? all : items[i].box;
		const double cellX = double(i % perRow) * (cellWidth + gap);
		const double cellY = -double(i / perRow) * (cellHeight + gap);

		transformLayers(items[i].composite, 1.0, cellX - double(anchor.x0), cellY - double(anchor.y0));
	}
}

// What `key` draws, scaled by `size`, with its box; nothing when it draws nothing.
std::optional<GridItem> scaledItem(const slughorn::Atlas& atlas, const slughorn::Key& key, double size) {
	GridItem item{key.str(), osgSlug::ShapeDrawable::compositeFor(atlas, key), {}};

	transformLayers(item.composite, size, 0.0, 0.0);

	const std::optional<slughorn::Quad> box = item.composite.boundingBox(atlas);

	if(!box) return std::nullopt;

	item.box = *box;

	return item;
}

std::vector<PlacedComposite> compositeGrid(const slughorn::Atlas& atlas, const PluginOptions& options) {
	std::vector<GridItem> items;

	for(const slughorn::Key& key : atlas.compositeKeys()) {
		if(std::optional<GridItem> item = scaledItem(atlas, key, options.size)) items.push_back(std::move(*item));
		else OSG_NOTICE << "osgdb_slug: composite '" << key.str() << "' draws nothing (no visible layer with a non-empty shape); not shown" << std::endl;
	}

	if(items.empty()) throw std::invalid_argument("none of the atlas's " + std::to_string(atlas.compositeKeys().size()) + " composites draws anything");

	arrangeGrid(items, options.gridColumns, false);

	std::vector<PlacedComposite> placed;

	for(GridItem& item : items) placed.push_back({std::move(item.name), std::move(item.composite)});

	return placed;
}

std::vector<PlacedComposite> shapeGrid(const slughorn::Atlas& atlas, const PluginOptions& options) {
	// Key order reads best (a font's glyphs by codepoint); atlas order is whatever wrote the file.
	std::vector<slughorn::Key> keys;

	for(const slughorn::Shape& shape : atlas.shapes()) keys.push_back(shape.key);

	std::sort(keys.begin(), keys.end());

	std::vector<GridItem> items;

	for(const slughorn::Key& key : keys) {
		if(std::optional<GridItem> item = scaledItem(atlas, key, options.size)) items.push_back(std::move(*item));
	}

	if(items.empty()) throw std::invalid_argument("the atlas has no composites and none of its " + std::to_string(atlas.shapes().size()) + " shapes has curves");

	arrangeGrid(items, options.gridColumns, true);

	PlacedComposite all{"shapes", {}};

	for(const GridItem& item : items) all.composite.layers.insert(all.composite.layers.end(), item.composite.layers.begin(), item.composite.layers.end());

	return {std::move(all)};
}

std::vector<PlacedComposite> textLine(const slughorn::Atlas& atlas, const PluginOptions& options) {
	PlacedComposite text{"text", {}};
	std::vector<uint32_t> missing;
	double penX = 0;
	double penY = 0;

	for(const uint32_t codepoint : *options.text) {
		if(codepoint == '\n') {
			penX = 0;
			penY -= TEXT_LINE_HEIGHT_EM * options.size;

			continue;
		}

		const slughorn::Key key(codepoint);

		if(!atlas.getComposite(key) && !atlas.getShape(key)) {
			if(std::find(missing.begin(), missing.end(), codepoint) == missing.end()) missing.push_back(codepoint);

			continue;
		}

		const slughorn::Shape* shape = atlas.getShape(key);

		// A space: its advance, no quad.
		if(!atlas.getComposite(key) && shape->empty()) {
			penX += double(shape->advance) * options.size;

			continue;
		}

		slughorn::CompositeShape glyph = osgSlug::ShapeDrawable::compositeFor(atlas, key);

		transformLayers(glyph, options.size, penX, penY);
		text.composite.layers.insert(text.composite.layers.end(), glyph.layers.begin(), glyph.layers.end());
		penX += double(glyph.advance);
	}

	if(!missing.empty()) {
		std::string list;

		for(const uint32_t codepoint : missing) list += (list.empty() ? "" : " ") + slughorn::Key(codepoint).str();

		OSG_WARN << "osgdb_slug: text=: the atlas has no glyph for " << list << "; skipped" << std::endl;
	}

	if(!text.composite.boundingBox(atlas)) throw std::invalid_argument("text=: no character of the text has a glyph with curves in the atlas");

	return {std::move(text)};
}

std::vector<PlacedComposite> placedComposites(const slughorn::Atlas& atlas, const PluginOptions& options) {
	if(options.text) return textLine(atlas, options);

	if(options.composite) {
		PlacedComposite one{options.composite->str(), osgSlug::ShapeDrawable::compositeFor(atlas, *options.composite)};

		transformLayers(one.composite, options.size, 0.0, 0.0);

		return {std::move(one)};
	}

	if(!atlas.compositeKeys().empty()) return compositeGrid(atlas, options);

	return shapeGrid(atlas, options);
}

} // namespace

std::vector<PlacedComposite> layoutScene(const slughorn::Atlas& atlas, const PluginOptions& options) {
	std::vector<PlacedComposite> placed = placedComposites(atlas, options);
	const slughorn::Color& tint = options.color;

	for(PlacedComposite& one : placed) {
		for(slughorn::Layer& layer : one.composite.layers) layer.color = {layer.color.r * tint.r, layer.color.g * tint.g, layer.color.b * tint.b, layer.color.a * tint.a};
	}

	return placed;
}

} // namespace osgSlugPlugin
