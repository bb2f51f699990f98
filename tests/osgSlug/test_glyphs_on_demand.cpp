// Glyphs on demand: a Text loads what its strings draw into a packed atlas, which every graphics
// context then grows by uploading only the appended rows, under every threading model.

#include <gtest/gtest.h>

#include <random>
#include <set>

#include <osgSlug/Text.hpp>
#include <slughorn/composite_render.hpp>
#include <slughorn/utf8.hpp>

#include "../bench/measure/charmap_strings.hpp"
#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;

const std::string SANS = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
const std::string COLOR_FONT = SLUGHORN_DATA_DIR "/SlughornTestCOLRv1.ttf";

// Pixel centers off whole units, where the glyphs' edges and baselines lie.
const slughorn::GridFrame FRAME{-4.13, 36.37, 1, 256, 48};

// A font on an atlas packed before it held any glyph.
osg::ref_ptr<osgSlug::Font> emptyPackedFont(const std::string& path, uint32_t keyOffset = 0, osgSlug::Atlas* atlas = nullptr) {
	osg::ref_ptr<osgSlug::Atlas> a = atlas ? atlas : new osgSlug::Atlas(512);
	osg::ref_ptr<osgSlug::Font> font = new osgSlug::Font(path, a.get(), keyOffset);

	a->packTextures();

	return font;
}

osg::ref_ptr<osgSlug::Text> textOf(osgSlug::Font* font, Path path) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(font);

	text->setDrawPath(path == Path::SSBO ? osgSlug::ShapeDrawable::SSBO : osgSlug::ShapeDrawable::GL3);
	text->setCharacterSize(24);

	return text;
}

int worstAgainstCpu(osgSlug::Text& text, const osg::Image& image) {
	return worstChannelDifference(image, slughorn::render::renderComposite(*text.getAtlas(), text.getComposite(), FRAME));
}

class OnDemand: public ::testing::TestWithParam<Path> {};

// Latin, Greek, Cyrillic, Arabic (joined) and Hebrew, none preloaded: each shows on the first
// frame after its setText, as the CPU renderer draws it.
TEST_P(OnDemand, NeverPreloadedScriptsShowOnTheFirstFrame) {
	osg::ref_ptr<osgSlug::Font> font = emptyPackedFont(SANS);
	osg::ref_ptr<osgSlug::Text> text = textOf(font.get(), GetParam());
	const char* strings[] = {"Quartz jinx", "\xCE\xB1\xCE\xB2\xCE\xB3 \xCE\xA9\xCE\xBB", "\xD0\x96\xD0\xB8\xD0\xB7\xD0\xBD\xD1\x8C",
		"\xD9\x85\xD8\xB1\xD8\xAD\xD8\xA8\xD8\xA7", "\xD7\xA9\xD7\x9C\xD7\x95\xD7\x9D"};

	for(const char* s : strings) {
		const std::size_t before = font->getAtlas()->shapes().size();

		text->setText(s);
		EXPECT_GT(font->getAtlas()->shapes().size(), before) << s;
		EXPECT_FALSE(font->getAtlas()->hasPendingChanges());

		osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(FRAME));
		const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*font->getAtlas(), text->getComposite(), FRAME);
		const auto lit = std::count_if(expected.pixels.begin(), expected.pixels.end(), [](const slughorn::Color& c) { return c.a > 0.5f; });

		EXPECT_GT(lit, 150) << s;
		EXPECT_LE(worstChannelDifference(*image, expected), 3) << s;
	}
}

// COLR glyphs of a color font load as their layers (gradients included), under a key offset.
// A font on an atlas that nobody packed: the Text packs it at its first layout and draws.
TEST_P(OnDemand, ATextPacksAnAtlasNobodyPacked) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
	osg::ref_ptr<osgSlug::Font> font = new osgSlug::Font(SANS, atlas.get());
	osg::ref_ptr<osgSlug::Text> text = textOf(font.get(), GetParam());

	text->setText("Unpacked");

	EXPECT_TRUE(atlas->isPacked());
	EXPECT_TRUE(text->isCompiled());

	osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(FRAME));
	const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*atlas, text->getComposite(), FRAME);

	EXPECT_GT(std::count_if(expected.pixels.begin(), expected.pixels.end(), [](const slughorn::Color& c) { return c.a > 0.5f; }), 150);
	EXPECT_LE(worstChannelDifference(*image, expected), 3);
}

TEST_P(OnDemand, ColorGlyphsLoadAsTheirLayers) {
	osg::ref_ptr<osgSlug::Font> font = emptyPackedFont(COLOR_FONT, 0x110000);
	osg::ref_ptr<osgSlug::Text> text = textOf(font.get(), GetParam());

	text->setText("\xEE\x84\x80\xEE\x84\x81");

	const osgSlug::Atlas& atlas = *font->getAtlas();

	ASSERT_NE(atlas.getComposite(font->codepointKey(0xE100)), nullptr);
	EXPECT_GT(text->getComposite().layers.size(), 2u);
	EXPECT_GT(atlas.gradients().size(), 0u);

	osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(FRAME));

	EXPECT_LE(worstAgainstCpu(*text, *image), 3);
}

// Preloading (Font::load) loads what Text would load on demand: a color font's glyphs as their
// layers, so a preloaded color glyph does not draw as its plain base outline.
TEST_P(OnDemand, PreloadedColorGlyphsDrawAsTheirLayers) {
	const char* const glyphs = "\xEE\x84\x80\xEE\x84\x81";
	osg::ref_ptr<osgSlug::Font> onDemand = emptyPackedFont(COLOR_FONT, 0x110000);
	osg::ref_ptr<osgSlug::Text> expected = textOf(onDemand.get(), GetParam());

	expected->setText(glyphs);

	osg::ref_ptr<osgSlug::Font> preloaded = emptyPackedFont(COLOR_FONT, 0x110000);

	EXPECT_EQ(preloaded->load({0xE100, 0xE101}), 2u);
	ASSERT_NE(preloaded->getAtlas()->getComposite(preloaded->codepointKey(0xE100)), nullptr);

	osg::ref_ptr<osgSlug::Text> text = textOf(preloaded.get(), GetParam());
	const std::size_t shapes = preloaded->getAtlas()->shapes().size();

	text->setText(glyphs);

	// Nothing loaded on demand; the same layers as on demand, and drawn as the CPU draws them.
	EXPECT_EQ(preloaded->getAtlas()->shapes().size(), shapes);
	ASSERT_EQ(text->getComposite().layers.size(), expected->getComposite().layers.size());

	for(std::size_t i = 0; i < text->getComposite().layers.size(); i++) EXPECT_EQ(text->getComposite().layers[i], expected->getComposite().layers[i]) << i;

	EXPECT_LE(worstAgainstCpu(*text, *render(geodeOf(text.get()).get(), View::ortho(FRAME))), 3);
}

// The GL3 path leaves its per-vertex gradient attributes out of a drawable whose layers name no
// gradient; a setText of as many layers, all loaded, that brings color glyphs with gradients
// must still draw them, on both paths.
TEST_P(OnDemand, GradientGlyphsReplacingPlainLayersInPlaceDrawTheirGradients) {
	osg::ref_ptr<osgSlug::Font> font = emptyPackedFont(COLOR_FONT, 0x110000);
	osg::ref_ptr<osgSlug::Text> text = textOf(font.get(), GetParam());
	osg::ref_ptr<osg::Geode> geode = geodeOf(text.get());

	// solidLayers (two solid layers), then linearPad twice (one gradient layer each).
	font->load({0xE100, 0xE101});
	text->setText("\xEE\x84\x80");
	ASSERT_EQ(text->getComposite().layers.size(), 2u);
	EXPECT_LE(worstAgainstCpu(*text, *render(geode.get(), View::ortho(FRAME))), 3);

	text->setText("\xEE\x84\x81\xEE\x84\x81");
	ASSERT_EQ(text->getComposite().layers.size(), 2u);
	ASSERT_NE(text->getComposite().layers[0].gradientId, 0u);

	osg::ref_ptr<osg::Image> image = render(geode.get(), View::ortho(FRAME));
	const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*text->getAtlas(), text->getComposite(), FRAME);
	// A gradient, not one flat color: the opaque pixels' red and blue each span more than half of
	// [0, 1] (0.87 and 0.80 measured).
	float red[2] = {1, 0};
	float blue[2] = {1, 0};

	for(const slughorn::Color& c : expected.pixels) {
		if(c.a < 0.99f) continue;

		red[0] = std::min(red[0], c.r);
		red[1] = std::max(red[1], c.r);
		blue[0] = std::min(blue[0], c.b);
		blue[1] = std::max(blue[1], c.b);
	}

	EXPECT_GT(red[1] - red[0], 0.5f);
	EXPECT_GT(blue[1] - blue[0], 0.5f);

	EXPECT_LE(worstChannelDifference(*image, expected), 3);
}

// A setText that adds one glyph uploads the rows it changed and its shape record, no more.
TEST_P(OnDemand, AnAppendUploadsOnlyTheChangedRows) {
	osg::ref_ptr<osgSlug::Font> font = emptyPackedFont(SANS);
	osg::ref_ptr<osgSlug::Text> text = textOf(font.get(), GetParam());
	osgSlug::Atlas& atlas = *font->getAtlas();
	osg::ref_ptr<osg::Geode> geode = geodeOf(text.get());

	// Latin, Latin-1 and Latin Extended-A and B, but '!', uploaded; then one glyph more.
	std::vector<uint32_t> latin;

	for(uint32_t c = 0x22; c <= 0x24F; c++) latin.push_back(c);

	font->load(latin);
	text->setText("The quick brown fox jumps");
	render(geode.get(), View::ortho(FRAME));

	const uint64_t before = atlas.getUploadedBytes();

	text->setText("The quick brown fox jumps!");

	const slughorn::Atlas::BuildChanges changes = atlas.getLastBuildChanges();
	const auto rowBytes = [&](const slughorn::Atlas::Range& rows, const slughorn::Atlas::TextureData& t, std::size_t texelBytes) {
		return uint64_t(rows.end - rows.begin) * t.width * texelBytes;
	};
	// The SSBO path reads the shape buffer; the GL3 path copies records into its vertices.
	const uint64_t records = GetParam() == Path::SSBO ? uint64_t(changes.shapes.end - changes.shapes.begin) * osgSlug::Atlas::SHAPE_RECORD_BYTES : 0;
	const uint64_t expected = rowBytes(changes.curveRows, atlas.getCurveTextureData(), 16) + rowBytes(changes.bandRows, atlas.getBandTextureData(), 8) + records;

	EXPECT_EQ(changes.shapes.end - changes.shapes.begin, 1u);
	render(geode.get(), View::ortho(FRAME));
	EXPECT_EQ(atlas.getUploadedBytes() - before, expected);
	EXPECT_LT(expected, (atlas.getCurveTextureData().bytes.size() + atlas.getBandTextureData().bytes.size()) / 8);
}

INSTANTIATE_TEST_SUITE_P(Paths, OnDemand, ::testing::Values(Path::SSBO, Path::GL3), [](const auto& info) { return std::string(pathName(info.param)); });

// Random strings over 3,000 codepoints: the atlas ends holding exactly the distinct glyphs they
// shape to, and the uploads stay a small multiple of the final textures: rows are appended, and a
// context that outgrows its spare rows uploads everything into half as many again (at most about
// 3x in all), where uploading the textures whole on every change would be some 10x here.
TEST(OnDemandStrings, RandomStringsLoadExactlyTheirGlyphs) {
	const std::vector<uint32_t> covered = slughorn::bench::charmapCodepoints(SANS, 3000);
	osg::ref_ptr<osgSlug::Font> font = emptyPackedFont(SANS);
	osg::ref_ptr<osgSlug::Text> text = textOf(font.get(), Path::SSBO);
	osg::ref_ptr<osg::Geode> geode = geodeOf(text.get());
	std::mt19937 random(20261217);
	std::uniform_int_distribution<std::size_t> length(1, 12);
	std::set<uint32_t> glyphs;
	const int strings = 10000;

	ASSERT_EQ(covered.size(), 3000u);

	for(int i = 0; i < strings; i++) {
		const std::string s = slughorn::bench::randomString(covered, length(random), random);

		text->setText(s);

		for(const slughorn::text::Line& line : font->layout(s, {}).lines)
			for(const slughorn::text::PlacedGlyph& g : line.glyphs) glyphs.insert(g.glyphIndex);

		if(i % 500 == 499) render(geode.get(), View::ortho(FRAME));
	}

	const osgSlug::Atlas& atlas = *font->getAtlas();
	std::set<slughorn::Key> keys;

	for(const uint32_t g : glyphs) keys.insert(font->glyphKey(g));

	EXPECT_EQ(atlas.shapes().size(), keys.size());

	for(const slughorn::Shape& shape : atlas.shapes()) EXPECT_TRUE(keys.count(shape.key)) << shape.key;

	const uint64_t textures = atlas.getCurveTextureData().bytes.size() + atlas.getBandTextureData().bytes.size();

	std::printf("    %zu glyphs from %d strings; %llu bytes uploaded for %llu bytes of textures\n", atlas.shapes().size(), strings,
		static_cast<unsigned long long>(atlas.getUploadedBytes()), static_cast<unsigned long long>(textures));
	EXPECT_LT(atlas.getUploadedBytes(), 4 * textures);

	osg::ref_ptr<osg::Image> image = render(geode.get(), View::ortho(FRAME));

	EXPECT_LE(worstAgainstCpu(*text, *image), 3);
}

// Sets a new string every frame from the update traversal.
class CyclingText: public osg::Drawable::UpdateCallback {
public:
	explicit CyclingText(std::vector<std::string> strings): _strings(std::move(strings)) {}

	void update(osg::NodeVisitor*, osg::Drawable* drawable) override {
		static_cast<osgSlug::Text*>(drawable)->setText(_strings[_next++ % _strings.size()]);
	}

	const std::string& last() const { return _strings[(_next - 1) % _strings.size()]; }

private:
	std::vector<std::string> _strings;
	std::size_t _next = 0;
};

// Under the threaded models the next frame's update (which grows the atlas) overlaps this frame's
// draw (which uploads from it): the last frame still shows the last string, as the CPU draws it.
TEST(OnDemandThreading, GrowingWhileDrawingUnderEachThreadingModel) {
	const std::vector<uint32_t> covered = slughorn::bench::charmapCodepoints(SANS, 600);

	for(const auto model : {osgViewer::Viewer::SingleThreaded, osgViewer::Viewer::DrawThreadPerContext, osgViewer::Viewer::CullThreadPerCameraDrawThreadPerContext}) {
		osg::ref_ptr<osgSlug::Font> font = emptyPackedFont(SANS);
		osg::ref_ptr<osgSlug::Text> text = textOf(font.get(), Path::SSBO);
		std::vector<std::string> strings;

		// Eight new glyphs per frame.
		for(std::size_t i = 0; i + 8 <= covered.size(); i += 8) strings.push_back(slughorn::encodeUtf8({covered.begin() + std::ptrdiff_t(i), covered.begin() + std::ptrdiff_t(i + 8)}).text);

		osg::ref_ptr<CyclingText> cycling = new CyclingText(strings);
		TestRenderer renderer(FRAME.width, FRAME.height, 4.3);
		const View view = View::ortho(FRAME);

		text->setUpdateCallback(cycling.get());
		renderer.viewer().setThreadingModel(model);
		renderer.camera()->setViewMatrix(view.view);
		renderer.camera()->setProjectionMatrix(view.projection);
		renderer.setSceneData(geodeOf(text.get()).get());
		renderer.render(unsigned(strings.size()));

		// Hold the last string for a frame that no update races.
		text->setUpdateCallback(nullptr);

		osg::ref_ptr<osg::Image> image = renderer.render(1);

		EXPECT_EQ(text->getText(), cycling->last());
		EXPECT_GE(font->getAtlas()->shapes().size(), strings.size() * 8 - 8);
		EXPECT_LE(worstAgainstCpu(*text, *image), 3) << "threading model " << int(model);
	}
}

// Two contexts drawing one atlas upload each on their own: one that missed several appends
// catches up from the rows it last uploaded.
TEST(OnDemandThreading, TwoContextsCatchUpOnTheirOwn) {
	osg::ref_ptr<osgSlug::Font> font = emptyPackedFont(SANS);
	osg::ref_ptr<osgSlug::Text> first = textOf(font.get(), Path::SSBO);
	osg::ref_ptr<osgSlug::Text> second = textOf(font.get(), Path::GL3);
	TestRenderer a(FRAME.width, FRAME.height, 4.3);
	TestRenderer b(FRAME.width, FRAME.height, 4.3);
	const View view = View::ortho(FRAME);

	for(osgSlug::HeadlessRenderer* r : {&a, &b}) {
		r->camera()->setViewMatrix(view.view);
		r->camera()->setProjectionMatrix(view.projection);
	}

	a.setSceneData(geodeOf(first.get()).get());
	b.setSceneData(geodeOf(second.get()).get());

	first->setText("Alpha");
	second->setText("Beta");
	a.render(1);
	b.render(1);

	// Context b draws nothing new while a grows the atlas three times.
	for(const char* s : {"Gamma", "Delta", "Epsilon"}) {
		first->setText(s);
		a.render(1);
	}

	second->setText("Zeta Eta Theta");

	osg::ref_ptr<osg::Image> imageA = a.render(1);
	osg::ref_ptr<osg::Image> imageB = b.render(1);

	EXPECT_LE(worstAgainstCpu(*first, *imageA), 3);
	EXPECT_LE(worstAgainstCpu(*second, *imageB), 3);
}

} // namespace
