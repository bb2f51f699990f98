#pragma once

#include <vector>

#include <osg/BufferIndexBinding>

#include "ShapeDrawable.hpp"

namespace osgSlug {

// The default drawable (GL 4.3): two vertex attributes per corner; per-layer data in the layer
// buffer at shader storage binding 1 (one LayerRecord per layer), shape data in the atlas'
// shape buffer at binding 0. Changing a layer rewrites its 64 bytes and uploads only them.
class SSBOShapeDrawable: public ShapeDrawable {
public:
	static constexpr unsigned int LAYER_BUFFER_BINDING = 1;

	SSBOShapeDrawable() = default;
	SSBOShapeDrawable(Atlas* atlas, const slughorn::CompositeShape& composite): ShapeDrawable(atlas, composite) {}
	SSBOShapeDrawable(const SSBOShapeDrawable& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY):
	ShapeDrawable(other, copyop) {
		compileCopyOf(other);
	}

	META_Object(osgSlug, SSBOShapeDrawable)

	// The layer buffer: one 4-element array (a LayerRecord) per layer, all in one shader storage
	// buffer object, so that dirtying one re-uploads only that layer's range. Empty before compile().
	const std::vector<osg::ref_ptr<osg::Vec4Array>>& getLayerBuffer() const { return _layerData; }

	void dirtyLayers(std::size_t layer) override;
	void dirtyLayers() override;

	// Draws nothing on a context below GL 4.3, saying so once (use GL3ShapeDrawable there).
	void drawImplementation(osg::RenderInfo& renderInfo) const override;

	void resizeGLObjectBuffers(unsigned int maxSize) override;
	void releaseGLObjects(osg::State* state = nullptr) const override;

protected:
	~SSBOShapeDrawable() override = default;

	void compilePath(osg::StateSet& stateSet) override;
	void writeLayer(std::size_t layer) override;

private:
	std::vector<osg::ref_ptr<osg::Vec4Array>> _layerData;
	osg::ref_ptr<osg::ShaderStorageBufferObject> _layerBuffer;
	osg::ref_ptr<osg::ShaderStorageBufferBinding> _layerBinding;
};

} // namespace osgSlug
