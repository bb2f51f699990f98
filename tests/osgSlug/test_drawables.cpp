#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <cairo.h>

#include <osg/MatrixTransform>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <slughorn/canvas.hpp>
#include <slughorn/composite_render.hpp>
#include <slughorn/exact_coverage.hpp>
#include <slughorn/freetype.hpp>

#include "../slughorn/coverage_check.hpp"
#include "../slughorn/test_shapes.hpp"
#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;
using slughorn::slug_t;

struct GlyphCase {
	Path path;
	uint32_t codepoint;
	double pixelsPerEm;
};

std::string caseName(const testing::TestParamInfo<GlyphCase>& info) {
	return std::string(pathName(info.param.path)) + "_U" + std::to_string(info.param.codepoint) + "_" + std::to_string(int(info.param.pixelsPerEm)) + "px";
}

class GlyphPixels: public testing::TestWithParam<GlyphCase> {};

// Every pixel of a glyph at em scale equals the CPU renderer's coverage within 2/255.
TEST_P(GlyphPixels, MatchTheCpuRenderer) {
	const GlyphCase& c = GetParam();
	osgSlug::Atlas* atlas = asciiFontAtlas();
	const slughorn::render::Sampler sampler = slughorn::render::decode(*atlas, slughorn::Key(c.codepoint));
	// A window a little larger than the glyph box, at a fractional offset from the pixel grid.
	const slughorn::Shape& shape = sampler.shape();
	const auto size = uint32_t(std::ceil((std::max(shape.width, shape.height) + 0.2) * c.pixelsPerEm));
	const slughorn::GridFrame frame{shape.bearingX - 0.1 - 0.37 / c.pixelsPerEm, shape.bearingY + 0.1 + 0.21 / c.pixelsPerEm, c.pixelsPerEm, size, size};

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(c.path, atlas, singleLayer(slughorn::Key(c.codepoint)));
	osg::ref_ptr<osg::Image> image = render(geodeOf(drawable.get()).get(), View::ortho(frame));
	const Difference d = compare(*image, sampler.renderFrame(frame));

	RecordProperty("difference", d.summary());
	std::printf("    %s: %s (%d lit pixels)\n", caseName({c, 0}).c_str(), d.summary().c_str(), d.litPixels);

	EXPECT_GT(d.litPixels, 20);
	EXPECT_LE(d.max, 2) << d.summary();
}

INSTANTIATE_TEST_SUITE_P(Sizes, GlyphPixels,
	testing::Values(
		GlyphCase{Path::SSBO, 'g', 64}, GlyphCase{Path::GL3, 'g', 64},
		GlyphCase{Path::SSBO, '@', 48}, GlyphCase{Path::GL3, '@', 48},
		GlyphCase{Path::SSBO, 'W', 16}, GlyphCase{Path::GL3, 'W', 16},
		GlyphCase{Path::SSBO, '&', 200}, GlyphCase{Path::GL3, '&', 200}),
	caseName);

} // namespace

namespace {

struct ViewCase {
	Path path;
	double degrees;     // rotation about z
	bool perspective;
};

std::string viewName(const testing::TestParamInfo<ViewCase>& info) {
	return std::string(pathName(info.param.path)) + "_" + std::to_string(int(info.param.degrees)) + "deg" + (info.param.perspective ? "_perspective" : "");
}

class ViewPixels: public testing::TestWithParam<ViewCase> {};

// A glyph drawn at 40 units per em, rotated (and seen in perspective, tilted 35 degrees), against
// the CPU renderer sampled at the same object-space points with the local pixel scale.
TEST_P(ViewPixels, MatchTheCpuRenderer) {
	const ViewCase& c = GetParam();
	osgSlug::Atlas* atlas = asciiFontAtlas();
	const slughorn::render::Sampler sampler = slughorn::render::decode(*atlas, slughorn::Key('R'));
	const double scale = 40.0;
	const slughorn::Transform at{-15.0f, -20.0f, 0.0f};
	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(c.path, atlas, singleLayer(slughorn::Key('R'), slug_t(scale), at));
	View view;

	view.width = view.height = 64;
	view.view = osg::Matrixd::rotate(osg::DegreesToRadians(c.degrees), osg::Vec3d(0, 0, 1));

	if(c.perspective) {
		view.view = view.view * osg::Matrixd::rotate(osg::DegreesToRadians(-35.0), osg::Vec3d(1, 0, 0)) * osg::Matrixd::translate(0, 0, -80);
		view.projection = osg::Matrixd::perspective(45.0, 1.0, 1.0, 500.0);
	}

	else view.projection = osg::Matrixd::ortho(-32.0, 32.0, -32.0, 32.0, -1.0, 1.0);

	osg::ref_ptr<osg::Image> image = render(geodeOf(drawable.get()).get(), view);
	const Difference d = compare(*image, cpuCoverage(sampler, view, {at.x, at.y}, scale));

	RecordProperty("difference", d.summary());
	std::printf("    %s: %s (%d lit pixels)\n", viewName({c, 0}).c_str(), d.summary().c_str(), d.litPixels);

	EXPECT_GT(d.litPixels, 300);
	// Rotation keeps the scale isotropic, so the CPU renderer sees the same pixels; under
	// perspective the GPU's per-axis scale differs slightly from the CPU's single one.
	EXPECT_LE(d.max, c.perspective ? 16 : 2) << d.summary();
	EXPECT_LE(d.mean, c.perspective ? 0.5 : 0.05) << d.summary();
}

INSTANTIATE_TEST_SUITE_P(Views, ViewPixels,
	testing::Values(
		ViewCase{Path::SSBO, 30, false}, ViewCase{Path::GL3, 30, false},
		ViewCase{Path::SSBO, 90, false}, ViewCase{Path::GL3, 137, false},
		ViewCase{Path::SSBO, 20, true}, ViewCase{Path::GL3, 20, true}),
	viewName);

} // namespace

namespace {

// A context below the version asked for is a clear error, not a black image.
TEST(HeadlessRenderer, NamesTheMissingGLVersion) {
	try {
		osgSlug::HeadlessRenderer renderer(8, 8, 9.9);
		FAIL() << "no machine has OpenGL 9.9";
	} catch(const std::runtime_error& e) {
		EXPECT_NE(std::string(e.what()).find("found, 9.9 needed"), std::string::npos) << e.what();
	}

	EXPECT_THROW(osgSlug::HeadlessRenderer(0, 8), std::runtime_error);
}

// writePNG writes rows top-down: a shape in the upper half of the view is in the upper rows of
// the file (read back with Cairo, which knows nothing of OSG's bottom-up images).
TEST(HeadlessRenderer, WritesPngTopRowFirst) {
	osgSlug::Atlas* atlas = asciiFontAtlas();
	const slughorn::GridFrame frame{-0.1, 2.0, 16, 32, 32};  // 'T' (em 0..0.73) sits in the lower half
	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(Path::SSBO, atlas, singleLayer(slughorn::Key('T'), 1, {0, 1.05f, 0}));
	osg::ref_ptr<osg::Image> image = render(geodeOf(drawable.get()).get(), View::ortho(frame));
	const std::string path = testing::TempDir() + "osgslug_orientation.png";

	osgSlug::writePNG(*image, path);

	cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());

	ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);

	const unsigned char* data = cairo_image_surface_get_data(png);
	const int stride = cairo_image_surface_get_stride(png);
	int top = 0;
	int bottom = 0;

	for(int row = 0; row < 32; row++) {
		for(int col = 0; col < 32; col++) (row < 16 ? top : bottom) += data[row * stride + col * 4 + 3] > 0;
	}

	cairo_surface_destroy(png);

	EXPECT_GT(top, 20);
	EXPECT_EQ(bottom, 0);
	EXPECT_THROW(osgSlug::writePNG(*image, "/nonexistent-dir/x.png"), std::runtime_error);
}

} // namespace

namespace {

// Two atlases in one Geode: each drawable merges its own atlas' state and draws correctly.
TEST(MultipleAtlases, TwoAtlasesShareOneGeode) {
	osgSlug::Atlas* font = asciiFontAtlas();
	osg::ref_ptr<osgSlug::Atlas> shapes = new osgSlug::Atlas(64);
	slughorn::Atlas::ShapeInfo bar;

	bar.curves = slughorn::test::rectangle(0, 0, 0.5, 1);
	shapes->addShape(slughorn::Key("bar"), bar);
	shapes->build();
	shapes->packTextures();

	const slughorn::GridFrame frame{-0.2, 1.1, 32, 64, 48};
	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(makeDrawable(Path::SSBO, font, singleLayer(slughorn::Key('e'))).get());
	geode->addDrawable(makeDrawable(Path::GL3, shapes.get(), singleLayer(slughorn::Key("bar"), 1, {1.0f, 0.0f, 0.0f})).get());

	osg::ref_ptr<osg::Image> image = render(geode.get(), View::ortho(frame));
	slughorn::render::Grid expected = slughorn::render::decode(*font, slughorn::Key('e')).renderFrame(frame);
	const slughorn::render::Grid barCoverage = slughorn::render::decode(*shapes, slughorn::Key("bar")).renderFrame({frame.left - 1.0, frame.top, frame.pixelsPerEm, frame.width, frame.height});

	// The shapes don't overlap: the expected image is the sum of both.
	for(std::size_t i = 0; i < expected.pixels.size(); i++) expected.pixels[i] += barCoverage.pixels[i];

	const Difference d = compare(*image, expected);

	EXPECT_GT(d.litPixels, 500);
	EXPECT_LE(d.max, 2) << d.summary();
}

// A 20,000-glyph drawable (32-bit indices, 80,000 vertices) renders every glyph correctly:
// checked against the CPU renderer on a sample of 400 cells spread over the whole page.
TEST(LargeDrawables, TwentyThousandGlyphs) {
	osgSlug::Atlas* atlas = asciiFontAtlas();
	constexpr int COLUMNS = 160;
	constexpr int ROWS = 125;
	constexpr int CELL_W = 10;
	constexpr int CELL_H = 12;
	constexpr double PPEM = 8;
	const int width = COLUMNS * CELL_W;
	const int height = ROWS * CELL_H;
	slughorn::CompositeShape page;

	// Glyph origins at (col * CELL_W + 1, row * CELL_H + 3) pixels: boxes stay inside their cells.
	for(int i = 0; i < COLUMNS * ROWS; i++) {
		slughorn::Layer layer;

		layer.key = slughorn::Key(uint32_t('!' + i % 94));
		layer.scale = slug_t(PPEM);
		layer.transform = {slug_t((i % COLUMNS) * CELL_W + 1), slug_t((i / COLUMNS) * CELL_H + 3), 0};
		page.layers.push_back(layer);
	}

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(Path::SSBO, atlas, page);
	View view;

	view.width = width;
	view.height = height;
	view.projection = osg::Matrixd::ortho(0, width, 0, height, -1, 1);

	osg::ref_ptr<osg::Image> image = render(geodeOf(drawable.get()).get(), view);
	int worst = 0;
	int lit = 0;

	for(int n = 0; n < 400; n++) {
		const int i = (n * 7919) % (COLUMNS * ROWS);
		const int cellX = (i % COLUMNS) * CELL_W;
		const int cellY = (i / COLUMNS) * CELL_H;
		const slughorn::Layer& layer = page.layers[std::size_t(i)];
		const slughorn::GridFrame cell{(cellX - double(layer.transform.x)) / PPEM, (cellY + CELL_H - double(layer.transform.y)) / PPEM, PPEM, CELL_W, CELL_H};
		const slughorn::render::Grid expected = slughorn::render::decode(*atlas, layer.key).renderFrame(cell);

		for(int row = 0; row < CELL_H; row++) {
			for(int col = 0; col < CELL_W; col++) {
				const int want = int(std::lround(expected.at(uint32_t(row), uint32_t(col)) * 255));
				const int got = image->data(unsigned(cellX + col), unsigned(cellY + CELL_H - 1 - row))[3];

				worst = std::max(worst, std::abs(want - got));
				lit += want > 0;
			}
		}
	}

	EXPECT_GT(lit, 5000);
	EXPECT_LE(worst, 2);
}

} // namespace

namespace {

// Glyph-swap cycling: a digit counter whose digits share one box (LoadConfig::uniform) swaps
// a layer's glyph in place; the pixels are then exactly the new glyph's.
TEST(GlyphSwap, UniformDigitsSwapInPlace) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(256);
	slughorn::freetype::LoadConfig config;

	config.uniform = true;
	slughorn::freetype::loadFontGlyphs(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", {'0', '1', '2', '3', '4', '5', '6', '7', '8', '9'}, *atlas, config);
	atlas->build();
	atlas->packTextures();

	const slughorn::GridFrame frame{-0.1, 1.0, 40, 32, 48};

	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<osgSlug::ShapeDrawable> counter = makeDrawable(path, atlas.get(), singleLayer(slughorn::Key('0')));
		const osg::BoundingBox before = counter->getBoundingBox();

		counter->setLayerShape(0, slughorn::Key('7'));
		counter->dirtyLayers(0);

		const osg::BoundingBox after = counter->getBoundingBox();

		EXPECT_EQ(before.xMin(), after.xMin()) << "uniform boxes: the quad stays put";
		EXPECT_EQ(before.yMax(), after.yMax());

		osg::ref_ptr<osg::Image> image = render(geodeOf(counter.get()).get(), View::ortho(frame));
		const Difference d = compare(*image, slughorn::render::decode(*atlas, slughorn::Key('7')).renderFrame(frame));

		EXPECT_GT(d.litPixels, 100);
		EXPECT_LE(d.max, 2) << d.summary();

		counter->setLayerShapeIndex(0, atlas->getShape(slughorn::Key('3'))->index);
		counter->dirtyLayers(0);
		image = render(geodeOf(counter.get()).get(), View::ortho(frame));
		EXPECT_LE(compare(*image, slughorn::render::decode(*atlas, slughorn::Key('3')).renderFrame(frame)).max, 2);
	}
}

} // namespace

namespace {

// Text mode: the GPU's 2 x 2 grid of samples per pixel against exact coverage, plain, and
// with stem darkening and gamma, which the shader applies to its average (c + c (1 - c) / 2, then
// c^gamma), applied to the exact coverage.
TEST(TextMode, MatchesExactCoverage) {
	osgSlug::Atlas* atlas = asciiFontAtlas();
	const slughorn::Shape& shape = *atlas->getShape(slughorn::Key('a'));
	const slughorn::GridFrame frame{-0.05, 0.65, 24, 20, 20};
	const std::vector<double> exact = slughorn::exact::coverage(shape.curves, frame, shape.fillRule);
	const float gamma = 0.8f;
	std::vector<double> darkened;

	for(const double c : exact) darkened.push_back(std::pow(c + c * (1 - c) * 0.5, double(gamma)));

	// The same for both paths (they draw the same pixels).
	const slughorn::test::ErrorBounds plain{0.0016, 0.0046};
	const slughorn::test::ErrorBounds withDarkening{0.0019, 0.0066};

	for(Path path : {Path::SSBO, Path::GL3}) {
		for(const bool darken : {false, true}) {
			osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(path, atlas, singleLayer(slughorn::Key('a')));

			osgSlug::setTextMode(drawable->getOrCreateStateSet(), true, darken, darken ? gamma : 1.0f);

			osg::ref_ptr<osg::Image> image = render(geodeOf(drawable.get()).get(), View::ortho(frame));
			const slughorn::test::ErrorStats stats =
				slughorn::test::compare(alphaGrid(*image, frame.width, frame.height), darken ? darkened : exact, slughorn::test::STREAK_8BIT);
			const std::string name = std::string("text mode ") + pathName(path) + (darken ? ", darkened" : "");

			slughorn::test::report(name.c_str(), stats);
			slughorn::test::expectWithin(stats, darken ? withDarkening : plain, name);
		}
	}

	osg::ref_ptr<osg::StateSet> stateSet = new osg::StateSet;

	EXPECT_THROW(osgSlug::setTextMode(stateSet.get(), true, false, 0.0f), std::invalid_argument);
}

} // namespace

namespace {

// Under DrawThreadPerContext the update phase of the next frame overlaps this frame's draw:
// layer changes made between frames (a DYNAMIC drawable) still land whole, frame by frame.
TEST(Threading, LayerChangesUnderDrawThreadPerContext) {
	osgSlug::Atlas* atlas = asciiFontAtlas();
	const slughorn::GridFrame frame{-0.1, 0.9, 24, 24, 24};
	TestRenderer renderer(24, 24, 4.3);
	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(Path::SSBO, atlas, singleLayer(slughorn::Key('o')));
	const View view = View::ortho(frame);

	renderer.viewer().setThreadingModel(osgViewer::Viewer::DrawThreadPerContext);
	renderer.camera()->setProjectionMatrix(view.projection);
	renderer.setSceneData(geodeOf(drawable.get()).get());

	for(int i = 0; i < 12; i++) {
		const float level = float(i % 4) / 3.0f;

		drawable->setLayerColor(0, {level, 1.0f - level, 0.5f, 1.0f});
		drawable->dirtyLayers(0);
		renderer.render(1);
	}

	// The last change (i = 11: level 1, pure red + half blue) is what the final frames show.
	osg::ref_ptr<osg::Image> image = renderer.render(2);
	const slughorn::render::Grid coverage = slughorn::render::decode(*atlas, slughorn::Key('o')).renderFrame(frame);

	EXPECT_LE(compare(*image, coverage, 0, 1.0f).max, 2);
	EXPECT_LE(compare(*image, coverage, 1, 0.0f).max, 0);
	EXPECT_LE(compare(*image, coverage, 2, 0.5f).max, 2);
	EXPECT_EQ(drawable->getDataVariance(), osg::Object::DYNAMIC);
}

} // namespace

namespace {

// A Canvas composite (gradient fills of every type, strokes, text) drawn by both paths equals
// the CPU composite renderer, channel by channel.
TEST(CanvasComposite, MatchesTheCpuCompositeRenderer) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
	const std::string font = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

	slughorn::freetype::loadFontGlyphs(font, {'S', 'l', 'u', 'g'}, *atlas);

	slughorn::canvas::Canvas canvas(*atlas);
	const std::vector<slughorn::GradientStop> stops = {{0.0f, {1, 0.9f, 0.2f, 1}}, {0.5f, {0.2f, 0.6f, 1, 0.7f}}, {1.0f, {0.9f, 0.1f, 0.4f, 1}}};

	canvas.roundedRect(0, 0, 200, 60, 12);
	canvas.fillGradient(canvas.createLinearGradient(0, 0, 200, 60, stops));
	canvas.beginPath();
	canvas.circle(40, 30, 24);
	canvas.fillGradient(canvas.createRadialGradient(40, 30, 4, 24, stops));
	canvas.beginPath();
	canvas.circle(160, 30, 22);
	canvas.strokeGradient(5, canvas.createSweepGradient(160, 30, 0.4, 0.4 + 2 * 3.14159265358979, stops));
	canvas.text("Slug", 30, 100, 30, {1, 1, 1, 0.9f}, slughorn::freetype::loadFontMetrics(font), slughorn::canvas::TextAnchorY::CapCenter,
		slughorn::canvas::TextAlignX::Center);

	const slughorn::CompositeShape card = canvas.finalize(slughorn::Key("card"));

	atlas->build();
	atlas->packTextures();

	const slughorn::GridFrame frame{-4, 64, 1, 208, 68};
	const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*atlas, card, frame);

	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<osg::Image> image = render(geodeOf(makeDrawable(path, atlas.get(), card).get()).get(), View::ortho(frame));
		const int worst = worstChannelDifference(*image, expected);

		std::printf("    %s canvas composite (%zu layers): max %d/255\n", pathName(path), card.layers.size(), worst);
		EXPECT_LE(worst, 3);
	}
}

} // namespace

namespace {

// One renderer after another in the same process (the second may get the first's context id):
// both draw correctly, the second does not reuse the first context's program handles.
TEST(HeadlessRenderer, SuccessiveRenderersDrawCorrectly) {
	osgSlug::Atlas* atlas = asciiFontAtlas();
	const slughorn::GridFrame frame{-0.1, 0.9, 20, 20, 20};
	const slughorn::render::Grid expected = slughorn::render::decode(*atlas, slughorn::Key('k')).renderFrame(frame);

	for(int i = 0; i < 2; i++) {
		for(Path path : {Path::SSBO, Path::GL3}) {
			TestRenderer renderer(20, 20, 4.3);
			const View view = View::ortho(frame);

			renderer.camera()->setProjectionMatrix(view.projection);
			renderer.setSceneData(geodeOf(makeDrawable(path, atlas, singleLayer(slughorn::Key('k'))).get()).get());

			const Difference d = compare(*renderer.render(), expected);

			// Detached before the viewer closes, so only the context's own close can release.
			renderer.setSceneData(nullptr);
			EXPECT_GT(d.litPixels, 30);
			EXPECT_LE(d.max, 2) << "renderer " << i << " " << pathName(path) << ": " << d.summary();
		}
	}
}

} // namespace
