#pragma once

#include "ShapeDrawable.hpp"

namespace osgSlug {

// A ShapeDrawable on the SSBO path (the default; GL 4.3): two vertex attributes per corner,
// per-layer data in the layer buffer (binding 1), shape data in the atlas' shape buffer
// (binding 0). Changing a layer rewrites its 80 bytes and uploads only them. On a context
// without GL 4.3 it draws through the GL3 path.
class SSBOShapeDrawable: public ShapeDrawable {
public:
	SSBOShapeDrawable(): ShapeDrawable(SSBO) {}
	SSBOShapeDrawable(Atlas* atlas, const slughorn::CompositeShape& composite): ShapeDrawable(atlas, composite, SSBO) {}
	SSBOShapeDrawable(const SSBOShapeDrawable& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY): ShapeDrawable(other, copyop) {}

	META_Object(osgSlug, SSBOShapeDrawable)

protected:
	~SSBOShapeDrawable() override = default;
};

} // namespace osgSlug
