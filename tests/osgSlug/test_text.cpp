#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <hb.h>
#include <osg/Notify>
#include <osg/Program>
#include <osgSlug/Text.hpp>
#include <slughorn/composite_render.hpp>
#include <slughorn/utf8.hpp>

#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;

const std::string SANS = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
// "abc <alef bet gimel> 123 def" and "<marhaban> Slug 3!" (Arabic with embedded Latin).
const std::string MIXED_HEBREW = "abc \xD7\x90\xD7\x91\xD7\x92 123 def";
const std::string ARABIC_WORD = "\xD9\x85\xD8\xB1\xD8\xAD\xD8\xA8\xD8\xA7";
const std::string MIXED_ARABIC = ARABIC_WORD + " Slug 3!";
const std::string MONO = SLUGHORN_DATA_DIR "/DejaVuSansMono.ttf";

// DejaVu Sans: printable ASCII plus what the tests shape, built and packed once.
osgSlug::Font* sansFont() {
	static osg::ref_ptr<osgSlug::Font> font = [] {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
		osg::ref_ptr<osgSlug::Font> f = new osgSlug::Font(SANS, atlas.get());

		f->load();
		f->load({0xE9, 0x3A9, 0xFFFD});
		f->loadText("fi");
		f->loadText("\xD9\xAE\xD9\xAE\xD9\xAE");
		f->loadText(MIXED_HEBREW);
		f->loadText(MIXED_ARABIC);
		atlas->build();
		atlas->packTextures();

		return f;
	}();

	return font.get();
}

// The glyphs' keys in drawing order.
std::vector<slughorn::Key> keysOf(const osgSlug::Text& text) {
	std::vector<slughorn::Key> keys;

	for(const slughorn::Layer& layer : text.getComposite().layers) keys.push_back(layer.key);

	return keys;
}

double advanceSum(const std::vector<osgSlug::Font::ShapedGlyph>& glyphs) {
	double sum = 0;

	for(const auto& g : glyphs) sum += g.xAdvance;

	return sum;
}

TEST(Font, KerningMakesAVShorterThanItsAdvances) {
	osgSlug::Font* font = sansFont();
	const slughorn::Atlas& atlas = *font->getAtlas();
	const double plain = double(atlas.getShape(slughorn::Key('A'))->advance) + double(atlas.getShape(slughorn::Key('V'))->advance);
	const double kerned = advanceSum(font->shape("AV"));

	EXPECT_NEAR(advanceSum(font->shape("AV", false)), plain, 1e-6);
	EXPECT_LT(kerned, plain - 0.01);

	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(font);

	text->setCharacterSize(40);
	text->setText("AV");
	EXPECT_NEAR(text->getLineAdvances().at(0), kerned * 40, 1e-4);
	text->setKerning(false);
	EXPECT_NEAR(text->getLineAdvances().at(0), plain * 40, 1e-4);
}

// HarfBuzz's own OpenType functions (hmtx, GPOS) at scale = units per em: font units.
std::vector<hb_position_t> otAdvances(const std::string& path, const char* text) {
	hb_blob_t* blob = hb_blob_create_from_file(path.c_str());
	hb_face_t* face = hb_face_create(blob, 0);
	hb_font_t* font = hb_font_create(face);
	hb_buffer_t* buffer = hb_buffer_create();
	const auto upem = int(hb_face_get_upem(face));

	hb_font_set_scale(font, upem, upem);
	hb_buffer_add_utf8(buffer, text, -1, 0, -1);
	hb_buffer_guess_segment_properties(buffer);
	hb_shape(font, buffer, nullptr, 0);

	unsigned int count = 0;
	const hb_glyph_position_t* positions = hb_buffer_get_glyph_positions(buffer, &count);
	std::vector<hb_position_t> advances;

	for(unsigned int i = 0; i < count; i++) advances.push_back(positions[i].x_advance);

	hb_buffer_destroy(buffer);
	hb_font_destroy(font);
	hb_face_destroy(face);
	hb_blob_destroy(blob);

	return advances;
}

TEST(Font, ShapedAdvancesAreHarfBuzzOpenTypeAdvancesInFontUnits) {
	const auto glyphs = sansFont()->shape("AVAT Wo");
	const std::vector<hb_position_t> expected = otAdvances(SANS, "AVAT Wo");
	const double upem = double(sansFont()->metrics().unitsPerEM);

	ASSERT_EQ(glyphs.size(), expected.size());

	for(std::size_t i = 0; i < glyphs.size(); i++) EXPECT_NEAR(glyphs[i].xAdvance * upem, double(expected[i]), 1e-9) << "glyph " << i;
}

TEST(Font, HebrewShapesRightToLeft) {
	// U+05E9 U+05DC U+05D5 U+05DD: the buffer runs right to left, so the last letter comes first.
	const auto glyphs = sansFont()->shape("\xD7\xA9\xD7\x9C\xD7\x95\xD7\x9D");

	ASSERT_EQ(glyphs.size(), 4u);
	EXPECT_EQ(glyphs[0].cluster, 6u);
	EXPECT_EQ(glyphs[3].cluster, 0u);
	EXPECT_EQ(sansFont()->glyphKey(glyphs[0].glyphIndex), slughorn::Key(0x5DDu));
}

TEST(Font, FiShapesToTheLigatureGlyph) {
	osgSlug::Font* font = sansFont();
	const auto glyphs = font->shape("fi");

	ASSERT_EQ(glyphs.size(), 1u);
	EXPECT_EQ(font->glyphKey(glyphs[0].glyphIndex), slughorn::Key(0xFB01u));
	EXPECT_NE(font->getAtlas()->getShape(slughorn::Key(0xFB01u)), nullptr);
}

TEST(Font, ArabicJoinsIntoGlyphsWithoutCodepoints) {
	osgSlug::Font* font = sansFont();
	// U+066E three times: DejaVu's init, medi and fina forms have no codepoint.
	const auto glyphs = font->shape("\xD9\xAE\xD9\xAE\xD9\xAE");

	ASSERT_EQ(glyphs.size(), 3u);

	// Right to left: the visual first glyph is the last character.
	EXPECT_EQ(glyphs[0].cluster, 4u);
	EXPECT_EQ(glyphs[2].cluster, 0u);

	for(const auto& g : glyphs) {
		const slughorn::Key key = font->glyphKey(g.glyphIndex);

		ASSERT_TRUE(key.isName()) << key.str();
		EXPECT_EQ(key.name().rfind("gid:0:", 0), 0u);
		EXPECT_NE(font->getAtlas()->getShape(key), nullptr) << key.str();
	}
}

TEST(Font, KeyOffsetKeepsTwoFontsApartInOneAtlas) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
	osg::ref_ptr<osgSlug::Font> sans = new osgSlug::Font(SANS, atlas.get());
	osg::ref_ptr<osgSlug::Font> mono = new osgSlug::Font(MONO, atlas.get(), 0x110000);

	EXPECT_EQ(sans->load({'i'}), 1u);
	EXPECT_EQ(mono->load({'i'}), 1u);
	EXPECT_EQ(mono->codepointKey('i'), slughorn::Key(0x110000u + 'i'));

	const slughorn::Shape* a = atlas->getShape(slughorn::Key('i'));
	const slughorn::Shape* b = atlas->getShape(mono->codepointKey('i'));

	ASSERT_TRUE(a && b);
	EXPECT_NE(a->advance, b->advance);

	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(mono.get());

	text->setText("i");
	ASSERT_EQ(text->getComposite().layers.size(), 1u);
	EXPECT_EQ(text->getComposite().layers[0].key, slughorn::Key(0x110000u + 'i'));
}

TEST(Font, MissingFileIsNamed) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);

	try {
		osg::ref_ptr<osgSlug::Font> f = new osgSlug::Font("/no/such.ttf", atlas.get());
		FAIL();
	} catch(const std::runtime_error& e) {
		EXPECT_NE(std::string(e.what()).find("/no/such.ttf"), std::string::npos);
	}
}

TEST(Text, Utf8MultiByteCharactersDrawTheirGlyphs) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(sansFont());

	text->setText("\xC3\xA9\xCE\xA9");

	const auto& layers = text->getComposite().layers;

	ASSERT_EQ(layers.size(), 2u);
	EXPECT_EQ(layers[0].key, slughorn::Key(0xE9u));
	EXPECT_EQ(layers[1].key, slughorn::Key(0x3A9u));
}

// Text from users: a malformed byte draws U+FFFD, says where it was, and never throws (setText
// runs in update callbacks).
TEST(Text, MalformedUtf8DrawsReplacementCharacters) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(sansFont());
	osg::ref_ptr<NoticeLog> log = new NoticeLog;
	osg::ref_ptr<osg::NotifyHandler> previous = osg::getNotifyHandler();

	osg::setNotifyHandler(log.get());
	EXPECT_NO_THROW(text->setText("a\xC3z"));
	osg::setNotifyHandler(previous.get());

	std::vector<slughorn::Key> expected = {slughorn::Key('a'), slughorn::Key(0xFFFDu), slughorn::Key('z')};

	EXPECT_EQ(keysOf(*text), expected);
	EXPECT_EQ(text->getText(), "a\xEF\xBF\xBDz");
	EXPECT_NE(log->text().find("osgSlug::Text::setText: malformed UTF-8 at byte 1 replaced by U+FFFD"), std::string::npos) << log->text();
}

// A Text whose text changes may change every frame: DYNAMIC, whether it rewrote its layers in
// place or recompiled for another glyph count (the recompile left the variance unset before).
TEST(Text, ChangesAfterCompileMakeItDynamic) {
	osg::ref_ptr<osgSlug::Text> inPlace = new osgSlug::Text(sansFont());
	osg::ref_ptr<osgSlug::Text> recompiled = new osgSlug::Text(sansFont());

	inPlace->setText("ab");
	recompiled->setText("ab");
	inPlace->setDataVariance(osg::Object::STATIC);
	recompiled->setDataVariance(osg::Object::STATIC);

	inPlace->setText("cd");
	recompiled->setText("abc");
	EXPECT_EQ(inPlace->getDataVariance(), osg::Object::DYNAMIC);
	EXPECT_EQ(recompiled->getDataVariance(), osg::Object::DYNAMIC);
}

TEST(Text, ColorsPerTextAndPerRange) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(sansFont());
	const osg::Vec4 red(1, 0, 0, 1);
	const osg::Vec4 blue(0, 0, 1, 1);

	text->setColor(red);
	text->setText("ab\ncd");
	text->addColorRange(1, 4, blue);

	const auto& layers = text->getComposite().layers;

	ASSERT_EQ(layers.size(), 4u);
	const slughorn::Color r{1, 0, 0, 1};
	const slughorn::Color b{0, 0, 1, 1};

	EXPECT_EQ(layers[0].color, r);
	EXPECT_EQ(layers[1].color, b);
	EXPECT_EQ(layers[2].color, b);
	EXPECT_EQ(layers[3].color, r);
}

TEST(Text, PixelAlignSnapsThePen) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(sansFont());

	text->setCharacterSize(13);
	text->setText("iiii");

	for(auto mode : {osgSlug::Text::PixelAlign::Round, osgSlug::Text::PixelAlign::HalfPixel}) {
		text->setPixelAlign(mode);

		for(const auto& layer : text->getComposite().layers) {
			const double frac = double(layer.transform.x) - std::floor(double(layer.transform.x));

			EXPECT_NEAR(frac, mode == osgSlug::Text::PixelAlign::Round ? 0.0 : 0.5, 1e-5);
		}
	}
}

// An in-place setText() chooses the shader features from the new glyphs, once for all layers.
TEST(Text, SetTextInPlaceUpdatesTheShaderFeatures) {
	const slughorn::Atlas& atlas = *sansFont()->getAtlas();

	ASSERT_FALSE(atlas.getShape(slughorn::Key('H'))->bandCells);
	ASSERT_TRUE(atlas.getShape(slughorn::Key('o'))->bandCells);

	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(sansFont());

	text->setText("HH");
	EXPECT_EQ(text->getStateSet()->getDefinePair("OSGSLUG_CELLS"), nullptr);

	text->setText("Ho");
	ASSERT_EQ(text->getComposite().layers.size(), 2u);
	EXPECT_NE(text->getStateSet()->getDefinePair("OSGSLUG_CELLS"), nullptr);

	text->setText("HH");
	EXPECT_EQ(text->getStateSet()->getDefinePair("OSGSLUG_CELLS"), nullptr);
}

TEST(Text, SetTextRewritesOnlyTheLayersThatChanged) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(sansFont());

	text->setText("abc");

	const std::vector<osg::ref_ptr<osg::Vec4Array>> buffers = text->getLayerBuffer();
	std::vector<unsigned int> modified;

	for(const auto& b : buffers) modified.push_back(b->getModifiedCount());

	text->setText("abd");

	// Same layer count: the same buffers, only the third layer uploaded again.
	ASSERT_EQ(text->getLayerBuffer().size(), 3u);

	for(std::size_t i = 0; i < 3; i++) {
		EXPECT_EQ(text->getLayerBuffer()[i].get(), buffers[i].get());
		EXPECT_EQ(text->getLayerBuffer()[i]->getModifiedCount() > modified[i], i == 2) << "layer " << i;
	}

	EXPECT_EQ(text->getComposite().layers[2].key, slughorn::Key('d'));

	// The rewritten layer reaches the GPU.
	osg::ref_ptr<osg::Geode> geode = new osg::Geode;
	const slughorn::GridFrame frame{-1, 24, 1, 48, 32};

	text->setCharacterSize(16);
	text->setText("abc");
	geode->addDrawable(text.get());
	render(geode.get(), View::ortho(frame));
	text->setText("abd");

	osg::ref_ptr<osg::Image> image = render(geode.get(), View::ortho(frame));
	const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*text->getAtlas(), text->getComposite(), frame);
	int worst = 0;

	for(uint32_t row = 0; row < frame.height; row++) {
		for(uint32_t col = 0; col < frame.width; col++)
			worst = std::max(worst, std::abs(int(std::lround(expected.at(row, col).a * 255)) - int(image->data(col, frame.height - 1 - row)[3])));
	}

	EXPECT_LE(worst, 3);
}

std::size_t residentBytes() {
	std::ifstream statm("/proc/self/statm");
	std::size_t pages = 0;
	std::size_t resident = 0;

	statm >> pages >> resident;

	return resident * std::size_t(sysconf(_SC_PAGESIZE));
}

// GCC says __SANITIZE_ADDRESS__, clang 14 only __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define TEXT_TEST_ASAN
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TEXT_TEST_ASAN
#endif
#endif

TEST(Text, TenThousandUpdatesKeepMemoryFlat) {
#ifdef TEXT_TEST_ASAN
	GTEST_SKIP() << "AddressSanitizer keeps freed memory in quarantine: RSS says nothing about leaks there (LeakSanitizer checks them)";
#endif
#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
	GTEST_SKIP() << "ThreadSanitizer's shadow memory and access history grow with the updates themselves: RSS says nothing about ours";
#endif
#endif
	osgSlug::Font* font = sansFont();
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(font);
	osg::ref_ptr<osgSlug::Text> other = new osgSlug::Text(font);

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;
	const slughorn::GridFrame frame{-1, 2, 8, 96, 24};

	text->setText("warm-up");
	geode->addDrawable(text.get());

	std::size_t before = 0;

	for(int i = 0; i < 10000; i++) {
		// Lengths vary: both the in-place path and the recompile path run; every 50th update
		// is drawn, so GL buffers are created and released too.
		text->setText("frame " + std::to_string(i) + std::string(std::size_t(i % 7), 'x'));

		if(i % 50 == 0) render(geode.get(), View::ortho(frame));
		if(i == 1000) before = residentBytes();
	}

	const std::size_t after = residentBytes();

	std::printf("    RSS after 1000 updates %zu KiB, after 10000 %zu KiB\n", before / 1024, after / 1024);
	EXPECT_LT(after, before + 1024 * 1024);

	// All Texts of the atlas share its program and atlas state objects.
	other->setText("x");
	EXPECT_EQ(text->getStateSet()->getAttribute(osg::StateAttribute::PROGRAM), other->getStateSet()->getAttribute(osg::StateAttribute::PROGRAM));
	EXPECT_EQ(text->getStateSet()->getTextureAttribute(osgSlug::Atlas::CURVE_TEXTURE_UNIT, osg::StateAttribute::TEXTURE),
		other->getStateSet()->getTextureAttribute(osgSlug::Atlas::CURVE_TEXTURE_UNIT, osg::StateAttribute::TEXTURE));
	EXPECT_EQ(text->getStateSet()->getTextureAttribute(osgSlug::Atlas::CURVE_TEXTURE_UNIT, osg::StateAttribute::TEXTURE),
		font->getAtlas()->getSharedStateSet()->getTextureAttribute(osgSlug::Atlas::CURVE_TEXTURE_UNIT, osg::StateAttribute::TEXTURE));
}

// Mixed directions come out in FriBiDi's order: digits after a Hebrew word join its
// right-to-left run, so "123" stands before the reversed word.
TEST(Text, MixedDirectionsAreReorderedByTheBidiAlgorithm) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(sansFont());

	text->setCharacterSize(20);
	text->setText(MIXED_HEBREW);

	std::vector<slughorn::Key> expected;

	for(uint32_t c : {uint32_t('a'), uint32_t('b'), uint32_t('c'), uint32_t('1'), uint32_t('2'), uint32_t('3'), 0x5D2u, 0x5D1u, 0x5D0u, uint32_t('d'), uint32_t('e'), uint32_t('f')})
		expected.push_back(slughorn::Key(c));

	EXPECT_EQ(keysOf(*text), expected);

	const auto& layers = text->getComposite().layers;

	for(std::size_t i = 1; i < layers.size(); i++) EXPECT_GT(layers[i].transform.x, layers[i - 1].transform.x) << "glyph " << i;
}

// An Arabic sentence with embedded Latin: a right-to-left paragraph, the Latin run in its own
// order at the left, the Arabic joined (contextual forms, not the letters' nominal glyphs) and
// in the order HarfBuzz shapes the word alone.
TEST(Text, ArabicWithEmbeddedLatinIsJoinedAndOrdered) {
	osgSlug::Font* font = sansFont();
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(font);

	text->setCharacterSize(20);
	text->setText(MIXED_ARABIC);

	std::vector<slughorn::Key> arabic;

	for(const osgSlug::Font::ShapedGlyph& g : font->shape(ARABIC_WORD, true, osgSlug::Font::Direction::RightToLeft)) arabic.push_back(font->glyphKey(g.glyphIndex));

	std::vector<slughorn::Key> expected = {slughorn::Key('!'), slughorn::Key('S'), slughorn::Key('l'), slughorn::Key('u'), slughorn::Key('g'), slughorn::Key('3')};

	expected.insert(expected.end(), arabic.begin(), arabic.end());
	EXPECT_EQ(keysOf(*text), expected);

	std::size_t joined = 0;

	for(const uint32_t c : slughorn::decodeUtf8(ARABIC_WORD)) joined += std::find(arabic.begin(), arabic.end(), font->codepointKey(c)) == arabic.end();

	EXPECT_GE(joined, 4u) << "of the word's 5 letters, these are drawn by their nominal (unjoined) glyph: " << 5 - joined;
}

TEST(Text, WrapsAtTheMaximumWidth) {
	osgSlug::Font* font = sansFont();
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(font);
	const std::string words = "the quick brown fox jumps over the lazy dog";
	constexpr double SIZE = 20;

	text->setCharacterSize(slughorn::slug_t(SIZE));
	text->setText(words);
	ASSERT_EQ(text->getLineAdvances().size(), 1u);

	const double unwrapped = text->getLineAdvances()[0];

	text->setMaximumWidth(150);
	EXPECT_EQ(text->getMaximumWidth(), 150.0f);

	const auto& advances = text->getLineAdvances();
	const auto& layers = text->getComposite().layers;

	ASSERT_GE(advances.size(), 3u);

	double total = 0;

	for(double a : advances) {
		EXPECT_LE(a, 150.0);
		total += a;
	}

	// Every letter is still drawn; the breaking spaces are gone from the line ends.
	EXPECT_EQ(layers.size(), std::size_t(std::count_if(words.begin(), words.end(), [](char c) { return c != ' '; })));
	EXPECT_LT(total, unwrapped);
	// Baselines a character height apart (osgText's line spacing 0).
	EXPECT_NEAR(layers.back().transform.y, -SIZE * double(advances.size() - 1), 1e-3);

	text->setMaximumWidth(0);
	EXPECT_EQ(text->getLineAdvances().size(), 1u);

	try {
		text->setMaximumWidth(std::nanf(""));
		ADD_FAILURE() << "NaN accepted";
	} catch(const std::invalid_argument& e) {
		EXPECT_STREQ(e.what(), "osgSlug::Text::setMaximumWidth: NaN");
	}
}

// The paragraph of the PNGs, through the GPU and through the CPU composite renderer.
TEST(Text, ParagraphMatchesTheCpuRendererWithKerningOnAndOff) {
	osgSlug::Font* font = sansFont();
	// Pixel centers off the glyphs' edges (baselines lie at whole units, and so do the pens of
	// a text box that starts at the origin), where float rounding decides on the CPU and the GPU.
	const slughorn::GridFrame frame{-4.13, 40.37, 1, 320, 120};

	for(bool kerning : {true, false}) {
		osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(font);

		text->setCharacterSize(24);
		text->setKerning(kerning);
		text->setText("AVATAR Wave To\nfinal \xC3\xA9t\xC3\xA9 \xCE\xA9\nYou LTAV");
		text->addColorRange(0, 6, {1, 0.6f, 0.1f, 1});

		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->addDrawable(text.get());

		osg::ref_ptr<osg::Image> image = render(geode.get(), View::ortho(frame));
		const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*font->getAtlas(), text->getComposite(), frame);
		const int worst = worstChannelDifference(*image, expected);

		const std::string png = (std::filesystem::temp_directory_path() / (std::string("osgSlug_text_kerning_") + (kerning ? "on" : "off") + ".png")).string();

		osgSlug::writePNG(*image, png);
		std::printf("    kerning %s: max %d/255 vs the CPU renderer; %s\n", kerning ? "on" : "off", worst, png.c_str());
		EXPECT_LE(worst, 3);
	}
}

TEST(Text, ColorEmojiDrawsItsLayersAsTheCpuRendererDoes) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
	osg::ref_ptr<osgSlug::Font> emoji = new osgSlug::Font(SLUGHORN_DATA_DIR "/SlughornTestCOLRv0.ttf", atlas.get());

	ASSERT_EQ(emoji->loadColor({0xE000, 0xE001}), 2u);
	atlas->build();
	atlas->packTextures();

	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(emoji.get());

	text->setCharacterSize(32);
	text->setText("\xEE\x80\x80\xEE\x80\x81");

	// U+E000: square + disc; U+E001: square, bar, disc.
	ASSERT_EQ(text->getComposite().layers.size(), 5u);

	const slughorn::GridFrame frame{-2, 36, 1, 72, 44};
	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(text.get());

	osg::ref_ptr<osg::Image> image = render(geode.get(), View::ortho(frame));
	const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*atlas, text->getComposite(), frame);
	const int worst = worstChannelDifference(*image, expected);
	const auto lit = std::count_if(expected.pixels.begin(), expected.pixels.end(), [](const slughorn::Color& c) { return c.a > 0.5f; });

	EXPECT_GT(lit, 300);
	EXPECT_LE(worst, 3);
}

} // namespace
