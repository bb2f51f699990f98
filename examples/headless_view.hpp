#pragma once

// The examples' shared set-up: the options every demo takes, aiming a camera at a scene, and
// writing what it sees as a PNG (headless, EGL pbuffer) or showing it in a window.

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <osg/Node>
#include <osg/Vec4>
#include <osgSlug/Atlas.hpp>
#include <slughorn/atlas.hpp>
#include <slughorn/composite_shape.hpp>

namespace example {

struct ViewOptions {
	int width = 1024;
	int height = 1024;
	double angleDegrees = 0;  // rotation of the scene about the view axis
	bool perspective = false; // tilted 3D view instead of an orthographic one
	double tiltDegrees = 40;  // how far the perspective view tilts the scene's plane away
	double margin = 0.05;     // fraction of the view left around the scene's bounds
	osg::Vec4 background{0.08f, 0.09f, 0.11f, 1.0f};
};

// What a demo's command line chose: `[out.png] [--size N] [--window] [--frames N] [--cpu ref.png]`
// and the demo's own switches.
struct DemoArgs {
	std::string out;     // the PNG (with --frames N: out-0.png ... out-(N-1).png)
	int size = 1024;     // image width in pixels
	bool window = false; // open a window instead of writing PNGs
	unsigned frames = 1; // frames rendered headless, `frameSeconds` of simulation time apart
	double frameSeconds = 0.25;
	std::string cpuOut;  // also write the CPU renderer's image of the same scene here
	std::vector<std::string> flags; // the demo's own switches (options without a value) that were given

	bool has(const std::string& flag) const { return std::find(flags.begin(), flags.end(), flag) != flags.end(); }
};

// Parses argv over `defaults`, taking only the options that `usage` names (any other than the
// shared ones is a switch of the demo's own, collected in `flags`); prints why and the usage line
// to stderr and returns nothing for a bad command line.
std::optional<DemoArgs> parseArgs(int argc, char** argv, const char* usage, DemoArgs defaults);

// Renders `scene` fitted into the view and writes `path`; throws std::runtime_error saying why.
void renderToPNG(osg::Node* scene, const ViewOptions& options, const std::string& path);

// What the demo asked for: a window (until it is closed), or args.frames PNGs of `scene`
// (the scene's update callbacks see simulation time frame * args.frameSeconds).
void present(osg::Node* scene, const ViewOptions& options, const DemoArgs& args);

// `composite` scaled by `scale` about the origin, then moved to (x, y): how a demo lays out
// composites that were authored at the origin (glyphs, emoji) in one scene.
slughorn::CompositeShape placed(const slughorn::CompositeShape& composite, slughorn::slug_t x, slughorn::slug_t y, slughorn::slug_t scale);

// The scene of one composite: `atlas` built and packed, one SSBO drawable of `composite` compiled
// under the atlas' default state (osgslug-simple spells these steps out).
osg::ref_ptr<osg::Node> compositeScene(osgSlug::Atlas& atlas, const slughorn::CompositeShape& composite);

// One composite of the scene as the CPU renderer draws it: its atlas and its layers, placed in
// the scene's own coordinates (no transform above the drawable).
using CpuLayer = std::pair<const slughorn::Atlas*, const slughorn::CompositeShape*>;

// Writes the CPU renderer's image (slughorn::render::renderComposite) of `composites`, drawn in
// order over the background, with the same pixels as renderToPNG's orthographic view of `scene`.
void writeCpuPNG(osg::Node* scene, const ViewOptions& options, const std::vector<CpuLayer>& composites, const std::string& path);

} // namespace example
