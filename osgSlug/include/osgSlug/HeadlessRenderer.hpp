#pragma once

// Renders an OSG scene with no window system: an osgViewer::Viewer on an EGLGraphicsContext,
// each frame read back into an osg::Image.

#include <string>

#include <osg/Image>
#include <osg/Node>
#include <osgViewer/Viewer>

#include "EGLGraphicsContext.hpp"

namespace osgSlug {

class FrameReadBack;

class HeadlessRenderer {
public:
	// A width x height RGBA8 pbuffer with depth; throws std::runtime_error saying why when EGL,
	// the pbuffer or a GL context of at least `minGLVersion` is not available. `debugContext`
	// asks for a debug context (off by default: drivers may check more, and run slower, in one);
	// install a glDebugMessageCallback with the context current to receive its messages.
	HeadlessRenderer(int width, int height, double minGLVersion = 3.3, bool debugContext = false);
	~HeadlessRenderer();

	// The viewer (one per context: its destructor closes it); its camera is the one to aim.
	osgViewer::Viewer& viewer() { return *_viewer; }
	osg::Camera* camera() { return _viewer->getCamera(); }
	EGLGraphicsContext* context() { return _context.get(); }

	void setSceneData(osg::Node* scene) { _viewer->setSceneData(scene); }

	// Renders `frames` frames (simulation time `simulationTime` for each) and returns the last
	// one: RGBA8, row 0 at the bottom (GL convention). Under any threading model it waits until
	// that frame has been drawn and read back. Throws std::invalid_argument for 0 frames.
	osg::ref_ptr<osg::Image> render(unsigned frames = 1, double simulationTime = 0.0);

	// True when the context is a debug context (asked for, and granted by the driver).
	bool debugContext() const { return _context->debugContext(); }

	int width() const { return _width; }
	int height() const { return _height; }

private:
	int _width;
	int _height;
	osg::ref_ptr<EGLGraphicsContext> _context;
	osg::ref_ptr<osgViewer::Viewer> _viewer;
	osg::ref_ptr<FrameReadBack> _readBack;
	unsigned long _framesIssued = 0;
};

// Writes `image` as PNG through osgDB; throws std::runtime_error naming the path on failure.
void writePNG(const osg::Image& image, const std::string& path);

} // namespace osgSlug
