#pragma once

// The records the shaders read, packed on the CPU: one per shape (the SSBO shape buffer, or the
// GL3 path's per-vertex copies) and one per layer. shaders/ documents the same layouts.

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include <osg/Array>
#include <osg/Vec4>
#include <osg/Vec4ui>
#include <slughorn/atlas.hpp>

#include "osgSlug/Atlas.hpp"
#include "osgSlug/LayerRecord.hpp"

namespace osgSlug::records {

// slug_coverage.glsl's flag bits and gradient kinds of slug_fragment.glsl.
inline constexpr uint32_t FLAG_INDIRECT_X = 1;
inline constexpr uint32_t FLAG_INDIRECT_Y = 2;
inline constexpr uint32_t FLAG_EVEN_ODD = 4;
inline constexpr uint32_t FLAG_OVERLAPS = 8;
inline constexpr float GRADIENT_LINEAR = -1.0f;
inline constexpr float GRADIENT_SWEEP = -2.0f;

struct ShapeRecord {
	osg::Vec4 bandXform;
	osg::Vec4ui data;
	osg::Vec4 frame;
	osg::Vec4 walk;  // slughorn::RayWalk: (splitX, splitY, spanX, spanY)
};

// The shape buffer holds these records as they are in memory.
static_assert(sizeof(ShapeRecord) == Atlas::SHAPE_RECORD_BYTES && std::is_standard_layout_v<ShapeRecord>, "the shape buffer's record layout");

// The record of a built shape of `atlas`.
ShapeRecord shapeRecord(const slughorn::Shape& shape, const slughorn::Atlas& atlas);

// Throws std::out_of_range naming the layer's key when its gradient id is not in the atlas.
LayerRecord layerRecord(const slughorn::Atlas& atlas, const slughorn::Layer& layer, const slughorn::Shape& shape);

} // namespace osgSlug::records
