// Runtime mutation through the SSBO layer buffer (user guide 14.1): each frame an update callback
// recolors layers, sets an effect id and hides one layer; only the changed 64-byte records are
// uploaded (dirtyLayers), no vertex is rebuilt.
//
//   osgslug-ssbo [out.png] [--size N] [--window] [--frames N]   (frames are 0.25 s apart)

#include <cmath>
#include <cstdio>

#include <osg/Geode>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <slughorn/canvas.hpp>

#include "headless_view.hpp"

namespace {

using namespace slughorn::literals;

constexpr std::size_t TILES = 5;

// A fully saturated color of hue h (turns).
slughorn::Color hue(double h) {
	const auto channel = [&](double offset) { return slughorn::cv(0.5 + 0.5 * std::cos(2 * 3.14159265358979 * (h + offset))); };

	return {channel(0.0), channel(-1.0 / 3), channel(1.0 / 3), 1};
}

// What the layers show at simulation time t: the hues move along the row, the middle tile turns
// to an angle set each frame (effect 9, rotate), and one tile at a time is hidden.
class Animate: public osg::DrawableUpdateCallback {
public:
	void update(osg::NodeVisitor* visitor, osg::Drawable* drawable) override {
		auto* tiles = static_cast<osgSlug::ShapeDrawable*>(drawable);
		const double t = visitor->getFrameStamp()->getSimulationTime();
		const auto step = std::size_t(std::lround(t / 0.25));

		for(std::size_t i = 0; i < TILES; i++) {
			tiles->setLayerColor(i, hue(0.15 * double(i) + 0.1 * t));
			tiles->setLayerVisible(i, i != step % TILES);
		}

		tiles->setLayerEffectId(TILES / 2, osgSlug::ShapeDrawable::EFFECT_ROTATE, slughorn::cv(0.3 * t));
		tiles->dirtyLayers();
	}
};

} // namespace

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/ssbo.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-ssbo [out.png] [--size N] [--window] [--frames N]", defaults);

	if(!args) return 2;

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas;
		slughorn::canvas::Canvas canvas(*atlas);

		// A row of rounded tiles, each its own layer, each centered on its origin (the pivot of effect 9).
		for(std::size_t i = 0; i < TILES; i++) canvas.beginPath().roundedRect(slughorn::cv(1.2 * double(i)), 0, 1, 1, 0.2_cv).fill({1, 1, 1, 1}, 1_cv, slughorn::Origin(slughorn::Origin::Type::Centered));

		const slughorn::CompositeShape row = canvas.finalize("tiles");

		atlas->build();
		atlas->packTextures();

		osg::ref_ptr<osgSlug::SSBOShapeDrawable> drawable = new osgSlug::SSBOShapeDrawable(atlas.get(), row);

		drawable->compile();
		drawable->setDataVariance(osg::Object::DYNAMIC);
		drawable->setUpdateCallback(new Animate);

		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->addDrawable(drawable.get());
		geode->setStateSet(atlas->createDefaultStateSet());

		example::ViewOptions view;

		view.width = args->size;
		view.height = args->size / 3;
		example::present(geode.get(), view, *args);
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-ssbo: %s\n", e.what());

		return 1;
	}

	return 0;
}
