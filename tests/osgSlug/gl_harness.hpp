#pragma once

// Shared by the GL tests: one headless renderer per image size, scenes aimed through an
// explicit model-view-projection, and the CPU renderer's coverage for the same pixels.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <osg/Geode>
#include <osg/Image>
#include <osg/Matrixd>
#include <osg/Notify>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/HeadlessRenderer.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <slughorn/composite_render.hpp>
#include <slughorn/freetype.hpp>
#include <slughorn/render.hpp>

#include "gl_debug_check.hpp"

namespace osgSlug::test {

// Collects what osg::notify says.
class NoticeLog: public osg::NotifyHandler {
public:
	void notify(osg::NotifySeverity, const char* message) override {
		std::lock_guard<std::mutex> lock(_mutex);

		_text += message;
	}

	std::string text() {
		std::lock_guard<std::mutex> lock(_mutex);

		return _text;
	}

private:
	std::mutex _mutex;
	std::string _text;
};

// One renderer (EGL debug context + viewer) per size, kept for the whole test run.
inline HeadlessRenderer& renderer(int width, int height) {
	static std::map<std::pair<int, int>, std::unique_ptr<TestRenderer>> renderers;
	auto& slot = renderers[{width, height}];

	if(!slot) slot = std::make_unique<TestRenderer>(width, height, 4.3);

	return *slot;
}

// DejaVu Sans printable ASCII, built and packed once for the test run.
inline osgSlug::Atlas* asciiFontAtlas() {
	static osg::ref_ptr<osgSlug::Atlas> atlas = [] {
		osg::ref_ptr<osgSlug::Atlas> a = new osgSlug::Atlas(512);

		slughorn::freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", *a);
		a->build();
		a->packTextures();

		return a;
	}();

	return atlas.get();
}

// A composite of one layer drawing `key` at `scale`, placed at `at`.
inline slughorn::CompositeShape singleLayer(const slughorn::Key& key, slughorn::slug_t scale = 1, slughorn::Transform at = {}) {
	slughorn::CompositeShape c;
	slughorn::Layer layer;

	layer.key = key;
	layer.scale = scale;
	layer.transform = at;
	c.layers.push_back(layer);

	return c;
}

enum class Path { SSBO, GL3 };

inline const char* pathName(Path path) {
	return path == Path::SSBO ? "SSBO" : "GL3";
}

// A compiled drawable of either path with its atlas' state merged in.
inline osg::ref_ptr<osgSlug::ShapeDrawable> makeDrawable(Path path, osgSlug::Atlas* atlas, const slughorn::CompositeShape& composite) {
	osg::ref_ptr<osgSlug::ShapeDrawable> d;

	if(path == Path::SSBO) d = new osgSlug::SSBOShapeDrawable(atlas, composite);
	else d = new osgSlug::GL3ShapeDrawable(atlas, composite);

	d->compile();
	d->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());

	return d;
}

inline osg::ref_ptr<osg::Geode> geodeOf(osg::Drawable* drawable) {
	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable);

	return geode;
}

// Where the camera looks: view and projection; the image is width x height.
struct View {
	osg::Matrixd view;
	osg::Matrixd projection;
	int width = 64;
	int height = 64;

	// An orthographic window onto the z = 0 plane: the same pixels as slughorn::GridFrame.
	static View ortho(const slughorn::GridFrame& frame) {
		View v;
		const double right = frame.left + frame.width / frame.pixelsPerEm;
		const double bottom = frame.top - frame.height / frame.pixelsPerEm;

		v.projection = osg::Matrixd::ortho(frame.left, right, bottom, frame.top, -1.0, 1.0);
		v.width = int(frame.width);
		v.height = int(frame.height);

		return v;
	}
};

inline osg::ref_ptr<osg::Image> render(osg::Node* scene, const View& view, double simulationTime = 0.0) {
	HeadlessRenderer& r = renderer(view.width, view.height);

	r.camera()->setViewMatrix(view.view);
	r.camera()->setProjectionMatrix(view.projection);
	r.setSceneData(scene);

	osg::ref_ptr<osg::Image> image = r.render(1, simulationTime);

	r.setSceneData(nullptr);

	return image;
}

// The RGBA bytes of pixel (row from the top, col) of a GL image (row 0 at the bottom).
inline const unsigned char* pixel(const osg::Image& image, int rowFromTop, int col) {
	return image.data(unsigned(col), unsigned(image.t() - 1 - rowFromTop));
}

// Channel c (0 r, 1 g, 2 b, 3 a) of pixel (row from the top, col) in [0, 1].
inline float channel(const osg::Image& image, int rowFromTop, int col, int c) {
	return float(pixel(image, rowFromTop, col)[c]) / 255.0f;
}

// The alpha channel of a rendered image as a coverage grid (row 0 at the top).
inline slughorn::render::Grid alphaGrid(const osg::Image& image, uint32_t width, uint32_t height) {
	slughorn::render::Grid grid;

	grid.width = width;
	grid.height = height;
	grid.pixels.resize(std::size_t(width) * height);

	for(uint32_t row = 0; row < height; row++) {
		for(uint32_t col = 0; col < width; col++) grid.at(row, col) = channel(image, int(row), int(col), 3);
	}

	return grid;
}

// The object-space point on z = 0 seen at window position (wx, wy) (pixels, y up from the bottom).
inline osg::Vec3d unprojectWindow(const View& view, double wx, double wy) {
	const osg::Matrixd toWindow = view.view * view.projection * osg::Matrixd::translate(1.0, 1.0, 1.0) * osg::Matrixd::scale(0.5 * view.width, 0.5 * view.height, 0.5);
	const osg::Matrixd inverse = osg::Matrixd::inverse(toWindow);
	const osg::Vec3d nearPoint = osg::Vec3d(wx, wy, 0.0) * inverse;
	const osg::Vec3d farPoint = osg::Vec3d(wx, wy, 1.0) * inverse;
	const double t = nearPoint.z() / (nearPoint.z() - farPoint.z());

	return nearPoint + (farPoint - nearPoint) * t;
}

// The object-space point on z = 0 seen at the center of pixel (row from the top, col).
inline osg::Vec3d unproject(const View& view, int rowFromTop, int col) {
	return unprojectWindow(view, col + 0.5, view.height - rowFromTop - 0.5);
}

// The CPU renderer's banded coverage of a shape placed at `origin` with `scale`, at every pixel
// of `view` (row 0 at the top), in `quality`. Pixels per em come from the local screen scale at
// each pixel.
inline slughorn::render::Grid cpuCoverage(const slughorn::render::Sampler& sampler, const View& view, osg::Vec2d origin, double scale,
	slughorn::render::Quality quality = slughorn::render::Quality::Rays) {
	slughorn::render::Grid grid;

	grid.width = uint32_t(view.width);
	grid.height = uint32_t(view.height);
	grid.pixels.resize(grid.width * grid.height);

	for(int row = 0; row < view.height; row++) {
		for(int col = 0; col < view.width; col++) {
			const osg::Vec3d p = unproject(view, row, col);
			const osg::Vec3d px = unproject(view, row, col + 1);
			const osg::Vec3d py = unproject(view, row + 1, col);
			// Em units per pixel along the screen axes; their geometric mean is the scale.
			const double emPerPixel = std::sqrt((px - p).length() * (py - p).length()) / scale;
			const double emX = (p.x() - origin.x()) / scale;
			const double emY = (p.y() - origin.y()) / scale;

			const slughorn::slug_t x = slughorn::cv(emX);
			const slughorn::slug_t y = slughorn::cv(emY);
			const slughorn::slug_t ppem = slughorn::cv(1.0 / emPerPixel);

			grid.at(uint32_t(row), uint32_t(col)) =
				(quality == slughorn::render::Quality::Exact ? sampler.renderSampleExact(x, y, ppem) : sampler.renderSampleBanded(x, y, ppem)).fill;
		}
	}

	return grid;
}

// Pixels whose alpha is above `threshold` (in 1/255 steps).
inline int litPixels(const osg::Image& image, int threshold) {
	int lit = 0;

	for(int row = 0; row < image.t(); row++)
		for(int col = 0; col < image.s(); col++) lit += pixel(image, row, col)[3] > threshold;

	return lit;
}

// Whether two images hold the same bytes.
inline bool samePixels(const osg::Image& a, const osg::Image& b) {
	return a.getTotalSizeInBytes() == b.getTotalSizeInBytes() && std::equal(a.data(), a.data() + a.getTotalSizeInBytes(), b.data());
}

// The largest difference, in 1/255 steps over all four channels, between an RGBA image and the
// CPU composite renderer's grid of the same pixels (row 0 at the top).
inline int worstChannelDifference(const osg::Image& image, const slughorn::render::ColorGrid& expected) {
	int worst = 0;

	for(uint32_t row = 0; row < expected.height; row++) {
		for(uint32_t col = 0; col < expected.width; col++) {
			const slughorn::Color& want = expected.at(row, col);
			const unsigned char* got = pixel(image, int(row), int(col));
			const float channels[4] = {want.r, want.g, want.b, want.a};

			for(int c = 0; c < 4; c++) worst = std::max(worst, std::abs(int(std::lround(channels[c] * 255)) - int(got[c])));
		}
	}

	return worst;
}

// How far an image channel is from a coverage grid, in 1/255 steps.
struct Difference {
	int max = 0;
	double mean = 0;
	std::vector<int> histogram = std::vector<int>(256, 0); // pixels per |difference| in 1/255
	int litPixels = 0;                                     // pixels with coverage > 0

	std::string summary() const {
		std::string s = "max " + std::to_string(max) + "/255, mean " + std::to_string(mean) + "/255, histogram";

		for(int i = 0; i <= max; i++) {
			if(histogram[std::size_t(i)]) s += " " + std::to_string(i) + ":" + std::to_string(histogram[std::size_t(i)]);
		}

		return s;
	}
};

inline Difference compare(const osg::Image& image, const slughorn::render::Grid& expected, int c = 3, float gain = 1.0f) {
	Difference d;
	double sum = 0;

	for(uint32_t row = 0; row < expected.height; row++) {
		for(uint32_t col = 0; col < expected.width; col++) {
			const int want = int(std::lround(expected.at(row, col) * gain * 255.0f));
			const int got = int(pixel(image, int(row), int(col))[c]);
			const int diff = std::abs(want - got);

			d.max = std::max(d.max, diff);
			d.histogram[std::size_t(diff)]++;
			sum += diff;

			if(expected.at(row, col) > 0) d.litPixels++;
		}
	}

	d.mean = sum / double(expected.width * expected.height);

	return d;
}

} // namespace osgSlug::test
