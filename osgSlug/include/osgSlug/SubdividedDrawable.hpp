#pragma once

// Drawables whose layers are dense meshes placed by a PositionCallback (curved monitors,
// banners on cylinders, spheres). The em coordinates come from the mesh's (u, v), not from the
// callback, so the coverage stays exact however the mesh is bent; dilation follows the mesh's
// tangents. Rotation effects (8, 9) apply to flat drawables only.

#include <stdexcept>
#include <string>

#include "GL3ShapeDrawable.hpp"
#include "SSBOShapeDrawable.hpp"

namespace osgSlug {

// The subdivision settings over either path; set them before compile().
template<class PathDrawable>
class SubdividedDrawable: public PathDrawable {
public:
	SubdividedDrawable() = default;
	SubdividedDrawable(Atlas* atlas, const slughorn::CompositeShape& composite): PathDrawable(atlas, composite) {}
	SubdividedDrawable(const SubdividedDrawable& other, const osg::CopyOp& copyop): PathDrawable(other, copyop) {}

	// Cells of each layer's mesh along u (x) and v (y); at least 1. Throws std::invalid_argument
	// for 0.
	void setStepsU(unsigned int steps) { this->_stepsU = checkSteps(steps, "setStepsU"); }
	void setStepsV(unsigned int steps) { this->_stepsV = checkSteps(steps, "setStepsV"); }
	unsigned int getStepsU() const { return this->_stepsU; }
	unsigned int getStepsV() const { return this->_stepsV; }

	// (u, v) in [0, 1]^2 spans the flat bounding box of all layers; the callback returns the
	// object-space position there. Empty keeps the mesh flat.
	void setPositionCallback(PositionCallback callback) { this->_positionCallback = std::move(callback); }
	const PositionCallback& getPositionCallback() const { return this->_positionCallback; }

protected:
	~SubdividedDrawable() override = default;

private:
	static unsigned int checkSteps(unsigned int steps, const char* what) {
		if(steps == 0) throw std::invalid_argument(std::string("SubdividedDrawable::") + what + ": at least one step");

		return steps;
	}
};

class SSBOSubdividedDrawable: public SubdividedDrawable<SSBOShapeDrawable> {
public:
	SSBOSubdividedDrawable() = default;
	SSBOSubdividedDrawable(Atlas* atlas, const slughorn::CompositeShape& composite): SubdividedDrawable(atlas, composite) {}
	SSBOSubdividedDrawable(const SSBOSubdividedDrawable& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY):
	SubdividedDrawable(other, copyop) {}

	META_Object(osgSlug, SSBOSubdividedDrawable)

protected:
	~SSBOSubdividedDrawable() override = default;
};

class GL3SubdividedDrawable: public SubdividedDrawable<GL3ShapeDrawable> {
public:
	GL3SubdividedDrawable() = default;
	GL3SubdividedDrawable(Atlas* atlas, const slughorn::CompositeShape& composite): SubdividedDrawable(atlas, composite) {}
	GL3SubdividedDrawable(const GL3SubdividedDrawable& other, const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY):
	SubdividedDrawable(other, copyop) {}

	META_Object(osgSlug, GL3SubdividedDrawable)

protected:
	~GL3SubdividedDrawable() override = default;
};

} // namespace osgSlug
