#include "osgSlug/FrameReadBack.hpp"

#include <osg/RenderInfo>
#include <osg/Viewport>

namespace osgSlug {

void FrameReadBack::operator()(osg::RenderInfo& info) const {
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

osg::ref_ptr<osg::Image> FrameReadBack::wait(unsigned long reads) const {
	std::unique_lock<std::mutex> lock(_mutex);

	_done.wait(lock, [&] { return _reads >= reads; });

	return _image;
}

} // namespace osgSlug
