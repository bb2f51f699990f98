// The six debug modes (user guide 16.2.1) side by side on one glyph ('@'), after the plain rendering:
// 0 normal, 1 band checkerboard, 2 band edges, 3 quad border, 4 iteration heatmap, 5 heatmap +
// band grid, 6 quad extent.
//
//   osgslug-debug [out.png] [--size N] [--window]

#include <cstdio>

#include <osg/Geode>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <slughorn/freetype.hpp>

#include "headless_view.hpp"

using namespace slughorn::literals;

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/debug.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-debug [out.png] [--size N] [--window]", defaults);

	if(!args) return 2;

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas;

		slughorn::freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", *atlas);
		atlas->build();
		atlas->packTextures();

		const slughorn::CompositeShape one = osgSlug::ShapeDrawable::compositeFor(*atlas, slughorn::Key('@'));
		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->setStateSet(atlas->createDefaultStateSet());

		// Seven copies of the glyph 1.1 em apart, each drawable with its own mode on its StateSet.
		for(int mode = 0; mode <= 6; mode++) {
			osg::ref_ptr<osgSlug::SSBOShapeDrawable> drawable = new osgSlug::SSBOShapeDrawable(atlas.get(), example::placed(one, slughorn::cv(1.1 * mode), 0_cv, 1_cv));

			drawable->compile();

			if(mode != 0) osgSlug::setDebugMode(drawable->getOrCreateStateSet(), mode);

			geode->addDrawable(drawable.get());
		}

		example::ViewOptions view;

		view.width = args->size;
		view.height = args->size / 6;
		example::present(geode.get(), view, *args);
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-debug: %s\n", e.what());

		return 1;
	}

	return 0;
}
