#pragma once

#include "ShapeDrawable.hpp"

namespace osgSlug {

// A ShapeDrawable on the GL3 path (GL 3.3) on every context: no storage buffers; every
// per-layer and per-shape value is a vertex attribute (shaders/slug_gl3.vert.glsl lists the
// nine). Layer changes rewrite the layer's vertices and re-upload the attribute arrays.
class GL3ShapeDrawable: public ShapeDrawable {
public:
	GL3ShapeDrawable(): ShapeDrawable(GL3) {}
	GL3ShapeDrawable(Atlas* atlas, const slughorn::CompositeShape& composite): ShapeDrawable(atlas, composite, GL3) {}
	GL3ShapeDrawable(const GL3ShapeDrawable& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY): ShapeDrawable(other, copyop) {}

	META_Object(osgSlug, GL3ShapeDrawable)

protected:
	~GL3ShapeDrawable() override = default;
};

} // namespace osgSlug
