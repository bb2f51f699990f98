#pragma once

// An osg::GraphicsContext over an EGL pbuffer: OpenSceneGraph renders with no window system
// (Mesa's surfaceless platform, falling back to the device platform). Give a Viewer's camera
// this context, or ask osg::GraphicsContext::createGraphicsContext for the "EGL" windowing
// system after registerEGLWindowingSystem().

#include <string>

#include <osg/GraphicsContext>

namespace osgSlug {

class EGLGraphicsContext: public osg::GraphicsContext {
public:
	// Traits used: width, height, red/green/blue/alpha, depth, stencil, sharedContext.
	explicit EGLGraphicsContext(osg::GraphicsContext::Traits* traits);

	// Traits for a headless width x height RGBA8 + depth 24 context (double buffered, GL_BACK).
	static osg::ref_ptr<osg::GraphicsContext::Traits> defaultTraits(int width, int height);

	// True once realize() has created the display, surface and context.
	bool valid() const override { return _valid; }

	// Why realize() failed (empty when it did not).
	const std::string& error() const { return _error; }

	// The GL version of the realized context, e.g. 4.5 for "4.5 (Compatibility Profile)".
	double glVersion() const { return _glVersion; }

	bool realizeImplementation() override;
	bool isRealizedImplementation() const override { return _realized; }
	void closeImplementation() override;
	bool makeCurrentImplementation() override;
	bool makeContextCurrentImplementation(osg::GraphicsContext* readContext) override;
	bool releaseContextImplementation() override;
	void bindPBufferToTextureImplementation(GLenum buffer) override;
	void swapBuffersImplementation() override;

	const char* libraryName() const override { return "osgSlug"; }
	const char* className() const override { return "EGLGraphicsContext"; }

protected:
	~EGLGraphicsContext() override;

private:
	bool fail(const std::string& what);

	void* _display = nullptr; // EGLDisplay
	void* _surface = nullptr; // EGLSurface
	void* _context = nullptr; // EGLContext
	bool _valid = false;
	bool _realized = false;
	double _glVersion = 0.0;
	std::string _error;
};

// Registers an osg::GraphicsContext::WindowingSystemInterface named "EGL" that creates
// EGLGraphicsContexts (Traits::windowingSystemPreference = "EGL" selects it). Idempotent.
void registerEGLWindowingSystem();

} // namespace osgSlug
