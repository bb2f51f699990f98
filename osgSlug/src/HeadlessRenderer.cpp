#include "osgSlug/HeadlessRenderer.hpp"

#include <stdexcept>

#include <osgDB/WriteFile>

#include "osgSlug/FrameReadBack.hpp"

namespace osgSlug {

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
