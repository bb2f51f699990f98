#pragma once

// What osgdb_slug shows of an atlas: composites placed in world units on the z = 0 plane (x to
// the right, y up), each of which becomes one drawable.

#include <string>
#include <vector>

#include <slughorn/atlas.hpp>
#include <slughorn/composite_shape.hpp>

#include "PluginOptions.hpp"

namespace osgSlugPlugin {

// Lines of text= are 1.2 em apart: an atlas file keeps no font metrics (no line gap, ascender
// or descender), and 1.2 em is the usual default line height of typesetting.
inline constexpr double TEXT_LINE_HEIGHT_EM = 1.2;

// Space between grid cells, as a fraction of a cell's larger side.
inline constexpr double GRID_GAP = 0.1;

struct PlacedComposite {
	std::string name; // what the drawable is named: the composite's key, "text" or "shapes"
	slughorn::CompositeShape composite;
};

// composite=: that composite (or that shape as one white layer) alone; text=: the text on a
// baseline at y = 0, the pen advancing by each glyph's advance, spaces (empty shapes) without a
// quad; otherwise every composite of the atlas in a grid, each in its own cell; an atlas without
// composites (a font, say): its non-empty shapes in key order as one composite, in a grid of
// cells sharing each row's baseline. Grids fill rows left to right from the top, `gridColumns`
// wide or about as wide as high. Everything is scaled by `size` world units per em, and every
// layer's color is multiplied by `color` (a gradient layer's only by its alpha). Characters
// of text= that the atlas lacks are skipped with a warning. Throws std::out_of_range for an
// unknown composite= key and std::invalid_argument when nothing would be drawn (no character of
// text= in the atlas, an atlas whose shapes are all empty).
std::vector<PlacedComposite> layoutScene(const slughorn::Atlas& atlas, const PluginOptions& options);

} // namespace osgSlugPlugin
