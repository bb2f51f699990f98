#include "headless_view.hpp"

#include <algorithm>
#include <stdexcept>

#include <osg/ComputeBoundsVisitor>
#include <osgSlug/HeadlessRenderer.hpp>

namespace example {

void renderToPNG(osg::Node* scene, const ViewOptions& options, const std::string& path) {
	osg::ComputeBoundsVisitor bounds;

	scene->accept(bounds);

	const osg::BoundingBox& box = bounds.getBoundingBox();

	if(!box.valid()) throw std::runtime_error("the scene is empty: nothing to render");

	osgSlug::HeadlessRenderer renderer(options.width, options.height, 3.3);
	const double aspect = double(options.width) / options.height;
	const osg::Vec3d center = box.center();
	// Half extents of a window that holds the (rotated) box with the margin, at the image aspect.
	const double radius = std::hypot(box.xMax() - box.xMin(), box.yMax() - box.yMin()) * 0.5;
	const double spanX = options.angleDegrees != 0 ? radius : (box.xMax() - box.xMin()) * 0.5;
	const double spanY = options.angleDegrees != 0 ? radius : (box.yMax() - box.yMin()) * 0.5;
	const double halfHeight = std::max(spanY, spanX / aspect) * (1.0 + 2.0 * options.margin);
	const osg::Matrixd spin = osg::Matrixd::translate(-center) * osg::Matrixd::rotate(osg::DegreesToRadians(options.angleDegrees), osg::Vec3d(0, 0, 1));

	if(options.perspective) {
		const double fovy = 40.0;
		const double distance = halfHeight / std::tan(osg::DegreesToRadians(fovy * 0.5)) * 1.15;

		renderer.camera()->setViewMatrix(spin * osg::Matrixd::rotate(osg::DegreesToRadians(-40.0), osg::Vec3d(1, 0, 0)) * osg::Matrixd::translate(0, 0, -distance));
		renderer.camera()->setProjectionMatrixAsPerspective(fovy, aspect, distance * 0.05, distance * 4.0);
	}

	else {
		renderer.camera()->setViewMatrix(spin);
		renderer.camera()->setProjectionMatrixAsOrtho(-halfHeight * aspect, halfHeight * aspect, -halfHeight, halfHeight, -1.0, 1.0);
	}

	renderer.camera()->setClearColor(osg::Vec4(0.08f, 0.09f, 0.11f, 1.0f));
	renderer.setSceneData(scene);
	osgSlug::writePNG(*renderer.render(), path);
}

} // namespace example
