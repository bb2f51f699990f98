#pragma once

#include "ShapeDrawable.hpp"

namespace osgSlug {

// The GL 3.3 drawable: no storage buffers; every per-layer and per-shape value is a vertex
// attribute (shaders/slug_gl3.vert.glsl lists the nine). Layer changes rewrite the layer's four
// vertices and re-upload the attribute arrays.
class GL3ShapeDrawable: public ShapeDrawable {
public:
	GL3ShapeDrawable() = default;
	GL3ShapeDrawable(Atlas* atlas, const slughorn::CompositeShape& composite): ShapeDrawable(atlas, composite) {}
	GL3ShapeDrawable(const GL3ShapeDrawable& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY):
	ShapeDrawable(other, copyop) {
		compileCopyOf(other);
	}

	META_Object(osgSlug, GL3ShapeDrawable)

	void dirtyLayers(std::size_t layer) override;
	void dirtyLayers() override;

protected:
	~GL3ShapeDrawable() override = default;

	void compilePath(osg::StateSet& stateSet) override;
	void writeLayer(std::size_t layer) override;

private:
	osg::ref_ptr<osg::Vec4Array> _colors;
	osg::ref_ptr<osg::Vec4Array> _bandXforms;
	osg::ref_ptr<osg::Vec4uiArray> _shapeData;
	osg::ref_ptr<osg::Vec4Array> _effectData;
	osg::ref_ptr<osg::Vec4Array> _gradientMeta;
	osg::ref_ptr<osg::Vec4Array> _gradientXforms;
	osg::ref_ptr<osg::Vec4Array> _frames;
};

} // namespace osgSlug
