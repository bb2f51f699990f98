// Dilation: each quad grows just far enough that every pixel with coverage is drawn. A sweep of
// in-plane rotations, tilts and sizes, each view aimed at a corner of a glyph's quad, where the
// fringe is widest, for every pixel whose footprint the quads are made for (below), compared
// with the same shader on a quad grown by two ems: the unclipped coverage (the shader's result at
// a pixel does not depend on the quad around it, and the CPU renderer's isotropic filter is not
// the shader's per-axis one under steep perspective).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include <slughorn/freetype.hpp>

#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;

constexpr int SIZE = 48;

// How far (ems) the reference quad grows: beyond every fringe of the sweep.
constexpr slughorn::slug_t REFERENCE_EXPAND = 2.0f;

// The pixel footprints the quads are made for: at most MAX_STRETCH times longer than wide
// (slug_vertex.glsl's SLUG_MAX_STRETCH), and shorter than the shape. Near the horizon of a steep
// view a footprint reaches toward infinity and holds the whole shape: no quad short of the
// horizon holds every such pixel.
constexpr double MAX_STRETCH = 16.0;

// The footprint of pixel (row, col) as the fragment stage sees it, from the local steps across
// its 2 x 2 block (derivatives are taken per block): its extent along each local axis (ems)
// and how much longer than wide it is; infinite where the block sees past the horizon.
struct Footprint {
	double extentX = std::numeric_limits<double>::infinity();
	double extentY = std::numeric_limits<double>::infinity();
	double stretch = std::numeric_limits<double>::infinity();
};

Footprint footprintOf(const View& view, int row, int col) {
	const int windowY = view.height - 1 - row;
	const int row0 = view.height - 1 - (windowY & ~1);
	const int col0 = col & ~1;
	const osg::Matrixd toWorld = osg::Matrixd::inverse(view.view);
	const osg::Vec3d eye = osg::Vec3d() * toWorld;
	const osg::Vec3d forward = osg::Vec3d(0, 0, -1) * toWorld - eye;
	const osg::Vec3d p = unproject(view, row0, col0);
	const osg::Vec3d px = unproject(view, row0, col0 + 1);
	const osg::Vec3d py = unproject(view, row0 - 1, col0);
	Footprint f;

	for(const osg::Vec3d& q : {p, px, py}) {
		if((q - eye) * forward <= 0.0) return f;
	}

	const osg::Vec3d stepX = px - p;
	const osg::Vec3d stepY = py - p;
	const double area = std::abs(stepX.x() * stepY.y() - stepX.y() * stepY.x());

	f.extentX = std::hypot(stepX.x(), stepY.x());
	f.extentY = std::hypot(stepX.y(), stepY.y());

	if(area > 0.0) f.stretch = f.extentX * f.extentY / area;

	return f;
}

osgSlug::Atlas* glyphAtlas() {
	static osg::ref_ptr<osgSlug::Atlas> atlas = [] {
		osg::ref_ptr<osgSlug::Atlas> a = new osgSlug::Atlas(512);

		slughorn::freetype::loadFontGlyphs(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", {'g', 'W', 'o'}, *a);
		a->build();
		a->packTextures();

		return a;
	}();

	return atlas.get();
}

// A perspective view of the z = 0 plane aimed at `target`: `pixelsPerEm` at the target seen
// face on, the view direction tilted by `tilt` from the plane's normal, the image's up rotated
// by `rotation` in the plane.
View tiltedView(osg::Vec3d target, double pixelsPerEm, double tilt, double rotation) {
	const double fovy = 30.0;
	const double distance = 0.5 * SIZE / (pixelsPerEm * std::tan(fovy * std::numbers::pi / 360.0));
	const osg::Vec3d up(-std::sin(rotation), std::cos(rotation), 0.0);
	const osg::Vec3d eye = target + (osg::Vec3d(0, 0, std::cos(tilt)) - up * std::sin(tilt)) * distance;
	View view;

	view.view = osg::Matrixd::lookAt(eye, target, up);
	view.projection = osg::Matrixd::perspective(fovy, 1.0, distance * 0.01, distance * 100.0);
	view.width = SIZE;
	view.height = SIZE;

	return view;
}

struct Sweep {
	int views = 0;
	int coveredPixels = 0;
	int missing = 0;
	std::string firstMissing;
};

// The compiled drawable of one layer drawing `key` at the origin (scale 1, em units).
// The variants whose fringes differ (slug_vertex.glsl's SLUG_FRINGE).
enum class Mode { Plain, Text, Exact, Footprint };

const char* modeName(Mode mode) {
	switch(mode) {
	case Mode::Plain: return "";
	case Mode::Text: return " (text mode)";
	case Mode::Exact: return " (exact area)";
	case Mode::Footprint: return " (footprint pieces)";
	}

	return "";
}

osg::ref_ptr<osgSlug::ShapeDrawable> glyphDrawable(Path path, const slughorn::Key& key, slughorn::slug_t expand, Mode mode, bool showQuads) {
	slughorn::CompositeShape composite;
	slughorn::Layer layer;

	layer.key = key;
	layer.expand = expand;
	composite.layers.push_back(layer);

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(path, glyphAtlas(), composite);

	if(mode == Mode::Text) osgSlug::setTextMode(drawable->getOrCreateStateSet(), true);
	if(mode == Mode::Exact) osgSlug::setQualityMode(drawable->getOrCreateStateSet(), osgSlug::QualityMode::Exact);
	if(mode == Mode::Footprint) osgSlug::setFootprintPieces(drawable->getOrCreateStateSet(), 8);

	// Debug mode 6: every drawn pixel is visible (gray where its coverage is 0).
	if(showQuads) osgSlug::setDebugMode(drawable->getOrCreateStateSet(), 6);

	return drawable;
}

// Counts, over every view of the sweep, the pixels that the reference covers (a nonzero 8-bit
// alpha) and the drawable with its own quad does not draw.
Sweep sweep(Path path, const slughorn::Key& key, Mode mode) {
	const osg::ref_ptr<osg::Geode> drawn = geodeOf(glyphDrawable(path, key, slughorn::DEFAULT_EXPAND, mode, true).get());
	const osg::ref_ptr<osg::Geode> reference = geodeOf(glyphDrawable(path, key, REFERENCE_EXPAND, mode, false).get());
	const slughorn::Shape& shape = *glyphAtlas()->getShape(key);
	const slughorn::Quad quad = shape.computeQuad({}, 1, slughorn::DEFAULT_EXPAND);
	const double shapeSize = std::max(double(shape.width), double(shape.height));
	const auto madeFor = [&](const Footprint& f) { return f.stretch <= MAX_STRETCH && std::max(f.extentX, f.extentY) < shapeSize; };
	const osg::Vec3d corners[4] = {{quad.x0, quad.y0, 0}, {quad.x1, quad.y0, 0}, {quad.x1, quad.y1, 0}, {quad.x0, quad.y1, 0}};
	Sweep result;

	for(double pixelsPerEm : {8.0, 24.0, 100.0, 1000.0}) {
		for(double tiltDegrees : {0.0, 45.0, 70.0, 85.0}) {
			for(int rotationDegrees = 0; rotationDegrees < 360; rotationDegrees += 15) {
				// Off the corner by a fraction of a pixel, so pixel centers do not line up with the quad.
				const osg::Vec3d target = corners[(rotationDegrees / 15) % 4] + osg::Vec3d(0.37, 0.21, 0.0) / pixelsPerEm;
				const View view = tiltedView(target, pixelsPerEm, tiltDegrees * std::numbers::pi / 180.0, rotationDegrees * std::numbers::pi / 180.0);
				const osg::ref_ptr<osg::Image> covered = render(reference.get(), view);
				const osg::ref_ptr<osg::Image> image = render(drawn.get(), view);

				result.views++;

				for(int row = 0; row < SIZE; row++) {
					for(int col = 0; col < SIZE; col++) {
						if(channel(*covered, row, col, 3) == 0.0f || !madeFor(footprintOf(view, row, col))) continue;

						result.coveredPixels++;

						if(channel(*image, row, col, 3) > 0.0f) continue;

						if(result.missing++ == 0)
							result.firstMissing = std::to_string(int(pixelsPerEm)) + " px/em, tilt " + std::to_string(int(tiltDegrees)) + ", rotation " + std::to_string(rotationDegrees) +
								": pixel (" + std::to_string(row) + ", " + std::to_string(col) + ") alpha " + std::to_string(channel(*covered, row, col, 3));
					}
				}
			}
		}
	}

	return result;
}

class Dilation: public testing::TestWithParam<Path> {};

TEST_P(Dilation, EveryCoveredPixelIsDrawn) {
	for(Mode mode : {Mode::Plain, Mode::Text, Mode::Exact, Mode::Footprint}) {
		for(uint32_t c : {uint32_t('g'), uint32_t('W')}) {
			const Sweep s = sweep(GetParam(), slughorn::Key(c), mode);
			const std::string what = std::string(1, char(c)) + modeName(mode);

			EXPECT_EQ(s.missing, 0) << what << ": " << s.missing << " of " << s.coveredPixels << " covered pixels in " << s.views << " views not drawn; first at " << s.firstMissing;
			EXPECT_GT(s.coveredPixels, s.views * 20) << what;
		}
	}
}

INSTANTIATE_TEST_SUITE_P(Paths, Dilation, testing::Values(Path::SSBO, Path::GL3), [](const testing::TestParamInfo<Path>& info) { return std::string(pathName(info.param)); });

} // namespace
