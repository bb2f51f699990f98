// The smallest osgSlug scene: one triangle authored on a Canvas, one drawable, one PNG.
//
//   osgslug-simple [out.png] [--size N] [--window] [--cpu ref.png]

#include <cstdio>

#include <osg/Geode>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <slughorn/canvas.hpp>

#include "headless_view.hpp"

using namespace slughorn::literals;

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/simple.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-simple [out.png] [--size N] [--window] [--cpu ref.png]", defaults);

	if(!args) return 2;

	try {
		// 1. Describe the shape: a Canvas path committed as one layer of a composite.
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas;
		slughorn::canvas::Canvas canvas(*atlas);

		canvas.beginPath().moveTo(0.5_cv, 0.9_cv).lineTo(0.9_cv, 0.1_cv).lineTo(0.1_cv, 0.1_cv).closePath();
		canvas.fill({0.95f, 0.35f, 0.25f, 1.0f});

		const slughorn::CompositeShape triangle = canvas.finalize("triangle");

		// 2. Bake the curves and bands, then upload them (the textures and the shape buffer).
		atlas->build();
		atlas->packTextures();

		// 3. One drawable per composite, under the atlas' shared state (program, textures).
		osg::ref_ptr<osgSlug::SSBOShapeDrawable> drawable = new osgSlug::SSBOShapeDrawable(atlas.get(), triangle);

		drawable->compile();

		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->addDrawable(drawable.get());
		geode->setStateSet(atlas->createDefaultStateSet());

		example::ViewOptions view;

		view.width = view.height = args->size;
		example::present(geode.get(), view, *args);

		if(!args->cpuOut.empty()) example::writeCpuPNG(geode.get(), view, {{atlas.get(), &triangle}}, args->cpuOut);
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-simple: %s\n", e.what());

		return 1;
	}

	return 0;
}
