#pragma once

#include <osg/Vec4>

namespace osgSlug {

// What the shaders read per layer: the SSBO path's layer buffer holds one of these (5 vec4, 80
// bytes) per layer at binding 1; the GL3 path copies it into every vertex of the layer's quad.
struct LayerRecord {
	osg::Vec4 color;         // straight RGBA (the shader premultiplies)
	osg::Vec4 gradientMeta;  // (gradientId, translation x, translation y, kind); kind -1 linear,
	                         // -2 sweep, >= 0 radial with that start circle radius
	osg::Vec4 gradientXform; // column-major 2x2: shape-local -> gradient space
	osg::Vec4 effectData;    // (effectId, shape index, em-to-object scale (0 hides), effect param)
	osg::Vec4 gradientMode;  // (spread: 0 pad, 1 reflect, 2 repeat; radial start circle center
	                         // (x, 0) in gradient space, which is turned to put it on +x; 0, 0)
};

static_assert(sizeof(LayerRecord) == 80, "the layer buffer's stride is 5 vec4");

} // namespace osgSlug
