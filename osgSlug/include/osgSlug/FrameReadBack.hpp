#pragma once

// A camera draw callback that reads the color buffer back after each frame, on whichever thread
// draws it, and lets another thread wait for a given frame: what HeadlessRenderer reads its
// frames with, and what a viewer of several contexts or threading models can set on each camera.

#include <condition_variable>
#include <mutex>

#include <osg/Camera>
#include <osg/Image>

namespace osgSlug {

class FrameReadBack: public osg::Camera::DrawCallback {
public:
	// Reads the camera's viewport (RGBA8, row 0 at the bottom) into a new image.
	void operator()(osg::RenderInfo& info) const override;

	// The image of the `reads`-th frame drawn (counted from 1), once it is read back; blocks
	// until then. One read per frame: frame numbers cannot tell, as the draw thread may see the
	// next frame's stamp.
	osg::ref_ptr<osg::Image> wait(unsigned long reads) const;

private:
	mutable std::mutex _mutex;
	mutable std::condition_variable _done;
	mutable osg::ref_ptr<osg::Image> _image;
	mutable unsigned long _reads = 0;
};

} // namespace osgSlug
