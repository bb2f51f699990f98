#include "osgSlug/HeadlessRenderer.hpp"

#include <stdexcept>

#include <osgDB/WriteFile>

namespace osgSlug {

namespace {

// Reads the color buffer into an image after the camera has drawn.
class ReadBack: public osg::Camera::DrawCallback {
public:
	explicit ReadBack(osg::Image* image): _image(image) {}

	void operator()(osg::RenderInfo& info) const override {
		const osg::Viewport* viewport = info.getCurrentCamera()->getViewport();

		_image->readPixels(int(viewport->x()), int(viewport->y()), int(viewport->width()), int(viewport->height()), GL_RGBA, GL_UNSIGNED_BYTE);
	}

private:
	osg::ref_ptr<osg::Image> _image;
};

std::string versionText(double version) {
	char text[16];

	std::snprintf(text, sizeof text, "%.1f", version);

	return text;
}

} // namespace

HeadlessRenderer::HeadlessRenderer(int width, int height, double minGLVersion):
_width(width),
_height(height) {
	_context = new EGLGraphicsContext(EGLGraphicsContext::defaultTraits(width, height).get());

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

	_image = new osg::Image;
	cam->setFinalDrawCallback(new ReadBack(_image.get()));
}

osg::ref_ptr<osg::Image> HeadlessRenderer::render(unsigned frames, double simulationTime) {
	if(!_viewer->isRealized()) _viewer->realize();

	for(unsigned i = 0; i < frames; i++) _viewer->frame(simulationTime);

	return new osg::Image(*_image, osg::CopyOp::DEEP_COPY_ALL);
}

void writePNG(const osg::Image& image, const std::string& path) {
	// osgDB's PNG writer turns the bottom-up rows of a GL image top-down itself.
	if(!osgDB::writeImageFile(image, path)) throw std::runtime_error("writePNG: cannot write '" + path + "' (is the osgdb_png plugin installed and the directory writable?)");
}

} // namespace osgSlug
