// osgSlug scenes saved as OSG scene files (.osgt text, .osgb binary) through the
// osgdb_serializers_osgslug wrappers and read back: the same pixels, the same layer state, one
// atlas still shared; a scene saved by this version still loads (a committed file); a damaged
// atlas inside a scene is refused with the atlas reader's message.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <osg/Group>
#include <osgDB/ReadFile>
#include <osgDB/Registry>
#include <osgDB/WriteFile>
#include <osgSlug/SubdividedDrawable.hpp>
#include <osgSlug/Text.hpp>
#include <slughorn/gradient.hpp>

#include "gl_harness.hpp"
#include "sans_font.hpp"

namespace {

using namespace slughorn::literals;
using osgSlug::test::View;

// The plugin directory first on osgDB's library path (OSG's own plugins stay after it).
void usePlugins() {
	static const bool onPath = [] {
		osgDB::Registry::instance()->getLibraryFilePathList().push_front(OSGDB_SLUG_LIBRARY_PATH);
		return true;
	}();

	(void)onPath;
}

std::string scratchFile(const std::string& name) {
	const std::filesystem::path dir = std::filesystem::temp_directory_path() / "osgslug-scene-files";

	std::filesystem::create_directories(dir);

	return (dir / name).string();
}

// What the scene uses of each class: a gradient composite with runtime changes on the SSBO path,
// the same atlas on the GL3 path, a bent subdivided drawable, and a Text with an outline.
struct Scene {
	osg::ref_ptr<osg::Group> root = new osg::Group;
	osg::ref_ptr<osgSlug::ShapeDrawable> ssbo;
	osg::ref_ptr<osgSlug::ShapeDrawable> gl3;
	osg::ref_ptr<osgSlug::GL3SubdividedDrawable> bent;
	osg::ref_ptr<osgSlug::Text> text;
};

Scene makeScene() {
	Scene s;
	osg::ref_ptr<osgSlug::Font> font = osgSlug::test::packedSans();
	osgSlug::Atlas* atlas = font->getAtlas();
	slughorn::GradientInfo linear;

	linear.type = slughorn::GradientInfo::Type::Linear;
	linear.transform = slughorn::buildLinearGradientMatrix(0, 0, 1, 0.5_cv);
	linear.stops = {{0, {1, 0, 0, 1}}, {1, {0, 0, 1, 1}}};

	const uint32_t gradient = atlas->addGradient(linear);

	atlas->packTextures();

	slughorn::CompositeShape composite;

	composite.layers.push_back(slughorn::Layer{.key = 'S', .transform = {0.1_cv, 0.2_cv, 0}, .gradientId = gradient});
	composite.layers.push_back(slughorn::Layer{.key = 'g', .color = {0.2_cv, 0.8_cv, 0.3_cv, 1}, .transform = {0.8_cv, 0.2_cv, 0}});
	composite.layers.push_back(slughorn::Layer{.key = '@', .color = {1, 1, 0, 1}, .transform = {1.4_cv, 0.2_cv, 0}});

	s.ssbo = osgSlug::test::makeDrawable(osgSlug::test::Path::SSBO, atlas, composite);
	s.ssbo->setLayerColor(1, {0.9_cv, 0.1_cv, 0.6_cv, 0.8_cv});
	s.ssbo->setLayerVisible(2, false);
	s.ssbo->setLayerEffectId(0, osgSlug::ShapeDrawable::EFFECT_ROTATE, 0.1_cv);

	slughorn::CompositeShape lower = composite;

	for(slughorn::Layer& layer : lower.layers) layer.transform.y -= 1.2_cv;

	s.gl3 = osgSlug::test::makeDrawable(osgSlug::test::Path::GL3, atlas, lower);

	slughorn::CompositeShape third = composite;

	for(slughorn::Layer& layer : third.layers) layer.transform.x += 2.2_cv;

	s.bent = new osgSlug::GL3SubdividedDrawable(atlas, third);
	s.bent->setStepsU(6);
	s.bent->setStepsV(3);
	s.bent->setPositionCallback([](slughorn::slug_t u, slughorn::slug_t v) {
		return osg::Vec3(2.2f + 1.6f * u, 0.1f + 0.9f * v + 0.2f * std::sin(3.0f * u), 0.0f);
	});
	s.bent->compile();
	s.bent->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());

	s.text = new osgSlug::Text(font.get());
	s.text->setCharacterSize(0.5f);
	s.text->setPosition(osg::Vec3(0.1f, -2.0f, 0.0f));
	s.text->setColor(osg::Vec4(0.3f, 0.7f, 1.0f, 1.0f));
	s.text->setBackdropType(osgSlug::Text::OUTLINE);
	s.text->setBackdropColor(osg::Vec4(1.0f, 0.2f, 0.0f, 1.0f));
	s.text->setAlignment(osgSlug::Text::LEFT_BASE_LINE);
	s.text->addColorRange(0, 2, osg::Vec4(1.0f, 1.0f, 0.0f, 1.0f));
	s.text->setText("Slug, saved");

	for(osg::Drawable* d : {static_cast<osg::Drawable*>(s.ssbo.get()), static_cast<osg::Drawable*>(s.gl3.get()), static_cast<osg::Drawable*>(s.bent.get()),
			static_cast<osg::Drawable*>(s.text.get())})
		s.root->addChild(osgSlug::test::geodeOf(d));

	return s;
}

View sceneView() {
	View view;

	view.projection = osg::Matrixd::ortho(-0.2, 4.2, -2.6, 1.6, -1.0, 1.0);
	view.width = 176;
	view.height = 168;

	return view;
}

// The drawables of a read scene by class, in scene order.
template<class T>
void collect(osg::Node* node, std::vector<T*>& found) {
	if(!node) return;

	if(T* d = dynamic_cast<T*>(node)) found.push_back(d);

	if(osg::Group* group = node->asGroup())
		for(unsigned int i = 0; i < group->getNumChildren(); i++) collect(group->getChild(i), found);
}

template<class T>
std::vector<T*> drawablesOf(osg::Node* root) {
	std::vector<T*> found;

	collect(root, found);

	return found;
}

class SceneFile: public testing::TestWithParam<const char*> {};

TEST_P(SceneFile, ReadsBackAsTheSamePixelsAndLayerState) {
	usePlugins();

	Scene scene = makeScene();
	const osg::ref_ptr<osg::Image> before = osgSlug::test::render(scene.root.get(), sceneView());
	const std::string file = scratchFile(std::string("scene.") + GetParam());

	ASSERT_TRUE(osgDB::writeNodeFile(*scene.root, file)) << file;

	const osg::ref_ptr<osg::Node> read = osgDB::readNodeFile(file);

	ASSERT_TRUE(read.valid()) << file;

	const std::vector<osgSlug::ShapeDrawable*> drawables = drawablesOf<osgSlug::ShapeDrawable>(read.get());
	const std::vector<osgSlug::Text*> texts = drawablesOf<osgSlug::Text>(read.get());
	const std::vector<osgSlug::GL3SubdividedDrawable*> bent = drawablesOf<osgSlug::GL3SubdividedDrawable>(read.get());

	// The Text and the subdivided drawable are ShapeDrawables too.
	ASSERT_EQ(drawables.size(), 4u);
	ASSERT_EQ(texts.size(), 1u);
	ASSERT_EQ(bent.size(), 1u);
	EXPECT_STREQ(drawables[0]->className(), "SSBOShapeDrawable");
	EXPECT_STREQ(drawables[1]->className(), "GL3ShapeDrawable");
	EXPECT_EQ(drawables[0]->getComposite(), scene.ssbo->getComposite()) << "colors, visibility and effects as they were changed at run time";
	EXPECT_EQ(drawables[1]->getComposite(), scene.gl3->getComposite());
	EXPECT_EQ(bent[0]->getStepsU(), 6u);
	EXPECT_EQ(bent[0]->getStepsV(), 3u);
	EXPECT_TRUE(drawables[0]->isCompiled() && drawables[1]->isCompiled() && bent[0]->isCompiled());
	EXPECT_EQ(drawables[0]->getAtlas(), drawables[1]->getAtlas()) << "one atlas, shared as it was";
	EXPECT_EQ(drawables[0]->getAtlas(), bent[0]->getAtlas());
	EXPECT_EQ(drawables[0]->getAtlas(), texts[0]->getAtlas()) << "the Text's font draws into the same atlas";
	EXPECT_EQ(texts[0]->getText(), "Slug, saved");
	EXPECT_EQ(texts[0]->getBackdropType(), osgSlug::Text::OUTLINE);
	ASSERT_EQ(texts[0]->getColorRanges().size(), 1u);
	EXPECT_EQ(texts[0]->getColorRanges()[0].end, 2u);
	ASSERT_NE(texts[0]->getFont(), nullptr);
	EXPECT_EQ(texts[0]->getFont()->path(), osgSlug::test::SANS);

	const osg::ref_ptr<osg::Image> after = osgSlug::test::render(read.get(), sceneView());

	EXPECT_GT(osgSlug::test::litPixels(*before, 0), 2000) << "the scene draws";
	EXPECT_TRUE(osgSlug::test::samePixels(*before, *after)) << "the read scene draws the same pixels";
}

INSTANTIATE_TEST_SUITE_P(Formats, SceneFile, testing::Values("osgt", "osgb"), [](const testing::TestParamInfo<const char*>& info) { return std::string(info.param); });

// A scene saved by this version of osgSlug (tests/osgSlug/data/scene-v1.osgt: an SSBO drawable of
// "Slug" over an atlas of those glyphs, written by SceneFile's wrappers): later versions must
// still read it, and it draws what the same drawable built now draws.
TEST(SceneFileVersions, ASavedSceneStillLoads) {
	usePlugins();

	const osg::ref_ptr<osg::Node> read = osgDB::readNodeFile(SLUGHORN_TEST_DATA_DIR "/scene-v1.osgt");

	ASSERT_TRUE(read.valid());

	const std::vector<osgSlug::ShapeDrawable*> drawables = drawablesOf<osgSlug::ShapeDrawable>(read.get());

	ASSERT_EQ(drawables.size(), 1u);

	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
	osg::ref_ptr<osgSlug::Font> font = new osgSlug::Font(osgSlug::test::SANS, atlas.get());

	font->load({'S', 'l', 'u', 'g'});
	atlas->packTextures();

	slughorn::CompositeShape composite;
	slughorn::slug_t x = 0;

	for(const char c : std::string("Slug")) {
		composite.layers.push_back(slughorn::Layer{.key = uint32_t(c), .color = {0.1_cv, 0.3_cv, 0.9_cv, 1}, .transform = {x, 0.3_cv, 0}});
		x += atlas->getShape(uint32_t(c))->advance;
	}

	EXPECT_EQ(drawables[0]->getComposite(), composite);

	View view;

	view.projection = osg::Matrixd::ortho(-0.1, 2.3, 0.0, 1.2, -1.0, 1.0);
	view.width = 120;
	view.height = 60;

	const osg::ref_ptr<osg::Image> saved = osgSlug::test::render(read.get(), view);
	const osg::ref_ptr<osg::Image> now = osgSlug::test::render(osgSlug::test::geodeOf(osgSlug::test::makeDrawable(osgSlug::test::Path::SSBO, atlas.get(), composite).get()).get(), view);

	EXPECT_GT(osgSlug::test::litPixels(*now, 0), 500);
	EXPECT_TRUE(osgSlug::test::samePixels(*saved, *now));
}

// A scene whose atlas was damaged is not read, and osgDB says why in the atlas reader's words.
TEST(SceneFileVersions, ADamagedAtlasIsRefusedByName) {
	usePlugins();

	std::ifstream in(SLUGHORN_TEST_DATA_DIR "/scene-v1.osgt");
	std::stringstream text;

	text << in.rdbuf();

	std::string damaged = text.str();
	const std::size_t at = damaged.find("format_version");

	ASSERT_NE(at, std::string::npos);
	damaged.replace(at, 14, "format_versiox");

	const std::string file = scratchFile("damaged.osgt");

	std::ofstream(file) << damaged;

	// Held here: restoring the previous handler drops osg's reference to it.
	const osg::ref_ptr<osgSlug::test::NoticeLog> log = new osgSlug::test::NoticeLog;
	osg::ref_ptr<osg::NotifyHandler> previous = osg::getNotifyHandler();

	osg::setNotifyHandler(log.get());

	const osg::ref_ptr<osg::Node> read = osgDB::readNodeFile(file);

	osg::setNotifyHandler(previous.get());

	const std::vector<osgSlug::ShapeDrawable*> drawables = drawablesOf<osgSlug::ShapeDrawable>(read.get());

	EXPECT_TRUE(drawables.empty() || !drawables[0]->isCompiled());
	EXPECT_NE(log->text().find("format_version"), std::string::npos) << log->text();
}

} // namespace
