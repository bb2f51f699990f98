#pragma once

// The shader variant of a drawable: which optional code its fragment and vertex stages compile,
// chosen from the drawable's own layers and shapes (not the atlas'), so one glyph with
// overlapping windings or a gradient elsewhere in a shared atlas costs other drawables nothing.
// Per-StateSet modes (text mode, exact area, footprint pieces, debug, layer mask) are #defines that
// osgSlug::setTextMode() and its siblings set; the atlas' StateSet defines the texture width
// (OSGSLUG_WIDTH_SHIFT). Drawables whose features and modes are equal run one program.

#include <cstdint>
#include <vector>

#include <osg/StateSet>
#include <slughorn/atlas.hpp>
#include <slughorn/composite_shape.hpp>

namespace osgSlug::shaders {

struct Features {
	bool overlaps = false;    // OSGSLUG_OVERLAPS: a shape with overlapping windings (per-crossing fill rule)
	bool evenOdd = false;     // OSGSLUG_EVEN_ODD: a shape filled by the even-odd rule
	bool gradients = false;   // OSGSLUG_GRADIENTS: a layer with a gradient
	bool spread = false;      // OSGSLUG_SPREAD: a gradient that reflects or repeats
	bool focal = false;       // OSGSLUG_FOCAL: a radial gradient whose circles are not concentric
	bool cells = false;       // OSGSLUG_CELLS: a shape with a cell table (constant cells)
	bool indirect = false;    // OSGSLUG_INDIRECT: a shape with an indirection table on an axis
	bool effects = false;     // OSGSLUG_EFFECTS: a layer with an effect id
	bool subdivided = false;  // OSGSLUG_SUBDIVIDED: a displaced mesh (tangent attributes)
	bool colorGradient = false; // OSGSLUG_COLOR_GRADIENT: a Text's color gradient (box attribute, corner uniforms)
};

// A layer's shape index when the atlas has none for its key (it draws nothing, needs nothing).
inline constexpr uint32_t NO_SHAPE = ~uint32_t(0);

// The features of the layers of `composite`, where shapeIndices[i] is the index in `atlas` of
// what layer i draws (or NO_SHAPE); the mesh and the color gradient are the drawable's.
Features featuresOf(const slughorn::CompositeShape& composite, const slughorn::Atlas& atlas, const std::vector<uint32_t>& shapeIndices, bool subdivided, bool colorGradient);

// Sets the #define of every feature that is on and removes those that are off; true when that
// changed the StateSet.
bool applyFeatures(osg::StateSet& stateSet, const Features& features);

} // namespace osgSlug::shaders
