#pragma once

// The atlas' shape records on the GPU: per graphics context a shader storage buffer with spare
// room (half as much again), into which the records a growing atlas appends upload alone
// (glBufferSubData); only an atlas that outgrows it makes the context allocate anew. OSG keeps
// the buffer names (and deletes them with their context); this class fills them. Uploads read the
// records under the atlas' lock.

#include <cstdint>

#include <osg/BufferObject>
#include <osg/State>
#include <osg/buffered_value>
#include <osg/observer_ptr>

namespace osgSlug {

class Atlas;

class AtlasShapeBuffer: public osg::Referenced {
public:
	explicit AtlasShapeBuffer(Atlas& atlas);

	// Binds the records to shader storage binding `index` on the current context, uploading the
	// records added since this context's last upload first.
	void bind(osg::State& state, unsigned int index) const;

	void resizeGLObjectBuffers(unsigned int maxSize);
	void releaseGLObjects(osg::State* state) const;

protected:
	~AtlasShapeBuffer() override = default;

private:
	struct Upload {
		uint64_t revision = 0;
		std::size_t bytes = 0;
		std::size_t capacity = 0;
	};

	osg::observer_ptr<Atlas> _atlas;
	// Only its per-context GL buffer names are used.
	osg::ref_ptr<osg::ShaderStorageBufferObject> _names;
	mutable osg::buffered_object<Upload> _uploads;
};

} // namespace osgSlug
