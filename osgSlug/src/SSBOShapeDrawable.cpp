#include "osgSlug/SSBOShapeDrawable.hpp"

#include <atomic>

#include <osg/GLExtensions>
#include <osg/Notify>

#include "ShaderLibrary.hpp"

namespace osgSlug {

void SSBOShapeDrawable::compilePath(osg::StateSet& stateSet) {
	_layerBuffer = new osg::ShaderStorageBufferObject;
	_layerData.clear();
	_layerData.reserve(getNumLayers());

	for(std::size_t i = 0; i < getNumLayers(); i++) {
		_layerData.push_back(new osg::Vec4Array(4));
		_layerData.back()->setBufferObject(_layerBuffer.get());
		writeLayer(i);
	}

	// A drawable without layers still binds a valid buffer.
	if(_layerData.empty()) {
		_layerData.push_back(new osg::Vec4Array(4));
		_layerData.back()->setBufferObject(_layerBuffer.get());
	}

	// The arrays lie back to back in the buffer object (64 bytes each keeps them 4-aligned).
	const auto bytes = GLsizeiptr(_layerData.size() * sizeof(LayerRecord));

	_layerBinding = new osg::ShaderStorageBufferBinding(LAYER_BUFFER_BINDING, _layerData.front().get(), 0, bytes);
	stateSet.setAttribute(_layerBinding.get());
	stateSet.setAttribute(shaders::program(shaders::Path::SSBO));
}

void SSBOShapeDrawable::writeLayer(std::size_t layer) {
	const LayerRecord& r = layerRecord(layer);
	osg::Vec4Array& data = *_layerData[layer];

	data[0] = r.color;
	data[1] = r.gradientMeta;
	data[2] = r.gradientXform;
	data[3] = r.effectData;
}

void SSBOShapeDrawable::drawImplementation(osg::RenderInfo& renderInfo) const {
	const osg::GLExtensions* gl = renderInfo.getState()->get<osg::GLExtensions>();

	if(gl->glVersion < 4.3f) {
		static std::atomic<bool> warned{false};

		if(!warned.exchange(true))
			OSG_WARN << "osgSlug::SSBOShapeDrawable: the context has OpenGL " << gl->glVersion << "; shader storage buffers need 4.3. Use osgSlug::GL3ShapeDrawable on this context." << std::endl;

		return;
	}

	ShapeDrawable::drawImplementation(renderInfo);
}

void SSBOShapeDrawable::dirtyLayers(std::size_t layer) {
	requireCompiled("dirtyLayers", layer);
	_layerData[layer]->dirty();
}

void SSBOShapeDrawable::dirtyLayers() {
	for(std::size_t i = 0; i < getNumLayers(); i++) dirtyLayers(i);
}

void SSBOShapeDrawable::resizeGLObjectBuffers(unsigned int maxSize) {
	ShapeDrawable::resizeGLObjectBuffers(maxSize);

	if(_layerBuffer) _layerBuffer->resizeGLObjectBuffers(maxSize);
}

void SSBOShapeDrawable::releaseGLObjects(osg::State* state) const {
	ShapeDrawable::releaseGLObjects(state);

	if(_layerBuffer) _layerBuffer->releaseGLObjects(state);
}

} // namespace osgSlug
