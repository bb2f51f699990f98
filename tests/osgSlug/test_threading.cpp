// One viewer, two graphics contexts (slave cameras on two EGL pbuffers), under every osgViewer
// threading model, while the update traversal changes what they draw each frame: a Text's string
// (new glyphs loaded on demand into its packed atlas, which each context then uploads) and the
// colors and visibility of a drawable's layers. The last frame of each context equals a render of
// the same scene by a fresh context on one thread. `./build.sh tsan` runs this under
// ThreadSanitizer, where the draw threads of both contexts overlap each other and the update.

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <osg/Camera>
#include <osg/Geode>
#include <osgSlug/EGLGraphicsContext.hpp>
#include <osgSlug/FrameReadBack.hpp>
#include <osgSlug/Text.hpp>
#include <osgViewer/Viewer>
#include <slughorn/utf8.hpp>

#include "../bench/measure/charmap_strings.hpp"
#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;

const std::string SANS = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

// A text on the left, three glyph layers on the right (pixel centers off whole units).
const slughorn::GridFrame FRAME{-4.13, 36.37, 1, 256, 48};

// Frames per threading model: each sets a string of new glyphs.
constexpr std::size_t FRAMES = 24;
constexpr std::size_t GLYPHS_PER_FRAME = 6;

// What the update traversal changes, frame by frame: the string, one layer's color and another's
// visibility.
class SceneUpdate: public osg::NodeCallback {
public:
	SceneUpdate(osgSlug::Text* text, osgSlug::ShapeDrawable* layers, std::vector<std::string> strings):
		_text(text), _layers(layers), _strings(std::move(strings)) {}

	void operator()(osg::Node* node, osg::NodeVisitor* visitor) override {
		if(_frame < _strings.size()) apply(_frame++);

		traverse(node, visitor);
	}

	// The changes of frame `i`.
	void apply(std::size_t i) {
		const float level = float(i % 5) / 4.0f;

		_text->setText(_strings[i]);
		_layers->setLayerColor(i % 3, {level, 1.0f - level, 0.5f, 1.0f});
		_layers->setLayerVisible((i + 1) % 3, i % 2 == 0);
		_layers->dirtyLayers();
	}

	std::size_t frames() const { return _frame; }

private:
	osg::ref_ptr<osgSlug::Text> _text;
	osg::ref_ptr<osgSlug::ShapeDrawable> _layers;
	std::vector<std::string> _strings;
	std::size_t _frame = 0;
};

// The scene, built afresh for each threading model: a Text on an atlas packed empty, whose glyphs
// come on demand, and a drawable of three layers of the ASCII atlas's glyphs.
struct Scene {
	osg::ref_ptr<osgSlug::Font> font;
	osg::ref_ptr<osgSlug::Text> text;
	osg::ref_ptr<osgSlug::ShapeDrawable> layers;
	osg::ref_ptr<osg::Geode> root;

	Scene() {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);

		font = new osgSlug::Font(SANS, atlas.get());
		atlas->packTextures();
		text = new osgSlug::Text(font.get());
		text->setCharacterSize(24);

		slughorn::CompositeShape composite;

		for(const char c : {'o', 'x', '#'}) {
			slughorn::Layer layer;

			layer.key = slughorn::Key(uint32_t(c));
			layer.scale = 24;
			layer.transform = {slughorn::cv(170 + 26 * double(composite.layers.size())), 0, 0};
			composite.layers.push_back(layer);
		}

		layers = makeDrawable(Path::SSBO, asciiFontAtlas(), composite);
		root = new osg::Geode;
		root->addDrawable(text.get());
		root->addDrawable(layers.get());
	}
};

// Strings of GLYPHS_PER_FRAME codepoints each, none repeated: every frame loads new glyphs.
std::vector<std::string> freshStrings() {
	const std::vector<uint32_t> covered = slughorn::bench::charmapCodepoints(SANS, FRAMES * GLYPHS_PER_FRAME);
	std::vector<std::string> strings;

	for(std::size_t i = 0; i + GLYPHS_PER_FRAME <= covered.size(); i += GLYPHS_PER_FRAME)
		strings.push_back(slughorn::encodeUtf8({covered.begin() + std::ptrdiff_t(i), covered.begin() + std::ptrdiff_t(i + GLYPHS_PER_FRAME)}).text);

	return strings;
}

// A realized debug context for a slave camera (its GL messages collected like every GL test's).
osg::ref_ptr<osgSlug::EGLGraphicsContext> debugContext() {
	osg::ref_ptr<osgSlug::EGLGraphicsContext> context =
		new osgSlug::EGLGraphicsContext(osgSlug::EGLGraphicsContext::defaultTraits(int(FRAME.width), int(FRAME.height), true).get());

	if(!context->realize()) throw std::runtime_error("cannot realize an EGL context: " + context->error());

	collectGLDebugMessages(*context);

	return context;
}

class Threading: public ::testing::TestWithParam<osgViewer::ViewerBase::ThreadingModel> {};

TEST_P(Threading, TwoContextsDrawWhatTheUpdatesLeft) {
	const std::vector<std::string> strings = freshStrings();
	Scene scene;
	osg::ref_ptr<SceneUpdate> update = new SceneUpdate(scene.text.get(), scene.layers.get(), strings);
	const View view = View::ortho(FRAME);
	std::vector<osg::ref_ptr<osgSlug::FrameReadBack>> readBacks;

	ASSERT_EQ(strings.size(), FRAMES);

	// The reference (below) opened first: a context id of its own, not one recycled from the
	// viewer's contexts, whose drawables' per-context state would say what is uploaded already.
	TestRenderer reference(view.width, view.height, 4.3);
	osg::ref_ptr<osgViewer::Viewer> viewer = new osgViewer::Viewer;

	viewer->setThreadingModel(GetParam());
	viewer->setKeyEventSetsDone(0);
	viewer->getCamera()->setViewMatrix(view.view);
	viewer->getCamera()->setProjectionMatrix(view.projection);

	for(int c = 0; c < 2; c++) {
		osg::ref_ptr<osg::Camera> camera = new osg::Camera;

		camera->setGraphicsContext(debugContext().get());
		camera->setViewport(0, 0, view.width, view.height);
		camera->setDrawBuffer(GL_BACK);
		camera->setReadBuffer(GL_BACK);
		camera->setClearColor(osg::Vec4(0, 0, 0, 0));
		camera->setComputeNearFarMode(osg::CullSettings::DO_NOT_COMPUTE_NEAR_FAR);
		readBacks.push_back(new osgSlug::FrameReadBack);
		camera->setFinalDrawCallback(readBacks.back().get());
		viewer->addSlave(camera.get(), osg::Matrixd(), osg::Matrixd());
	}

	scene.root->setUpdateCallback(update.get());
	viewer->setSceneData(scene.root.get());
	viewer->realize();

	for(std::size_t i = 0; i < FRAMES; i++) viewer->frame();

	// One more frame that no update races: the state the last update left.
	viewer->frame();

	std::vector<osg::ref_ptr<osg::Image>> images;

	for(const osg::ref_ptr<osgSlug::FrameReadBack>& readBack : readBacks) images.push_back(readBack->wait(FRAMES + 1));

	EXPECT_EQ(update->frames(), FRAMES);
	EXPECT_EQ(scene.text->getText(), strings.back());

	// A fresh context draws the same scene on one thread: every glyph uploaded at once.
	scene.root->setUpdateCallback(nullptr);
	reference.camera()->setViewMatrix(view.view);
	reference.camera()->setProjectionMatrix(view.projection);
	reference.setSceneData(scene.root.get());

	osg::ref_ptr<osg::Image> expected = reference.render(1);

	EXPECT_GT(litPixels(*expected, 0), 500);

	for(std::size_t c = 0; c < images.size(); c++) EXPECT_TRUE(samePixels(*images[c], *expected)) << "context " << c;
}

INSTANTIATE_TEST_SUITE_P(EveryModel, Threading,
	::testing::Values(osgViewer::ViewerBase::SingleThreaded, osgViewer::ViewerBase::CullDrawThreadPerContext,
		osgViewer::ViewerBase::DrawThreadPerContext, osgViewer::ViewerBase::CullThreadPerCameraDrawThreadPerContext),
	[](const ::testing::TestParamInfo<osgViewer::ViewerBase::ThreadingModel>& info) {
		switch(info.param) {
		case osgViewer::ViewerBase::SingleThreaded: return std::string("SingleThreaded");
		case osgViewer::ViewerBase::CullDrawThreadPerContext: return std::string("CullDrawThreadPerContext");
		case osgViewer::ViewerBase::DrawThreadPerContext: return std::string("DrawThreadPerContext");
		default: return std::string("CullThreadPerCameraDrawThreadPerContext");
		}
	});

} // namespace
