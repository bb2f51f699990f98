// The drawable paths as something a drawable uses: presets, Text on both paths, switching after
// compile, and (ctest osgSlug_gl33_fallback) the per-context fallback on a GL 3.3 context
// without shader storage buffers.

#include <gtest/gtest.h>

#include <cstdlib>
#include <mutex>
#include <sstream>

#include <osg/Notify>
#include <osgSlug/Text.hpp>
#include <slughorn/composite_render.hpp>

#include "gl_harness.hpp"
#include "sans_font.hpp"

namespace {

using namespace osgSlug::test;

osg::ref_ptr<osgSlug::Text> paragraph(osgSlug::ShapeDrawable::DrawPath path) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text;

	text->setDrawPath(path);
	text->setFont(sharedSans());
	text->setCharacterSize(20);
	text->setText("Paths: SSBO & GL3\nthe same pixels");
	text->addColorRange(0, 6, {1, 0.5f, 0.1f, 1});

	return text;
}

// Pixel centers off the glyphs' horizontal edges: a sample row exactly on one (y = 22, 24 px
// above the second baseline, meets the top of 't's terminal) is where float rounding of the
// sample position decides whether the horizontal ray sees the edge, on the CPU as on the GPU.
const slughorn::GridFrame TEXT_FRAME{-4, 40, 1, 200, 80};

// The largest channel difference (1/255) between `image` and the CPU composite renderer.
int worstAgainstCpu(const osg::Image& image, const osgSlug::Text& text, const slughorn::GridFrame& frame) {
	return worstChannelDifference(image, slughorn::render::renderComposite(*text.getAtlas(), text.getComposite(), frame));
}

TEST(DrawPath, PresetsAndDefaults) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text;
	osg::ref_ptr<osgSlug::ShapeDrawable> plain = new osgSlug::ShapeDrawable;

	EXPECT_EQ(osg::ref_ptr<osgSlug::SSBOShapeDrawable>(new osgSlug::SSBOShapeDrawable)->getDrawPath(), osgSlug::ShapeDrawable::SSBO);
	EXPECT_EQ(osg::ref_ptr<osgSlug::GL3ShapeDrawable>(new osgSlug::GL3ShapeDrawable)->getDrawPath(), osgSlug::ShapeDrawable::GL3);
	EXPECT_EQ(text->getDrawPath(), osgSlug::ShapeDrawable::SSBO);
	EXPECT_EQ(plain->getDrawPath(), osgSlug::ShapeDrawable::SSBO);
	EXPECT_STREQ(text->className(), "Text");
}

// Text is a ShapeDrawable, not a path's subclass: both paths draw it, identically, and as the
// CPU renderer does.
TEST(DrawPath, TextDrawsTheSamePixelsThroughBothPaths) {
	osg::ref_ptr<osgSlug::Text> ssbo = paragraph(osgSlug::ShapeDrawable::SSBO);
	osg::ref_ptr<osgSlug::Text> gl3 = paragraph(osgSlug::ShapeDrawable::GL3);
	osg::ref_ptr<osg::Image> viaSSBO = render(geodeOf(ssbo.get()).get(), View::ortho(TEXT_FRAME));
	osg::ref_ptr<osg::Image> viaGL3 = render(geodeOf(gl3.get()).get(), View::ortho(TEXT_FRAME));

	EXPECT_GT(litPixels(*viaSSBO, 128), 400);
	EXPECT_TRUE(samePixels(*viaSSBO, *viaGL3));
	EXPECT_LE(worstAgainstCpu(*viaGL3, *gl3, TEXT_FRAME), 3);

	// Only the path that drew keeps data: a GL3 Text has no layer buffer.
	EXPECT_FALSE(ssbo->getLayerBuffer().empty());
	EXPECT_TRUE(gl3->getLayerBuffer().empty());
}

// The StateSets hold no storage-buffer bindings (the drawables bind them when they draw), so a
// context without them never sees one; the SSBO drawables share one program attribute.
TEST(DrawPath, StateSetsCarryNoStorageBufferBindings) {
	osgSlug::Atlas* atlas = sharedSans()->getAtlas();
	osg::ref_ptr<osgSlug::Text> a = paragraph(osgSlug::ShapeDrawable::SSBO);
	osg::ref_ptr<osgSlug::Text> b = paragraph(osgSlug::ShapeDrawable::SSBO);
	osg::ref_ptr<osgSlug::Text> c = paragraph(osgSlug::ShapeDrawable::GL3);

	for(const osg::StateSet* stateSet : std::initializer_list<const osg::StateSet*>{a->getStateSet(), c->getStateSet(), atlas->getSharedStateSet()}) {
		for(unsigned int binding : {osgSlug::Atlas::SHAPE_BUFFER_BINDING, osgSlug::ShapeDrawable::LAYER_BUFFER_BINDING})
			EXPECT_EQ(stateSet->getAttribute(osg::StateAttribute::SHADERSTORAGEBUFFERBINDING, binding), nullptr);
	}

	const osg::StateAttribute* program = a->getStateSet()->getAttribute(osg::StateAttribute::PROGRAM);

	ASSERT_NE(program, nullptr);
	EXPECT_EQ(program, b->getStateSet()->getAttribute(osg::StateAttribute::PROGRAM));
	EXPECT_NE(program, c->getStateSet()->getAttribute(osg::StateAttribute::PROGRAM));

	// Both are osg::Programs with their path's shaders, for whatever inspects them.
	for(const osg::StateAttribute* attribute : std::initializer_list<const osg::StateAttribute*>{program, c->getStateSet()->getAttribute(osg::StateAttribute::PROGRAM)}) {
		const auto* linked = dynamic_cast<const osg::Program*>(attribute);

		ASSERT_NE(linked, nullptr);
		EXPECT_EQ(linked->getNumShaders(), 2u);
	}
}

// A compiled drawable moves to the other path at its next draw, with its layer changes.
TEST(DrawPath, SwitchingAfterCompileKeepsTheLayers) {
	osg::ref_ptr<osgSlug::Text> text = paragraph(osgSlug::ShapeDrawable::SSBO);
	osg::ref_ptr<osg::Geode> geode = geodeOf(text.get());
	osg::ref_ptr<osg::Image> before = render(geode.get(), View::ortho(TEXT_FRAME));

	text->setLayerColor(0, {0.2f, 1, 0.3f, 1});
	text->dirtyLayers();
	text->setDrawPath(osgSlug::ShapeDrawable::GL3);

	osg::ref_ptr<osg::Image> viaGL3 = render(geode.get(), View::ortho(TEXT_FRAME));

	EXPECT_FALSE(samePixels(*before, *viaGL3));
	EXPECT_LE(worstAgainstCpu(*viaGL3, *text, TEXT_FRAME), 3);

	// Changes made while on GL3 reach the SSBO path's buffer too when it comes back.
	text->setLayerVisible(1, false);
	text->dirtyLayers();

	osg::ref_ptr<osg::Image> hiddenGL3 = render(geode.get(), View::ortho(TEXT_FRAME));

	text->setDrawPath(osgSlug::ShapeDrawable::SSBO);

	osg::ref_ptr<osg::Image> hiddenSSBO = render(geode.get(), View::ortho(TEXT_FRAME));

	EXPECT_TRUE(samePixels(*hiddenGL3, *hiddenSSBO));
	EXPECT_LE(worstAgainstCpu(*hiddenSSBO, *text, TEXT_FRAME), 3);
}

// A drawable in the scene before compile() (no atlas yet) draws nothing: no store is made.
TEST(DrawPath, UncompiledDrawablesDrawNothing) {
	osg::ref_ptr<osgSlug::ShapeDrawable> empty = new osgSlug::ShapeDrawable;
	osg::ref_ptr<osg::Image> image = render(geodeOf(empty.get()).get(), View::ortho(TEXT_FRAME));

	EXPECT_EQ(litPixels(*image, 128), 0);
	EXPECT_TRUE(empty->getLayerBuffer().empty());
}

std::size_t occurrences(const std::string& text, const std::string& what) {
	std::size_t count = 0;

	for(std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) count++;

	return count;
}

// Run by ctest osgSlug_gl33_fallback, on a GL 3.3 compatibility context without
// GL_ARB_shader_storage_buffer_object (MESA_GL_VERSION_OVERRIDE=3.3COMPAT): SSBO drawables and
// Texts draw through the GL3 path there, with one notice naming the version.
TEST(DrawPathFallback, SSBODrawablesDrawThroughGL3WithoutStorageBuffers) {
	if(!std::getenv("MESA_GL_VERSION_OVERRIDE")) GTEST_SKIP() << "needs a GL 3.3 context: ctest -R osgSlug_gl33_fallback";

	TestRenderer renderer(int(TEXT_FRAME.width), int(TEXT_FRAME.height), 3.3);

	ASSERT_LT(renderer.context()->glVersion(), 4.3) << "MESA_GL_VERSION_OVERRIDE did not give a GL 3.3 context";

	osg::ref_ptr<NoticeLog> log = new NoticeLog;
	osg::ref_ptr<osg::NotifyHandler> previous = osg::getNotifyHandler();
	const osg::NotifySeverity level = osg::getNotifyLevel();

	osg::setNotifyHandler(log.get());
	osg::setNotifyLevel(osg::NOTICE);

	osg::ref_ptr<osgSlug::Text> text = paragraph(osgSlug::ShapeDrawable::SSBO);
	slughorn::CompositeShape at = osgSlug::ShapeDrawable::compositeFor(*sharedSans()->getAtlas(), sharedSans()->codepointKey(U'@'));

	at.layers[0].transform = {100, -10, 0};
	at.layers[0].scale = 40;

	osg::ref_ptr<osgSlug::SSBOShapeDrawable> glyph = new osgSlug::SSBOShapeDrawable(sharedSans()->getAtlas(), at);
	const View view = View::ortho(TEXT_FRAME);
	osg::ref_ptr<osg::Image> image;

	glyph->compile();
	glyph->getOrCreateStateSet()->merge(*sharedSans()->getAtlas()->createDefaultStateSet());

	renderer.camera()->setViewMatrix(view.view);
	renderer.camera()->setProjectionMatrix(view.projection);
	renderer.setSceneData(geodeOf(text.get()).get());
	image = renderer.render();

	osg::ref_ptr<osg::Image> glyphImage;

	renderer.setSceneData(geodeOf(glyph.get()).get());
	glyphImage = renderer.render(2);
	renderer.setSceneData(nullptr);

	osg::setNotifyHandler(previous.get());
	osg::setNotifyLevel(level);

	EXPECT_GT(litPixels(*image, 128), 400);
	EXPECT_LE(worstAgainstCpu(*image, *text, TEXT_FRAME), 3);
	EXPECT_GT(litPixels(*glyphImage, 128), 300);

	const std::string notices = log->text();

	EXPECT_EQ(occurrences(notices, "shader storage buffers need 4.3"), 1u) << notices;
	EXPECT_NE(notices.find("OpenGL 3.3"), std::string::npos) << notices;
}

} // namespace
