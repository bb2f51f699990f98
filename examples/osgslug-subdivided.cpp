// SubdividedDrawable (user guide 14.4): the same Canvas text wrapped around a cylinder and over a
// sphere. The mesh bends; the em coordinates come from the mesh's (u, v), so the coverage stays
// exact on the curved surface. Seen in perspective, tilted.
//
//   osgslug-subdivided [out.png] [--size N] [--window]

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <osg/Geode>
#include <osgSlug/SubdividedDrawable.hpp>
#include <slughorn/canvas.hpp>
#include <slughorn/freetype.hpp>

#include "headless_view.hpp"

namespace {

using namespace slughorn::literals;

constexpr double PI = std::numbers::pi;

// A text drawable whose flat layout box (u, v in [0, 1]) `place` maps onto a surface.
osg::ref_ptr<osgSlug::SSBOSubdividedDrawable> wrapped(osgSlug::Atlas* atlas, const slughorn::CompositeShape& text, osgSlug::PositionCallback place) {
	osg::ref_ptr<osgSlug::SSBOSubdividedDrawable> drawable = new osgSlug::SSBOSubdividedDrawable(atlas, text);

	drawable->setStepsU(24);
	drawable->setStepsV(4);
	drawable->setPositionCallback(std::move(place));
	drawable->compile();

	return drawable;
}

} // namespace

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/subdivided.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-subdivided [out.png] [--size N] [--window]", defaults);

	if(!args) return 2;

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas;
		const std::string font = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

		slughorn::freetype::loadAsciiFont(font, *atlas);

		const slughorn::FontMetrics metrics = slughorn::freetype::loadFontMetrics(font);
		slughorn::canvas::Canvas canvas(*atlas);

		canvas.text("around the cylinder", 1_cv, 0, 0, {1.0f, 0.8f, 0.35f, 1}, metrics);

		const slughorn::CompositeShape band = canvas.finalize();

		canvas.text("over a sphere", 1_cv, 0, 0, {0.45f, 0.85f, 1.0f, 1}, metrics);

		const slughorn::CompositeShape cap = canvas.finalize();

		atlas->build();
		atlas->packTextures();

		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->setStateSet(atlas->createDefaultStateSet());

		// A cylinder of radius 2 at x = -3 (axis y): the text's width around 126 degrees of it, facing +z.
		geode->addDrawable(wrapped(atlas.get(), band, [](slughorn::slug_t u, slughorn::slug_t v) {
			const double a = PI * (0.7 * u - 0.35);

			return osgSlug::Vec3(slughorn::cv(-3 + 2 * std::sin(a)), slughorn::cv(1.2 * v), slughorn::cv(2 * std::cos(a)));
		}).get());

		// A band of latitude on a sphere of radius 2 at x = 3: u around 108 degrees, v 30 degrees up.
		geode->addDrawable(wrapped(atlas.get(), cap, [](slughorn::slug_t u, slughorn::slug_t v) {
			const double lon = PI * (0.6 * u - 0.3);
			const double lat = PI * (v / 6.0 - 1.0 / 12);

			return osgSlug::Vec3(slughorn::cv(3 + 2 * std::cos(lat) * std::sin(lon)), slughorn::cv(2 * std::sin(lat)), slughorn::cv(2 * std::cos(lat) * std::cos(lon)));
		}).get());

		example::ViewOptions view;

		view.width = args->size;
		view.height = args->size / 2;
		view.perspective = true;
		view.tiltDegrees = 20;
		example::present(geode.get(), view, *args);
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-subdivided: %s\n", e.what());

		return 1;
	}

	return 0;
}
