#pragma once

// An osg::GraphicsContext over an EGL pbuffer: OpenSceneGraph renders with no window system
// (Mesa's surfaceless platform, falling back to the device platform; OSGSLUG_EGL_PLATFORM picks
// one). Give a Viewer's camera this context, or ask osg::GraphicsContext::createGraphicsContext
// for the "EGL" windowing system after registerEGLWindowingSystem().

#include <cstdint>
#include <string>
#include <vector>

#include <osg/GraphicsContext>

namespace osgSlug {

// The EGL platforms a context can open a display on.
enum class EGLPlatform : uint8_t {
	Surfaceless, // EGL_PLATFORM_SURFACELESS_MESA: Mesa's drivers (llvmpipe without a GPU)
	Device       // EGL_PLATFORM_DEVICE_EXT: an EGL device, hardware ones first (an NVIDIA GPU without X)
};

// The platforms realize() tries, in order, for a value of OSGSLUG_EGL_PLATFORM: "surfaceless" or
// "device" only that one; unset, empty or "auto" surfaceless, then device. Throws
// std::invalid_argument naming any other value.
std::vector<EGLPlatform> eglPlatformOrder(const char* request);

class EGLGraphicsContext: public osg::GraphicsContext {
public:
	// Traits used: width, height, red/green/blue/alpha, depth, stencil, sharedContext, and
	// glContextFlags as EGL_CONTEXT_FLAGS_KHR (the bits GLX and WGL use too: 1 debug, 2 forward
	// compatible, 4 robust access; 0, the default, adds no attribute).
	explicit EGLGraphicsContext(osg::GraphicsContext::Traits* traits);

	// Traits for a headless width x height RGBA8 + depth 24 context (double buffered, GL_BACK);
	// `debugContext` sets the debug bit of glContextFlags.
	static osg::ref_ptr<osg::GraphicsContext::Traits> defaultTraits(int width, int height, bool debugContext = false);

	// True once realize() has created the display, surface and context.
	bool valid() const override { return _valid; }

	// Why realize() failed (empty when it did not).
	const std::string& error() const { return _error; }

	// The GL version of the realized context, e.g. 4.5 for "4.5 (Compatibility Profile)".
	double glVersion() const { return _glVersion; }

	// True when the realized context is a debug context (GL_CONTEXT_FLAGS has
	// GL_CONTEXT_FLAG_DEBUG_BIT): it reports errors and warnings through KHR_debug
	// (glDebugMessageCallback) with GL_DEBUG_OUTPUT on from the start.
	bool debugContext() const { return _debugContext; }

	// What the realized context runs on: the EGL platform opened ("surfaceless (Mesa)",
	// "device 0 of 2"), EGL_VENDOR, GL_VENDOR and GL_RENDERER.
	const std::string& eglPlatform() const { return _eglPlatform; }
	const std::string& eglVendor() const { return _eglVendor; }
	const std::string& glVendor() const { return _glVendor; }
	const std::string& glRenderer() const { return _glRenderer; }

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
	bool _debugContext = false;
	std::string _eglPlatform;
	std::string _eglVendor;
	std::string _glVendor;
	std::string _glRenderer;
	std::string _error;
};

// Registers an osg::GraphicsContext::WindowingSystemInterface named "EGL" that creates
// EGLGraphicsContexts (Traits::windowingSystemPreference = "EGL" selects it). Idempotent.
void registerEGLWindowingSystem();

} // namespace osgSlug
