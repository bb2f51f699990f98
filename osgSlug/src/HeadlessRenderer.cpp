#include "osgSlug/HeadlessRenderer.hpp"

#include <condition_variable>
#include <mutex>
#include <stdexcept>

#include <osgDB/WriteFile>

namespace osgSlug {

// Reads the color buffer into an image after the camera has drawn, on whichever thread draws,
// and lets the caller wait for a given frame.
class FrameReadBack: public osg::Camera::DrawCallback {
public:
	void operator()(osg::RenderInfo& info) const override {
		const osg::Viewport* viewport = info.getCurrentCamera()->getViewport();
		osg::ref_ptr<osg::Image> image = new osg::Image;

		image->readPixels(int(viewport->x()), int(viewport->y()), int(viewport->width()), int(viewport->height()), GL_RGBA, GL_UNSIGNED_BYTE);

		{
			std::lock_guard<std::mutex> lock(_mutex);

			_image = image;
			_reads++;
		}

		_done.notify_all();
	}

	// The image of the `reads`-th frame drawn, once it is read back (one read per frame: frame
	// numbers can't tell, as the draw thread may see the next frame's stamp).
	osg::ref_ptr<osg::Image> wait(unsigned long reads) const {
		std::unique_lock<std::mutex> lock(_mutex);

		_done.wait(lock, [&] { return _reads >= reads; });

		return _image;
	}

private:
	mutable std::mutex _mutex;
	mutable std::condition_variable _done;
	mutable osg::ref_ptr<osg::Image> _image;
	mutable unsigned long _reads = 0;
};

namespace {

std::string versionText(double version) {
	char text[16];

	std::snprintf(text, sizeof text, "%.1f", version);

	return text;
}

} // namespace

HeadlessRenderer::HeadlessRenderer(int width, int height, double minGLVersion, bool debugContext):
_width(width),
_height(height) {
	_context = new EGLGraphicsContext(EGLGraphicsContext::defaultTraits(width, height, debugContext).get());

	if(!_context->realize()) throw std::runtime_error(_context->error().empty() ? "EGLGraphicsContext: cannot realize" : _context->error());

	if(_context->glVersion() < minGLVersion)
		throw std::runtime_error("EGLGraphicsContext: OpenGL " + versionText(_context->glVersion()) + " found, " + versionText(minGLVersion) + " needed");

	_viewer = new osgViewer::Viewer;
	_viewer->setThreadingModel(osgViewer::Viewer::SingleThreaded);
	_viewer->setKeyEventSetsDone(0);

	osg::Camera* cam = _viewer->getCamera();

	cam->setGraphicsContext(_context.get());
	cam->setViewport(0, 0, width, height);
	cam->setDrawBuffer(GL_BACK);
	cam->setReadBuffer(GL_BACK);
	cam->setClearColor(osg::Vec4(0, 0, 0, 0));
	cam->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
	cam->setProjectionMatrixAsOrtho(0, width, 0, height, -1, 1);
	cam->setViewMatrix(osg::Matrix::identity());

	_readBack = new FrameReadBack;
	cam->setFinalDrawCallback(_readBack.get());
}

HeadlessRenderer::~HeadlessRenderer() = default;

osg::ref_ptr<osg::Image> HeadlessRenderer::render(unsigned frames, double simulationTime) {
	if(frames == 0) throw std::invalid_argument("HeadlessRenderer::render: at least one frame");

	if(!_viewer->isRealized()) _viewer->realize();

	for(unsigned i = 0; i < frames; i++) _viewer->frame(simulationTime);

	_framesIssued += frames;

	return _readBack->wait(_framesIssued);
}

void writePNG(const osg::Image& image, const std::string& path) {
	// osgDB's PNG writer turns the bottom-up rows of a GL image top-down itself.
	if(!osgDB::writeImageFile(image, path)) throw std::runtime_error("writePNG: cannot write '" + path + "' (is the osgdb_png plugin installed and the directory writable?)");
}

} // namespace osgSlug
