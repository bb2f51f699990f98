#include <gtest/gtest.h>

#include <cmath>

#include <osgSlug/SubdividedDrawable.hpp>
#include <slughorn/freetype.hpp>

#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;
using slughorn::slug_t;

osgSlug::Atlas* glyphAtlas() {
	static osg::ref_ptr<osgSlug::Atlas> atlas = [] {
		osg::ref_ptr<osgSlug::Atlas> a = new osgSlug::Atlas(256);

		slughorn::freetype::loadFontGlyphs(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", {'S', 'l', 'u', 'g'}, *a);
		a->build();
		a->packTextures();

		return a;
	}();

	return atlas.get();
}

// "Slug" laid out along a baseline at `scale` object units per em.
slughorn::CompositeShape word(osgSlug::Atlas* atlas, double scale) {
	slughorn::CompositeShape c;
	double pen = 0;

	for(char ch : std::string("Slug")) {
		const slughorn::Shape* glyph = atlas->getShape(slughorn::Key(uint32_t(ch)));
		slughorn::Layer layer;

		layer.key = glyph->key;
		layer.scale = slug_t(scale);
		layer.transform = {slug_t(pen), 0, 0};
		c.layers.push_back(layer);
		pen += glyph->advance * scale;
	}

	return c;
}

template<class Drawable>
osg::ref_ptr<osg::Image> draw(Drawable* drawable, osgSlug::Atlas* atlas, const View& view) {
	drawable->compile();
	drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable);

	return render(geode.get(), view);
}

// A subdivided drawable whose callback keeps the layout flat draws the flat drawable's pixels.
TEST(SubdividedDrawable, FlatCallbackEqualsTheFlatDrawable) {
	osgSlug::Atlas* atlas = glyphAtlas();
	const slughorn::CompositeShape c = word(atlas, 24);
	const slughorn::GridFrame frame{-2.0 / 24, 22.0 / 24, 24, 72, 32};
	const View view = View::ortho({frame.left * 24, frame.top * 24, 1, frame.width, frame.height});

	osg::ref_ptr<osgSlug::SSBOShapeDrawable> flat = new osgSlug::SSBOShapeDrawable(atlas, c);
	osg::ref_ptr<osg::Image> expected = draw(flat.get(), atlas, view);
	const osg::BoundingBox box = flat->getBoundingBox();

	for(bool gl3 : {false, true}) {
		osg::ref_ptr<osgSlug::ShapeDrawable> mesh;
		const osgSlug::PositionCallback same = [box](slug_t u, slug_t v) {
			return osgSlug::Vec3(box.xMin() + u * (box.xMax() - box.xMin()), box.yMin() + v * (box.yMax() - box.yMin()), 0);
		};

		if(gl3) {
			auto* d = new osgSlug::GL3SubdividedDrawable(atlas, c);

			d->setStepsU(8);
			d->setStepsV(3);
			d->setPositionCallback(same);
			mesh = d;
		}

		else {
			auto* d = new osgSlug::SSBOSubdividedDrawable(atlas, c);

			d->setStepsU(8);
			d->setStepsV(3);
			d->setPositionCallback(same);
			mesh = d;
		}

		osg::ref_ptr<osg::Image> image = draw(mesh.get(), atlas, view);
		int worst = 0;
		int lit = 0;

		for(int i = 0; i < view.width * view.height * 4; i++) {
			worst = std::max(worst, std::abs(int(image->data()[i]) - int(expected->data()[i])));
			lit += i % 4 == 3 && expected->data()[i] > 0;
		}

		EXPECT_GT(lit, 300);
		EXPECT_LE(worst, 2) << (gl3 ? "GL3" : "SSBO");
		EXPECT_EQ(mesh->verticesPerLayer(), 9u * 4u);
		EXPECT_EQ(mesh->layerOfPrimitive(2 * 8 * 3 * 2 + 5), 2u);
	}

	osg::ref_ptr<osgSlug::SSBOSubdividedDrawable> none = new osgSlug::SSBOSubdividedDrawable;

	EXPECT_THROW(none->setStepsU(0), std::invalid_argument);
}

// Text wrapped on a cylinder (axis y, radius R, seen from +z orthographically): at pixels near
// the middle, where the surface faces the viewer, coverage is the CPU renderer's for the
// mapped point; the mesh bounds hold the bulge.
TEST(SubdividedDrawable, CylinderKeepsCoverageExact) {
	osgSlug::Atlas* atlas = glyphAtlas();
	const double scale = 24;
	const slughorn::CompositeShape c = word(atlas, scale);
	osg::ref_ptr<osgSlug::SSBOShapeDrawable> flat = new osgSlug::SSBOShapeDrawable(atlas, c);

	flat->compile();

	const osg::BoundingBox box = flat->getBoundingBox();
	const double width = box.xMax() - box.xMin();
	const double span = 1.2;  // radians of the cylinder the word covers
	const double r = width / span;

	osg::ref_ptr<osgSlug::SSBOSubdividedDrawable> mesh = new osgSlug::SSBOSubdividedDrawable(atlas, c);

	mesh->setStepsU(32);
	mesh->setStepsV(2);
	mesh->setPositionCallback([&](slug_t u, slug_t v) {
		const double angle = (u - 0.5) * span;

		return osgSlug::Vec3(float(r * std::sin(angle)), float(box.yMin() + v * (box.yMax() - box.yMin())), float(r * std::cos(angle) - r));
	});

	View view;

	view.width = 96;
	view.height = 40;
	view.projection = osg::Matrixd::ortho(-48, 48, box.yMin() - 6, box.yMin() - 6 + 40, -2 * r, 2 * r);

	osg::ref_ptr<osg::Image> image = draw(mesh.get(), atlas, view);
	const osg::BoundingBox meshBox = mesh->getBoundingBox();

	EXPECT_LT(meshBox.zMin(), -0.1 * r) << "the bounds hold the bend";
	EXPECT_NEAR(meshBox.xMax() - meshBox.xMin(), 2 * r * std::sin(span / 2), 1.0);

	// Pixels within a fifth of the word's width of the middle: the surface is within 2% of facing.
	int worst = 0;
	int lit = 0;

	for(int row = 0; row < view.height; row++) {
		for(int col = 0; col < view.width; col++) {
			const osg::Vec3d p = unproject(view, row, col);

			if(std::abs(p.x()) > 0.2 * width / 2) continue;

			// Screen x = r sin(angle): back to the flat layout's x, then to the glyph's em.
			const double angle = std::asin(p.x() / r);
			const double flatX = box.xMin() + (angle / span + 0.5) * width;
			const double ppem = scale * std::cos(angle);
			float want = 0;

			for(const slughorn::Layer& layer : c.layers) {
				const slughorn::render::Sampler s = slughorn::render::decode(*atlas, layer.key);

				want += s.renderSampleBanded(slughorn::cv((flatX - layer.transform.x) / scale), slughorn::cv(p.y() / scale), slughorn::cv(ppem)).fill;
			}

			const int got = image->data(unsigned(col), unsigned(view.height - 1 - row))[3];

			worst = std::max(worst, std::abs(int(std::lround(std::min(want, 1.0f) * 255)) - got));
			lit += got > 0;
		}
	}

	std::printf("    cylinder, middle fifth: max %d/255 over %d lit pixels\n", worst, lit);
	EXPECT_GT(lit, 40);
	EXPECT_LE(worst, 6);
}

} // namespace
