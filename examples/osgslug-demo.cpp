// The main demo: a headless osgSlug scene (DejaVu text and a Cairo-drawn star with gradients)
// rendered through EGL into a PNG.
//
//   osgslug-demo [out.png] [--gl3] [--size N]

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include <cairo.h>
#include <osg/Geode>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <slughorn/cairo.hpp>
#include <slughorn/freetype.hpp>

#include "headless_view.hpp"

namespace {

using slughorn::slug_t;

// A five-pointed star in a ring, centered on its local origin (Origin::Centered).
void addStar(slughorn::Atlas& atlas) {
	cairo_surface_t* surface = cairo_recording_surface_create(CAIRO_CONTENT_ALPHA, nullptr);
	cairo_t* cr = cairo_create(surface);

	for(int i = 0; i < 10; i++) {
		const double angle = std::numbers::pi / 2 + i * std::numbers::pi / 5;
		const double r = i % 2 == 0 ? 1.0 : 0.45;

		if(i == 0) cairo_move_to(cr, r * std::cos(angle), r * std::sin(angle));
		else cairo_line_to(cr, r * std::cos(angle), r * std::sin(angle));
	}

	cairo_close_path(cr);
	// A ring around it: two opposite arcs (nonzero winding leaves the hole).
	cairo_new_sub_path(cr);
	cairo_arc(cr, 0, 0, 1.25, 0, 2 * std::numbers::pi);
	cairo_new_sub_path(cr);
	cairo_arc_negative(cr, 0, 0, 1.1, 2 * std::numbers::pi, 0);

	slughorn::cairo::loadShape(cr, atlas, slughorn::Key("star"), 1.0f, true, slughorn::Origin(slughorn::Origin::Type::Centered));

	cairo_destroy(cr);
	cairo_surface_destroy(surface);
}

} // namespace

int main(int argc, char** argv) {
	std::string out = "out/demo.png";
	bool gl3 = false;
	int size = 1024;

	for(int i = 1; i < argc; i++) {
		if(!std::strcmp(argv[i], "--gl3")) gl3 = true;
		else if(!std::strcmp(argv[i], "--size") && i + 1 < argc) size = std::atoi(argv[++i]);
		else if(argv[i][0] == '-') {
			std::fprintf(stderr, "usage: osgslug-demo [out.png] [--gl3] [--size N]\n");
			return 2;
		}
		else out = argv[i];
	}

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
		const std::string text = "slughorn + osgSlug";

		slughorn::freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", *atlas);

		addStar(*atlas);
		const std::vector<slughorn::GradientStop> warm = {{0.0f, {1.0f, 0.95f, 0.4f, 1}}, {0.6f, {1.0f, 0.45f, 0.1f, 1}}, {1.0f, {0.7f, 0.05f, 0.3f, 1}}};
		const uint32_t radial = atlas->addGradient({slughorn::GradientInfo::Type::Radial, warm, slughorn::buildRadialGradientMatrix(0, 0, 1.25f), 0});

		atlas->build();
		atlas->packTextures();

		// One composite: the text along a baseline, then two stars with gradient fills.
		slughorn::CompositeShape scene;
		const slug_t fontSize = 1.0f;
		double penX = 0;

		for(char ch : text) {
			const slughorn::Shape* glyph = atlas->getShape(slughorn::Key(uint32_t(ch)));

			if(!glyph) continue;

			slughorn::Layer layer;

			layer.key = glyph->key;
			layer.scale = fontSize;
			layer.transform = {slughorn::cv(penX), 0, 0};
			layer.color = {0.92f, 0.94f, 1.0f, 1.0f};
			scene.layers.push_back(layer);
			penX += double(glyph->advance) * fontSize;
		}

		for(int i = 0; i < 2; i++) {
			slughorn::Layer star;

			star.key = slughorn::Key("star");
			star.gradientId = radial;
			star.scale = 0.55f;
			star.transform = {slughorn::cv(i == 0 ? -0.9 : penX + 0.9), 0.35f, 0};
			star.color.a = i == 0 ? 1.0f : 0.8f;
			scene.layers.push_back(star);
		}

		osg::ref_ptr<osgSlug::ShapeDrawable> drawable;

		if(gl3) drawable = new osgSlug::GL3ShapeDrawable(atlas.get(), scene);
		else drawable = new osgSlug::SSBOShapeDrawable(atlas.get(), scene);

		drawable->compile();
		drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());

		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->addDrawable(drawable.get());

		example::ViewOptions view;

		view.width = size;
		view.height = size / 4;
		example::renderToPNG(geode.get(), view, out);
		std::printf("wrote %s (%dx%d, %s path, %zu layers)\n", out.c_str(), view.width, view.height, gl3 ? "GL3" : "SSBO", scene.layers.size());
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-demo: %s\n", e.what());
		return 1;
	}

	return 0;
}
