// Shader variants: the optional code a drawable's shaders compile comes from its own layers, so
// what one drawable uses (an overlapping glyph, a gradient, an even-odd or indirect shape) costs
// the other drawables of the same atlas nothing, and what they draw does not change.

#include <gtest/gtest.h>

#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include <slughorn/freetype.hpp>

#include "../slughorn/test_shapes.hpp"
#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;
using slughorn::slug_t;

// Every feature #define a drawable chooses (ShaderFeatures.hpp).
const std::vector<std::string> FEATURE_DEFINES = {"OSGSLUG_OVERLAPS", "OSGSLUG_EVEN_ODD", "OSGSLUG_GRADIENTS", "OSGSLUG_CELLS",
	"OSGSLUG_INDIRECT", "OSGSLUG_EFFECTS", "OSGSLUG_SUBDIVIDED"};

// DejaVu's printable ASCII plus U+00C7 (whose cedilla overlaps the C: windings overlap), a
// gradient, an even-odd square and a square with explicit (indirect) splits.
osgSlug::Atlas* mixedAtlas() {
	static osg::ref_ptr<osgSlug::Atlas> atlas = [] {
		osg::ref_ptr<osgSlug::Atlas> a = new osgSlug::Atlas(512);

		slughorn::freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", *a);
		slughorn::freetype::loadFontGlyphs(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", {0xC7}, *a);

		slughorn::Atlas::ShapeInfo evenOdd;
		slughorn::Atlas::ShapeInfo indirect;

		evenOdd.curves = slughorn::test::rectangle(0, 0, 1, 1);
		evenOdd.fillRule = slughorn::FillRule::EvenOdd;
		indirect.curves = slughorn::test::rectangle(0, 0, 1, 1);
		indirect.splitsX = {slughorn::Atlas::SPLIT_03, slughorn::Atlas::SPLIT_16};
		a->addShape(slughorn::Key("evenodd"), evenOdd);
		a->addShape(slughorn::Key("indirect"), indirect);
		a->addGradient({slughorn::GradientInfo::Type::Linear, {{0.0f, {1, 0, 0, 1}}, {1.0f, {0, 0, 1, 1}}}, slughorn::buildLinearGradientMatrix(0, 0, 1, 0), 0});
		a->build();
		a->packTextures();

		return a;
	}();

	return atlas.get();
}

// One layer per key, 0.7 em apart along x.
slughorn::CompositeShape row(std::initializer_list<slughorn::Key> keys) {
	slughorn::CompositeShape c;
	slug_t x = 0;

	for(const slughorn::Key& key : keys) {
		slughorn::Layer layer;

		layer.key = key;
		layer.transform = {x, 0, 0};
		c.layers.push_back(layer);
		x += 0.7f;
	}

	return c;
}

using Defines = std::set<std::string>;

// The feature #defines set on a drawable's StateSet.
Defines featuresOf(osgSlug::ShapeDrawable& drawable) {
	Defines on;

	for(const std::string& define : FEATURE_DEFINES) {
		if(drawable.getStateSet()->getDefinePair(define)) on.insert(define);
	}

	return on;
}

// `defines` plus OSGSLUG_CELLS when a layer's shape has a cell table.
Defines withCells(const osgSlug::Atlas& atlas, const slughorn::CompositeShape& composite, Defines defines) {
	for(const slughorn::Layer& layer : composite.layers) {
		if(atlas.getShape(layer.key)->bandCells) defines.insert("OSGSLUG_CELLS");
	}

	return defines;
}

class Variants: public testing::TestWithParam<Path> {};

TEST_P(Variants, FeaturesComeFromTheDrawablesOwnLayers) {
	osgSlug::Atlas* atlas = mixedAtlas();
	const slughorn::Shape* cedilla = atlas->getShape(slughorn::Key(0xC7u));

	ASSERT_NE(cedilla, nullptr);
	ASSERT_TRUE(cedilla->windingOverlaps) << "the test needs U+00C7 to have overlapping windings";
	ASSERT_TRUE(atlas->usesWindingOverlaps());

	for(uint32_t c = 0x20; c <= 0x7E; c++) ASSERT_FALSE(atlas->getShape(slughorn::Key(c))->windingOverlaps) << c;

	// Plain ASCII in an atlas that holds an overlapping glyph and a gradient.
	const slughorn::CompositeShape hello = row({slughorn::Key(uint32_t('H')), slughorn::Key(uint32_t('e')), slughorn::Key(uint32_t('l')), slughorn::Key(uint32_t('o'))});

	ASSERT_TRUE(atlas->getShape(slughorn::Key(uint32_t('o')))->bandCells);
	EXPECT_EQ(featuresOf(*makeDrawable(GetParam(), atlas, hello)), Defines{"OSGSLUG_CELLS"});

	// The overlapping glyph turns the per-crossing fill rule on for its drawable alone.
	slughorn::CompositeShape text = row({slughorn::Key(uint32_t('a')), slughorn::Key(0xC7u)});
	osg::ref_ptr<osgSlug::ShapeDrawable> withCedilla = makeDrawable(GetParam(), atlas, text);

	EXPECT_EQ(featuresOf(*withCedilla), withCells(*atlas, text, {"OSGSLUG_OVERLAPS"}));

	// Swapping the glyph at run time swaps the variant, and marks the StateSet as changing.
	withCedilla->setLayerShape(1, slughorn::Key(uint32_t('C')));
	text.layers[1].key = slughorn::Key(uint32_t('C'));
	EXPECT_EQ(featuresOf(*withCedilla), withCells(*atlas, text, {}));
	EXPECT_EQ(withCedilla->getStateSet()->getDataVariance(), osg::Object::DYNAMIC);
	withCedilla->setLayerShape(1, slughorn::Key(0xC7u));
	EXPECT_NE(withCedilla->getStateSet()->getDefinePair("OSGSLUG_OVERLAPS"), nullptr);

	// Gradients, even-odd fills, indirection tables and effects come from the layers too.
	slughorn::CompositeShape gradient = row({slughorn::Key(uint32_t('H'))});

	gradient.layers[0].gradientId = 1;
	EXPECT_EQ(featuresOf(*makeDrawable(GetParam(), atlas, gradient)), withCells(*atlas, gradient, {"OSGSLUG_GRADIENTS"}));

	const slughorn::CompositeShape evenOdd = row({slughorn::Key("evenodd")});
	const slughorn::CompositeShape indirect = row({slughorn::Key("indirect")});

	EXPECT_EQ(featuresOf(*makeDrawable(GetParam(), atlas, evenOdd)), withCells(*atlas, evenOdd, {"OSGSLUG_EVEN_ODD"}));
	ASSERT_TRUE(atlas->getShape(slughorn::Key("indirect"))->bandIndirectX);
	EXPECT_EQ(featuresOf(*makeDrawable(GetParam(), atlas, indirect)), withCells(*atlas, indirect, {"OSGSLUG_INDIRECT"}));

	osg::ref_ptr<osgSlug::ShapeDrawable> effect = makeDrawable(GetParam(), atlas, evenOdd);

	effect->setLayerEffectId(0, osgSlug::ShapeDrawable::EFFECT_ROTATE, 0.5f);
	EXPECT_EQ(featuresOf(*effect), withCells(*atlas, evenOdd, {"OSGSLUG_EVEN_ODD", "OSGSLUG_EFFECTS"}));
	effect->setLayerEffectId(0, osgSlug::ShapeDrawable::EFFECT_NONE, 0.0f);
	EXPECT_EQ(featuresOf(*effect), withCells(*atlas, evenOdd, {"OSGSLUG_EVEN_ODD"}));
}

// The atlas' StateSet carries the texture width as a compile-time constant and no shape
// features (which drawables choose).
TEST(AtlasStateSet, DefinesTheTextureWidthAndNoFeatures) {
	osg::ref_ptr<osg::StateSet> stateSet = mixedAtlas()->createDefaultStateSet();
	const osg::StateSet::DefinePair* width = stateSet->getDefinePair("OSGSLUG_WIDTH_SHIFT");

	ASSERT_NE(width, nullptr);
	EXPECT_EQ(width->first, "9");  // 512 texels

	for(const std::string& define : FEATURE_DEFINES) EXPECT_EQ(stateSet->getDefinePair(define), nullptr) << define;

	EXPECT_EQ(stateSet->getUniform("osgSlug_textureWidthShift"), nullptr);
}

// The variant without the per-crossing fill rule draws ASCII exactly as the CPU renderer does,
// in an atlas whose other glyph needs it; the variant with it draws U+00C7 as the CPU does.
TEST_P(Variants, EachVariantDrawsWhatTheCpuRendererDraws) {
	osgSlug::Atlas* atlas = mixedAtlas();
	const slughorn::GridFrame frame{-0.1, 0.9, 64, 64, 64};

	for(const slughorn::Key& key : {slughorn::Key(uint32_t('e')), slughorn::Key(0xC7u)}) {
		slughorn::CompositeShape single = row({key});
		const slughorn::render::Sampler sampler = slughorn::render::decode(*atlas, key);
		const Difference d = compare(*render(geodeOf(makeDrawable(GetParam(), atlas, single).get()).get(), View::ortho(frame)), cpuCoverage(sampler, View::ortho(frame), {0, 0}, 1.0));

		EXPECT_LE(d.max, 2) << key.str() << ": " << d.summary();
		EXPECT_GT(d.litPixels, 400) << key.str();
	}
}

INSTANTIATE_TEST_SUITE_P(Paths, Variants, testing::Values(Path::SSBO, Path::GL3), [](const testing::TestParamInfo<Path>& info) { return std::string(pathName(info.param)); });

} // namespace
