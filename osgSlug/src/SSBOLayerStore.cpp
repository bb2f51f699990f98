#include <osg/BufferIndexBinding>
#include <osg/GLExtensions>

#include "LayerStore.hpp"
#include "osgSlug/ShapeDrawable.hpp"

namespace osgSlug {

namespace {

// Binds `data`'s range of its shader storage buffer to `index`, uploading what changed first.
// The drawable binds its buffers itself (not through StateSet attributes), so that contexts
// drawing it through the GL3 path never see a storage buffer and StateSets hold no per-drawable
// state.
void bindStorage(osg::State& state, const osg::BufferData& data, GLuint index, GLsizeiptr bytes) {
	osg::GLBufferObject* buffer = data.getBufferObject()->getOrCreateGLBufferObject(state.getContextID());

	if(buffer->isDirty()) buffer->compileBuffer();

	state.get<osg::GLExtensions>()->glBindBufferRange(GL_SHADER_STORAGE_BUFFER, index, buffer->getGLObjectID(), buffer->getOffset(data.getBufferIndex()), bytes);
}

} // namespace

void SSBOLayerStore::resize(Atlas& atlas, const osg::Geometry&, std::size_t layers, std::size_t, bool) {
	_atlas = &atlas;
	_buffer = new osg::ShaderStorageBufferObject;
	// Layers change at run time (dirtyLayers() uploads one record in place).
	_buffer->setUsage(GL_DYNAMIC_DRAW);
	_layerData.clear();

	// A drawable without layers still binds a valid buffer; the arrays lie back to back in the
	// buffer object (80 bytes each keeps them 4-aligned).
	for(std::size_t i = 0; i < std::max<std::size_t>(layers, 1); i++) {
		_layerData.push_back(new osg::Vec4Array(5));
		_layerData.back()->setBufferObject(_buffer.get());
	}
}

void SSBOLayerStore::write(std::size_t layer, const LayerRecord& record, const records::ShapeRecord&) {
	osg::Vec4Array& data = *_layerData[layer];

	data[0] = record.color;
	data[1] = record.gradientMeta;
	data[2] = record.gradientXform;
	data[3] = record.effectData;
	data[4] = record.gradientMode;
}

void SSBOLayerStore::dirty(std::size_t layer) {
	_layerData[layer]->dirty();
}

void SSBOLayerStore::dirtyAll() {
	for(const osg::ref_ptr<osg::Vec4Array>& data : _layerData) data->dirty();
}

void SSBOLayerStore::draw(osg::RenderInfo& renderInfo, const osg::Geometry& mesh) const {
	osg::State& state = *renderInfo.getState();

	_atlas->bindShapeBuffer(state, Atlas::SHAPE_BUFFER_BINDING);
	bindStorage(state, *_layerData.front(), ShapeDrawable::LAYER_BUFFER_BINDING, GLsizeiptr(_layerData.size() * sizeof(LayerRecord)));
	mesh.osg::Geometry::drawImplementation(renderInfo);
}

void SSBOLayerStore::resizeGLObjectBuffers(unsigned int maxSize) {
	if(_buffer) _buffer->resizeGLObjectBuffers(maxSize);
}

void SSBOLayerStore::releaseGLObjects(osg::State* state) const {
	if(_buffer) _buffer->releaseGLObjects(state);

	// The atlas' shape buffer is bound by its drawables only; release it with them.
	if(_atlas) _atlas->releaseGLObjects(state);
}

} // namespace osgSlug
