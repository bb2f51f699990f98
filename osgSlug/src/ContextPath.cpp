#include "ContextPath.hpp"

#include <mutex>
#include <set>

#include <osg/GLExtensions>
#include <osg/Notify>

namespace osgSlug {

bool hasStorageBuffers(const osg::State& state) {
	const osg::GLExtensions* gl = state.get<osg::GLExtensions>();

	return gl->glVersion >= 4.3f && gl->glslLanguageVersion >= 4.3f;
}

ShapeDrawable::DrawPath drawPathOn(const osg::State& state, ShapeDrawable::DrawPath preferred) {
	if(preferred == ShapeDrawable::GL3 || hasStorageBuffers(state)) return preferred;

	// Every draw on such a context comes here: a draw thread usually serves one context, so it
	// remembers the last context whose notice is settled and skips the lock for it.
	thread_local unsigned int noticedHere = ~0u;

	if(noticedHere == state.getContextID()) return ShapeDrawable::GL3;

	noticedHere = state.getContextID();

	static std::mutex mutex;
	static std::set<unsigned int> noticed;
	std::lock_guard<std::mutex> lock(mutex);

	if(noticed.insert(state.getContextID()).second) {
		const osg::GLExtensions* gl = state.get<osg::GLExtensions>();

		OSG_NOTICE << "osgSlug: context " << state.getContextID() << " has OpenGL " << gl->glVersion << " (GLSL " << gl->glslLanguageVersion
			   << "); shader storage buffers need 4.3, so SSBO-path drawables draw through the GL3 path there" << std::endl;
	}

	return ShapeDrawable::GL3;
}

} // namespace osgSlug
