#include "headless_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include <osg/ComputeBoundsVisitor>
#include <osg/Geode>
#include <osg/Image>
#include <osgSlug/HeadlessRenderer.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <osgViewer/Viewer>
#include <slughorn/composite_render.hpp>

namespace example {

namespace {

// A whole number in [lo, hi] from `text`, or nothing.
std::optional<long> wholeNumber(const char* text, long lo, long hi) {
	char* end = nullptr;
	const long value = std::strtol(text, &end, 10);

	if(end == text || *end != '\0' || value < lo || value > hi) return std::nullopt;

	return value;
}

// How the camera sees the scene: the view's rotation about the scene's center, and the half
// height of the window (at the image aspect, with the margin) that holds the scene's rotated
// bounds; a perspective camera stands back so that the bounds' nearest face fits that window.
struct Window {
	osg::Vec3d center;
	osg::Matrixd rotation;
	double halfHeight = 1;
	double halfDepth = 0;
	double aspect = 1;
};

Window windowFor(osg::Node* scene, const ViewOptions& options) {
	osg::ComputeBoundsVisitor bounds;

	scene->accept(bounds);

	const osg::BoundingBox& box = bounds.getBoundingBox();

	if(!box.valid()) throw std::runtime_error("the scene is empty: nothing to render");

	Window w;

	w.aspect = double(options.width) / options.height;
	w.center = box.center();
	w.rotation = osg::Matrixd::rotate(osg::DegreesToRadians(options.angleDegrees), osg::Vec3d(0, 0, 1));

	if(options.perspective) w.rotation = w.rotation * osg::Matrixd::rotate(osg::DegreesToRadians(-options.tiltDegrees), osg::Vec3d(1, 0, 0));

	osg::BoundingBoxd turned;

	for(unsigned int i = 0; i < 8; i++) turned.expandBy((osg::Vec3d(box.corner(i)) - w.center) * w.rotation);

	w.halfHeight = std::max(turned.yMax(), turned.xMax() / w.aspect) * (1.0 + 2.0 * options.margin);
	w.halfDepth = turned.zMax();

	return w;
}

// Aims `camera` at the scene as `options` say and clears to the background.
void aim(osg::Camera* camera, osg::Node* scene, const ViewOptions& options) {
	const Window w = windowFor(scene, options);
	const osg::Matrixd view = osg::Matrixd::translate(-w.center) * w.rotation;

	if(options.perspective) {
		const double fovy = 40.0;
		const double distance = w.halfHeight / std::tan(osg::DegreesToRadians(fovy * 0.5)) + w.halfDepth;

		camera->setViewMatrix(view * osg::Matrixd::translate(0, 0, -distance));
		camera->setProjectionMatrixAsPerspective(fovy, w.aspect, std::max(distance - w.halfDepth, 1e-6) * 0.5, (distance + w.halfDepth) * 2.0);
	}

	else {
		camera->setViewMatrix(view);
		camera->setProjectionMatrixAsOrtho(-w.halfHeight * w.aspect, w.halfHeight * w.aspect, -w.halfHeight, w.halfHeight, -1.0, 1.0);
	}

	camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
	camera->setClearColor(options.background);
}

// `path` with "-N" before its extension: frame N of an animation.
std::string framePath(const std::string& path, unsigned frame) {
	const std::size_t dot = path.rfind('.');
	const std::size_t slash = path.rfind('/');
	const std::size_t cut = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? path.size() : dot;

	return path.substr(0, cut) + "-" + std::to_string(frame) + path.substr(cut);
}

} // namespace

std::optional<DemoArgs> parseArgs(int argc, char** argv, const char* usage, DemoArgs args) {
	const auto fail = [&](const std::string& why) -> std::optional<DemoArgs> {
		std::fprintf(stderr, "%s: %s\nusage: %s\n", argv[0], why.c_str(), usage);

		return std::nullopt;
	};

	// A demo takes the options its usage line names (whole words: "--s" is not "--size").
	const std::string_view names(usage);
	const auto named = [&](const std::string& option) {
		for(std::size_t at = names.find(option); at != std::string_view::npos; at = names.find(option, at + 1)) {
			const std::size_t end = at + option.size();

			if(end == names.size() || names[end] == ' ' || names[end] == ']') return true;
		}

		return false;
	};

	for(int i = 1; i < argc; i++) {
		const std::string arg = argv[i];
		const char* value = i + 1 < argc ? argv[i + 1] : nullptr;

		if(arg.starts_with("-") && !named(arg)) return fail("unknown option " + arg);

		if(arg == "--window") args.window = true;
		else if(arg == "--size" && value) {
			const std::optional<long> n = wholeNumber(value, 16, 8192);

			if(!n) return fail("--size wants a pixel count 16..8192, not '" + std::string(value) + "'");

			args.size = int(*n);
			i++;
		}
		else if(arg == "--frames" && value) {
			const std::optional<long> n = wholeNumber(value, 1, 10000);

			if(!n) return fail("--frames wants a count 1..10000, not '" + std::string(value) + "'");

			args.frames = unsigned(*n);
			i++;
		}
		else if(arg == "--cpu" && value) args.cpuOut = argv[++i];
		else if(arg == "--size" || arg == "--frames" || arg == "--cpu") return fail("option " + arg + " needs a value");
		else if(arg.starts_with("-")) args.flags.push_back(arg);
		else args.out = arg;
	}

	return args;
}

void renderToPNG(osg::Node* scene, const ViewOptions& options, const std::string& path) {
	osgSlug::HeadlessRenderer renderer(options.width, options.height, 3.3);

	aim(renderer.camera(), scene, options);
	renderer.setSceneData(scene);
	osgSlug::writePNG(*renderer.render(), path);
}

void present(osg::Node* scene, const ViewOptions& options, const DemoArgs& args) {
	if(args.window) {
		osgViewer::Viewer viewer;

		viewer.setUpViewInWindow(40, 40, options.width, options.height);
		viewer.setSceneData(scene);
		aim(viewer.getCamera(), scene, options);
		viewer.realize();

		// frame() and not run(): run() would add a trackball manipulator that re-aims the camera.
		while(!viewer.done()) viewer.frame();

		return;
	}

	osgSlug::HeadlessRenderer renderer(options.width, options.height, 3.3);

	aim(renderer.camera(), scene, options);
	renderer.setSceneData(scene);

	for(unsigned frame = 0; frame < args.frames; frame++) {
		const std::string path = args.frames == 1 ? args.out : framePath(args.out, frame);

		osgSlug::writePNG(*renderer.render(1, frame * args.frameSeconds), path);
		std::printf("wrote %s (%dx%d)\n", path.c_str(), options.width, options.height);
	}
}

osg::ref_ptr<osg::Node> compositeScene(osgSlug::Atlas& atlas, const slughorn::CompositeShape& composite) {
	atlas.build();
	atlas.packTextures();

	osg::ref_ptr<osgSlug::SSBOShapeDrawable> drawable = new osgSlug::SSBOShapeDrawable(&atlas, composite);

	drawable->compile();

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable.get());
	geode->setStateSet(atlas.createDefaultStateSet());

	return geode;
}

slughorn::CompositeShape placed(const slughorn::CompositeShape& composite, slughorn::slug_t x, slughorn::slug_t y, slughorn::slug_t scale) {
	slughorn::CompositeShape out = composite;

	for(slughorn::Layer& layer : out.layers) {
		layer.transform.x = layer.transform.x * scale + x;
		layer.transform.y = layer.transform.y * scale + y;
		layer.scale *= scale;
	}

	return out;
}

void writeCpuPNG(osg::Node* scene, const ViewOptions& options, const std::vector<CpuLayer>& composites, const std::string& path) {
	if(options.perspective || options.angleDegrees != 0) throw std::runtime_error("--cpu draws only the flat, unrotated view");

	const Window w = windowFor(scene, options);
	const double pixelsPerUnit = options.height / (2.0 * w.halfHeight);
	const slughorn::GridFrame frame{w.center.x() - w.halfHeight * w.aspect, w.center.y() + w.halfHeight, pixelsPerUnit, uint32_t(options.width), uint32_t(options.height)};
	osg::ref_ptr<osg::Image> image = new osg::Image;

	image->allocateImage(options.width, options.height, 1, GL_RGBA, GL_UNSIGNED_BYTE);

	// The background as the 8-bit clear stores it, then each composite source over it.
	std::vector<slughorn::Color> pixels(std::size_t(options.width) * std::size_t(options.height));
	const auto byte = [](float v) { return float(std::lround(v * 255.0f)) / 255.0f; };

	std::fill(pixels.begin(), pixels.end(), slughorn::Color{byte(options.background.r()), byte(options.background.g()), byte(options.background.b()), byte(options.background.a())});

	for(const auto& [atlas, composite] : composites) {
		const slughorn::render::ColorGrid grid = slughorn::render::renderComposite(*atlas, *composite, frame);

		for(std::size_t i = 0; i < pixels.size(); i++) {
			const slughorn::Color& s = grid.pixels[i];
			slughorn::Color& d = pixels[i];
			const float keep = 1.0f - s.a;

			d = {s.r + d.r * keep, s.g + d.g * keep, s.b + d.b * keep, s.a + d.a * keep};
		}
	}

	for(int row = 0; row < options.height; row++) {
		for(int col = 0; col < options.width; col++) {
			const slughorn::Color& c = pixels[std::size_t(row) * std::size_t(options.width) + std::size_t(col)];
			unsigned char* out = image->data(col, options.height - 1 - row);
			const float channels[4] = {c.r, c.g, c.b, c.a};

			for(int k = 0; k < 4; k++) out[k] = static_cast<unsigned char>(std::lround(std::clamp(channels[k], 0.0f, 1.0f) * 255.0f));
		}
	}

	osgSlug::writePNG(*image, path);
	std::printf("wrote %s (CPU renderer, %dx%d)\n", path.c_str(), options.width, options.height);
}

} // namespace example
