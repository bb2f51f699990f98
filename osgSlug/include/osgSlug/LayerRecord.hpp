#pragma once

#include <osg/Vec4>

namespace osgSlug {

// What the shaders read per layer: the SSBO path's layer buffer holds one of these (4 vec4, 64
// bytes) per layer at binding 1; the GL3 path copies it into every vertex of the layer's quad.
struct LayerRecord {
	osg::Vec4 color;         // straight RGBA (the shader premultiplies)
	osg::Vec4 gradientMeta;  // (gradientId, translation x, translation y, kind); kind -1 linear,
	                         // -2 sweep, >= 0 radial with that inner radius
	osg::Vec4 gradientXform; // column-major 2x2: shape-local -> gradient space
	osg::Vec4 effectData;    // (effectId, shape index, em-to-object scale (0 hides), effect param)
};

static_assert(sizeof(LayerRecord) == 64, "the layer buffer's stride is 4 vec4");

} // namespace osgSlug
