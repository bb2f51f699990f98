#pragma once

// The examples' shared set-up: aim a camera at a scene and write what it sees as a PNG.

#include <string>

#include <osg/Node>

namespace example {

struct ViewOptions {
	int width = 1024;
	int height = 1024;
	double angleDegrees = 0;  // rotation of the scene about the view axis
	bool perspective = false; // tilted 3D view instead of an orthographic one
	double margin = 0.05;     // fraction of the view left around the scene's bounds
};

// Renders `scene` fitted into the view and writes `path`; throws std::runtime_error saying why.
void renderToPNG(osg::Node* scene, const ViewOptions& options, const std::string& path);

} // namespace example
