// osgSlug::Text: one paragraph shaped by HarfBuzz (kerning, ligatures), reordered by the bidi
// algorithm (Arabic and Hebrew runs), wrapped to a width, with color glyphs from a COLRv1
// fallback font; at three sizes, and once more on a plane tilted 60 degrees away.
//
//   osgslug-text [out.png] [--size N] [--window]

#include <cstdio>

#include <osg/Geode>
#include <osgSlug/Text.hpp>

#include "headless_view.hpp"

namespace {

// U+E100, U+E101, U+E104: color glyphs of the generated COLRv1 test font (data/README.md).
const char* const PARAGRAPH =
	"AVATAR, Wave, To: kerned pairs. office, flour, fjord: ligatures. "
	"\xD9\x85\xD8\xB1\xD8\xAD\xD8\xA8\xD8\xA7 (Arabic, joined) and \xD7\xA9\xD7\x9C\xD7\x95\xD7\x9D (Hebrew) run right to left. "
	"Color: \xEE\x84\x80 \xEE\x84\x81 \xEE\x84\x84";

} // namespace

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/text.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-text [out.png] [--size N] [--window]", defaults);

	if(!args) return 2;

	try {
		// One atlas for both fonts; the color font answers what DejaVu Sans lacks, under its own key offset.
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas;
		osg::ref_ptr<osgSlug::Font> sans = new osgSlug::Font(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", atlas.get());
		osg::ref_ptr<osgSlug::Font> color = new osgSlug::Font(SLUGHORN_DATA_DIR "/SlughornTestCOLRv1.ttf", atlas.get(), 0x110000);

		sans->addFallback(color.get());
		// Packed once here (empty); each setText then loads its glyphs and packs only those.
		atlas->packTextures();

		osg::ref_ptr<osg::Geode> geode = new osg::Geode;
		const float sizes[] = {1.0f, 0.7f, 0.45f};
		float top = 0;

		// The same paragraph at each size, wrapped to 24 units, stacked downwards.
		for(const float size : sizes) {
			osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(sans.get());

			text->setCharacterSize(size);
			text->setMaximumWidth(24);
			text->setColor(osg::Vec4(0.95f, 0.95f, 0.9f, 1));
			text->setPosition(osg::Vec3(0, top, 0));
			text->setAlignment(osgSlug::Text::LEFT_TOP);
			text->setText(PARAGRAPH);
			geode->addDrawable(text.get());

			const osg::BoundingBox box = text->getTextBoundingBox();

			top -= (box.yMax() - box.yMin()) + size;
		}

		// Once more on a plane tilted 60 degrees about x: seen foreshortened, still sharp.
		osg::ref_ptr<osgSlug::Text> tilted = new osgSlug::Text(sans.get());

		tilted->setCharacterSize(1.0f);
		tilted->setMaximumWidth(24);
		tilted->setColor(osg::Vec4(0.55f, 0.85f, 1.0f, 1));
		tilted->setPosition(osg::Vec3(0, top, 0));
		tilted->setAlignment(osgSlug::Text::LEFT_TOP);
		tilted->setRotation(osg::Quat(osg::DegreesToRadians(60.0), osg::Vec3(1, 0, 0)));
		tilted->setText(PARAGRAPH);
		geode->addDrawable(tilted.get());

		example::ViewOptions view;

		view.width = args->size;
		view.height = args->size / 2;
		view.perspective = true; // looking straight at the page: only the tilted copy recedes
		view.tiltDegrees = 0;
		example::present(geode.get(), view, *args);
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-text: %s\n", e.what());

		return 1;
	}

	return 0;
}
