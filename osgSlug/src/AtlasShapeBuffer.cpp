#include "AtlasShapeBuffer.hpp"

#include <algorithm>
#include <mutex>

#include <osg/GLExtensions>

#include "osgSlug/Atlas.hpp"
#include "ShaderRecords.hpp"

namespace osgSlug {

AtlasShapeBuffer::AtlasShapeBuffer(Atlas& atlas): _atlas(&atlas), _names(new osg::ShaderStorageBufferObject) {}

void AtlasShapeBuffer::bind(osg::State& state, unsigned int index) const {
	const unsigned int contextID = state.getContextID();
	const osg::GLExtensions* gl = state.get<osg::GLExtensions>();
	const GLuint name = _names->getOrCreateGLBufferObject(contextID)->getGLObjectID();
	Upload& upload = _uploads[contextID];
	osg::ref_ptr<Atlas> atlas;

	if(_atlas.lock(atlas) && upload.revision != atlas->_revision.load(std::memory_order_acquire)) {
		std::lock_guard<std::mutex> lock(atlas->_growMutex);
		const std::vector<records::ShapeRecord>& shapes = atlas->_shapeRecords;
		const std::size_t bytes = shapes.size() * sizeof(records::ShapeRecord);
		// An atlas without shapes still binds a valid buffer (one record, which nothing reads).
		const std::size_t needed = std::max<std::size_t>(bytes, Atlas::SHAPE_RECORD_BYTES);

		gl->glBindBuffer(GL_SHADER_STORAGE_BUFFER, name);

		if(needed > upload.capacity) {
			// Room for half as many records again: appends then upload alone.
			upload.capacity = needed + needed / 2;
			upload.bytes = 0;
			gl->glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(upload.capacity), nullptr, GL_DYNAMIC_DRAW);
		}

		if(bytes > upload.bytes) {
			gl->glBufferSubData(GL_SHADER_STORAGE_BUFFER, GLintptr(upload.bytes), GLsizeiptr(bytes - upload.bytes),
				reinterpret_cast<const uint8_t*>(shapes.data()) + upload.bytes);
			atlas->_uploadedBytes.fetch_add(bytes - upload.bytes, std::memory_order_relaxed);
		}

		gl->glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
		upload.bytes = bytes;
		upload.revision = atlas->_revision.load(std::memory_order_relaxed);
	}

	gl->glBindBufferRange(GL_SHADER_STORAGE_BUFFER, index, name, 0, GLsizeiptr(std::max<std::size_t>(upload.bytes, Atlas::SHAPE_RECORD_BYTES)));
}

void AtlasShapeBuffer::resizeGLObjectBuffers(unsigned int maxSize) {
	_names->resizeGLObjectBuffers(maxSize);
	_uploads.resize(maxSize);
}

void AtlasShapeBuffer::releaseGLObjects(osg::State* state) const {
	_names->releaseGLObjects(state);

	if(state) _uploads[state->getContextID()] = {};
	else _uploads.setAllElementsTo({});
}

} // namespace osgSlug
