#include "osgSlug/EGLGraphicsContext.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <osg/Notify>
#include <osg/State>

#include "ShaderLibrary.hpp"

namespace osgSlug {

namespace {

// An initialized display on Mesa's surfaceless platform, or EGL_NO_DISPLAY.
EGLDisplay openSurfaceless(std::string& platform) {
	EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);

	if(display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) return EGL_NO_DISPLAY;

	platform = "surfaceless (Mesa)";

	return display;
}

// An initialized display on the device platform (EGL_EXT_platform_device, no window system: how
// a GPU is reached without X), hardware devices before software ones (Mesa lists llvmpipe as a
// device too), or EGL_NO_DISPLAY.
EGLDisplay openDevice(std::string& platform) {
	const auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
	const auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
	constexpr EGLint MAX_DEVICES = 16;
	EGLDeviceEXT devices[MAX_DEVICES];
	EGLint count = 0;

	if(!queryDevices || !queryDevices(MAX_DEVICES, devices, &count)) return EGL_NO_DISPLAY;

	const auto software = [&](EGLDeviceEXT device) {
		const char* extensions = queryDeviceString ? queryDeviceString(device, EGL_EXTENSIONS) : nullptr;

		return extensions && std::strstr(extensions, "EGL_MESA_device_software");
	};

	for(const bool wantSoftware : {false, true}) {
		for(EGLint i = 0; i < count; i++) {
			if(software(devices[i]) != wantSoftware) continue;

			EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);

			if(display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) continue;

			platform = "device " + std::to_string(i) + " of " + std::to_string(count) + (wantSoftware ? " (software)" : "");

			return display;
		}
	}

	return EGL_NO_DISPLAY;
}

// The first platform of `order` that opens, and what it is; else EGL_NO_DISPLAY and what failed.
EGLDisplay openDisplay(const std::vector<EGLPlatform>& order, std::string& platform, std::string& tried) {
	for(const EGLPlatform p : order) {
		const EGLDisplay display = p == EGLPlatform::Surfaceless ? openSurfaceless(platform) : openDevice(platform);

		if(display != EGL_NO_DISPLAY) return display;

		tried += std::string(tried.empty() ? "" : "; ") + (p == EGLPlatform::Surfaceless ? "surfaceless Mesa platform unavailable" : "no EGL device opens");
	}

	return EGL_NO_DISPLAY;
}

// "4.5 (Compatibility Profile) Mesa ..." -> 4.5
double parseVersion(const char* text) {
	if(!text) return 0.0;

	char* end = nullptr;
	const long major = std::strtol(text, &end, 10);

	if(end == text || *end != '.') return 0.0;

	const long minor = std::strtol(end + 1, nullptr, 10);

	return double(major) + double(minor) / 10.0;
}

class EGLWindowingSystem: public osg::GraphicsContext::WindowingSystemInterface {
public:
	EGLWindowingSystem() { setName("EGL"); }

	unsigned int getNumScreens(const osg::GraphicsContext::ScreenIdentifier&) override { return 1; }

	void getScreenSettings(const osg::GraphicsContext::ScreenIdentifier&, osg::GraphicsContext::ScreenSettings& settings) override {
		// A pbuffer has no screen; report a nominal one so window-oriented code has numbers.
		settings.width = 1024;
		settings.height = 1024;
		settings.refreshRate = 0.0;
		settings.colorDepth = 32;
	}

	void enumerateScreenSettings(const osg::GraphicsContext::ScreenIdentifier& id, osg::GraphicsContext::ScreenSettingsList& list) override {
		list.resize(1);
		getScreenSettings(id, list.front());
	}

	osg::GraphicsContext* createGraphicsContext(osg::GraphicsContext::Traits* traits) override {
		osg::ref_ptr<EGLGraphicsContext> context = new EGLGraphicsContext(traits);

		return context.release();
	}
};

} // namespace

std::vector<EGLPlatform> eglPlatformOrder(const char* request) {
	const std::string r = request ? request : "";

	if(r.empty() || r == "auto") return {EGLPlatform::Surfaceless, EGLPlatform::Device};
	if(r == "surfaceless") return {EGLPlatform::Surfaceless};
	if(r == "device") return {EGLPlatform::Device};

	throw std::invalid_argument("OSGSLUG_EGL_PLATFORM=" + r + ": expected surfaceless, device or auto");
}

EGLGraphicsContext::EGLGraphicsContext(osg::GraphicsContext::Traits* traits) {
	_traits = traits;

	setState(new osg::State);
	getState()->setGraphicsContext(this);

	if(_traits.valid() && _traits->sharedContext.valid()) {
		getState()->setContextID(_traits->sharedContext->getState()->getContextID());
		incrementContextIDUsageCount(getState()->getContextID());
	}

	else getState()->setContextID(osg::GraphicsContext::createNewContextID());

	// OSG's GL2 build on a compatibility context: the shaders read osg_ModelViewProjectionMatrix.
	getState()->setUseModelViewAndProjectionUniforms(true);

	_valid = _traits.valid() && _traits->width > 0 && _traits->height > 0;

	if(!_valid) _error = "EGLGraphicsContext: traits need a positive width and height";
}

EGLGraphicsContext::~EGLGraphicsContext() {
	close(true);
}

osg::ref_ptr<osg::GraphicsContext::Traits> EGLGraphicsContext::defaultTraits(int width, int height, bool debugContext) {
	osg::ref_ptr<osg::GraphicsContext::Traits> traits = new osg::GraphicsContext::Traits;

	traits->x = 0;
	traits->y = 0;
	traits->width = width;
	traits->height = height;
	traits->red = traits->green = traits->blue = traits->alpha = 8;
	traits->depth = 24;
	traits->windowDecoration = false;
	traits->doubleBuffer = true;
	traits->pbuffer = true;
	traits->windowingSystemPreference = "EGL";

	if(debugContext) traits->glContextFlags |= EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR;

	return traits;
}

bool EGLGraphicsContext::fail(const std::string& what) {
	const EGLint code = eglGetError();
	char hex[32] = "";

	// A failure of ours, not of an EGL call, has no EGL error to report.
	if(code != EGL_SUCCESS) std::snprintf(hex, sizeof hex, " (EGL error 0x%04x)", unsigned(code));

	_error = "EGLGraphicsContext: " + what + hex;

	OSG_WARN << _error << std::endl;
	closeImplementation();
	_valid = false;

	return false;
}

bool EGLGraphicsContext::realizeImplementation() {
	if(_realized) return true;
	if(!_valid) return false;

	std::vector<EGLPlatform> order;

	try {
		order = eglPlatformOrder(std::getenv("OSGSLUG_EGL_PLATFORM"));
	} catch(const std::invalid_argument& e) {
		return fail(e.what());
	}

	std::string tried;
	EGLDisplay display = openDisplay(order, _eglPlatform, tried);

	if(display == EGL_NO_DISPLAY) return fail("no EGL display: " + tried);

	_display = display;

	if(const char* vendor = eglQueryString(display, EGL_VENDOR)) _eglVendor = vendor;

	if(!eglBindAPI(EGL_OPENGL_API)) return fail("desktop OpenGL is not available through EGL");

	const EGLint configAttributes[] = {
		EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
		EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
		EGL_RED_SIZE, EGLint(_traits->red),
		EGL_GREEN_SIZE, EGLint(_traits->green),
		EGL_BLUE_SIZE, EGLint(_traits->blue),
		EGL_ALPHA_SIZE, EGLint(_traits->alpha),
		EGL_DEPTH_SIZE, EGLint(_traits->depth),
		EGL_STENCIL_SIZE, EGLint(_traits->stencil),
		EGL_NONE};
	EGLConfig config = nullptr;
	EGLint configs = 0;

	if(!eglChooseConfig(display, configAttributes, &config, 1, &configs) || configs < 1)
		return fail("no pbuffer config with the requested color/depth/stencil bits");

	const EGLint surfaceAttributes[] = {EGL_WIDTH, EGLint(_traits->width), EGL_HEIGHT, EGLint(_traits->height), EGL_NONE};

	_surface = eglCreatePbufferSurface(display, config, surfaceAttributes);

	if(_surface == EGL_NO_SURFACE) return fail("cannot create a " + std::to_string(_traits->width) + "x" + std::to_string(_traits->height) + " pbuffer");

	// A compatibility context: Debian's OSG is a GL2 build (fixed-function state, gl_Vertex).
	std::vector<EGLint> contextAttributes = {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT};

	if(_traits->glContextFlags != 0) contextAttributes.insert(contextAttributes.end(), {EGL_CONTEXT_FLAGS_KHR, EGLint(_traits->glContextFlags)});

	contextAttributes.push_back(EGL_NONE);

	EGLContext shared = EGL_NO_CONTEXT;

	if(_traits->sharedContext.valid()) {
		if(auto* other = dynamic_cast<EGLGraphicsContext*>(_traits->sharedContext.get())) shared = other->_context;
	}

	_context = eglCreateContext(display, config, shared, contextAttributes.data());

	if(_context == EGL_NO_CONTEXT) {
		char flags[48] = "";

		if(_traits->glContextFlags != 0) std::snprintf(flags, sizeof flags, " with context flags 0x%x", _traits->glContextFlags);

		return fail(std::string("cannot create an OpenGL compatibility context") + flags);
	}

	if(!eglMakeCurrent(display, _surface, _surface, _context)) return fail("cannot make the context current");

	using GetString = const unsigned char* (*)(unsigned int);
	const auto getString = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));

	const auto text = [&](unsigned int name) {
		const char* value = getString ? reinterpret_cast<const char*>(getString(name)) : nullptr;

		return std::string(value ? value : "");
	};

	_glVersion = parseVersion(text(0x1F02 /* GL_VERSION */).c_str());
	_glVendor = text(0x1F00 /* GL_VENDOR */);
	_glRenderer = text(0x1F01 /* GL_RENDERER */);

	// GL_CONTEXT_FLAGS exists from GL 3.0; an older context leaves `flags` 0, not a debug one.
	using GetIntegerv = void (*)(unsigned int, int*);
	const auto getIntegerv = reinterpret_cast<GetIntegerv>(eglGetProcAddress("glGetIntegerv"));
	int flags = 0;

	if(getIntegerv && _glVersion >= 3.0) getIntegerv(0x821E /* GL_CONTEXT_FLAGS */, &flags);

	_debugContext = (flags & 0x2 /* GL_CONTEXT_FLAG_DEBUG_BIT */) != 0;

	eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);

	_realized = true;

	return true;
}

void EGLGraphicsContext::closeImplementation() {
	auto display = static_cast<EGLDisplay>(_display);

	// The shared programs outlive this context; its id may be handed to the next one.
	if(_realized && getState()) shaders::releaseGLObjects(getState());

	if(display != EGL_NO_DISPLAY && display) {
		eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);

		if(_context) eglDestroyContext(display, _context);
		if(_surface) eglDestroySurface(display, _surface);
	}

	// The display stays initialized: EGL displays are per-process singletons that other
	// contexts of this process may still use.
	_context = nullptr;
	_surface = nullptr;
	_display = nullptr;
	_realized = false;
}

bool EGLGraphicsContext::makeCurrentImplementation() {
	return _realized && eglMakeCurrent(_display, _surface, _surface, _context);
}

bool EGLGraphicsContext::makeContextCurrentImplementation(osg::GraphicsContext* readContext) {
	auto* read = dynamic_cast<EGLGraphicsContext*>(readContext);

	return _realized && eglMakeCurrent(_display, _surface, read ? read->_surface : _surface, _context);
}

bool EGLGraphicsContext::releaseContextImplementation() {
	return _realized && eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

void EGLGraphicsContext::bindPBufferToTextureImplementation(GLenum) {
	OSG_NOTICE << "EGLGraphicsContext: binding the pbuffer to a texture is not supported; render to an FBO instead" << std::endl;
}

void EGLGraphicsContext::swapBuffersImplementation() {
	if(_realized) eglSwapBuffers(_display, _surface);
}

void registerEGLWindowingSystem() {
	static std::once_flag once;

	std::call_once(once, [] {
		osg::GraphicsContext::getWindowingSystemInterfaces()->addWindowingSystemInterface(new EGLWindowingSystem);
	});
}

} // namespace osgSlug
