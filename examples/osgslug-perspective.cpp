// A page of text on a plane seen 80 degrees off its normal, twice: on the left plain, on the
// right with footprint pieces (setFootprintPieces): a pixel whose footprint on the page is long
// and thin is cut into pieces covered one by one, so the far lines stay crisp instead of blurring.
//
//   osgslug-perspective [out.png] [--size N] [--window]

#include <cstdio>

#include <osg/Geode>
#include <osg/Group>
#include <osgSlug/Text.hpp>

#include "headless_view.hpp"

namespace {

const char* const PAGE =
	"Slug renders glyphs from their curves in the fragment shader: no glyph images, no distance fields. "
	"Every pixel's coverage comes from the exact outline, so text stays sharp at any size and under any "
	"perspective. Under a steep angle one pixel covers a long, thin strip of the page; sampled at its "
	"center alone, the edges that run along that strip blur. Footprint pieces split the strip and average "
	"the pieces' coverage, like a texture's anisotropic filtering. The lines far from the eye show the "
	"difference most: compare the two pages from the bottom of the image up to the top.";

// The page at x, under a Geode of its own (where the footprint setting goes).
osg::ref_ptr<osg::Geode> page(osgSlug::Font* font, float x) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(font);
	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	text->setCharacterSize(1.0f);
	text->setMaximumWidth(16);
	text->setColor(osg::Vec4(0.95f, 0.95f, 0.9f, 1));
	text->setPosition(osg::Vec3(x, 0, 0));
	text->setText(PAGE);
	geode->addDrawable(text.get());

	return geode;
}

} // namespace

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/perspective.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-perspective [out.png] [--size N] [--window]", defaults);

	if(!args) return 2;

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas;
		osg::ref_ptr<osgSlug::Font> sans = new osgSlug::Font(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", atlas.get());
		// Packed once here (empty); each setText then loads its glyphs and packs only those.
		atlas->packTextures();
		osg::ref_ptr<osg::Group> scene = new osg::Group;
		osg::ref_ptr<osg::Geode> plain = page(sans.get(), 0);
		osg::ref_ptr<osg::Geode> pieces = page(sans.get(), 17);

		osgSlug::setFootprintPieces(pieces->getOrCreateStateSet(), 8);
		scene->addChild(plain.get());
		scene->addChild(pieces.get());

		example::ViewOptions view;

		view.width = args->size;
		view.height = args->size / 3;
		view.perspective = true;
		view.tiltDegrees = 80;
		view.margin = 0;
		example::present(scene.get(), view, *args);
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-perspective: %s\n", e.what());

		return 1;
	}

	return 0;
}
