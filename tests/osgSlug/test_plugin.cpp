// osgdb_slug, the osgDB plugin: atlas files read through osgDB into scenes (structure, layout,
// bounds, pixels against the CPU renderer), its options, its errors, scenes written back, and the
// real osgconv and osgviewer programs loading it.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include <osg/ClearNode>
#include <osg/MatrixTransform>
#include <osgDB/ReadFile>
#include <osgDB/Registry>
#include <osgDB/WriteFile>
#include <osg/Version>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <slughorn/freetype.hpp>
#include <slughorn/serial.hpp>
#ifdef SLUGHORN_HAS_SVG
#include <slughorn/svg.hpp>
#endif

#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;
using ReadStatus = osgDB::ReaderWriter::ReadResult::ReadStatus;

const std::string UPSTREAM_JSON = SLUGHORN_DATA_DIR "/slughorn1/dejavu-ascii.slug";
const std::string UPSTREAM_BINARY = SLUGHORN_DATA_DIR "/slughorn1/dejavu-ascii.slugb";

// Every option supportedOptions() lists, as it lists them.
const std::vector<const char*> PLUGIN_OPTIONS = {"composite=<key>", "text=<utf8>", "path=auto|ssbo|gl3", "grid=<columns>", "size=<units>", "ppem=<pixels>", "color=<color>",
	"background=<color>", "textmode=on|off", "quality=rays|exact", "debug=<0..6>", "upright=on|off", "format=slug|slugb"};

// What the plugin's scene turns the atlas's z = 0 plane into: the x-z plane (osgviewer's home view).
const osg::Matrixd UPRIGHT = osg::Matrixd::rotate(osg::PI_2, osg::X_AXIS);

std::string fileBytes(const std::string& path) {
	std::ifstream in(path, std::ios::binary);
	std::ostringstream bytes;

	bytes << in.rdbuf();

	return bytes.str();
}

void writeBytes(const std::string& path, const std::string& bytes) {
	std::ofstream(path, std::ios::binary) << bytes;
}

// This process's scratch directory, removed when its tests end: test runs of other checkouts
// share the temporary directory.
const std::string& scratchDirectory() {
	static const std::string dir = [] {
		const std::string d = testing::TempDir() + "osgdb_slug_" + std::to_string(getpid()) + "/";

		std::filesystem::create_directories(d);

		return d;
	}();

	return dir;
}

class ScratchCleanup: public testing::Environment {
public:
	void TearDown() override { std::filesystem::remove_all(scratchDirectory()); }
};

testing::Environment* const scratchCleanup = testing::AddGlobalTestEnvironment(new ScratchCleanup);

std::string tempPath(const std::string& name) {
	return scratchDirectory() + name;
}

// The built plugin directory on osgDB's library path, as OSG_LIBRARY_PATH puts it for programs.
osgDB::ReaderWriter* plugin(const std::string& extension = "slugb") {
	static const bool onPath = [] {
		osgDB::Registry::instance()->getLibraryFilePathList().push_front(OSGDB_SLUG_LIBRARY_PATH);

		return true;
	}();

	(void)onPath;

	return osgDB::Registry::instance()->getReaderWriterForExtension(extension);
}

osgDB::ReaderWriter::ReadResult readResult(const std::string& file, const std::string& options = "") {
	osg::ref_ptr<osgDB::Options> o = new osgDB::Options(options);

	return plugin()->readNode(file, o.get());
}

// DejaVu Sans ASCII plus two composites (colored, one half transparent, one scaled), written by
// this library as .slug and .slugb.
struct ProjectFiles {
	std::string json = tempPath("project.slug");
	std::string binary = tempPath("project.slugb");
};

slughorn::Layer layer(uint32_t codepoint, slughorn::Color color, slughorn::Transform at = {}, slughorn::slug_t scale = 1) {
	slughorn::Layer l;

	l.key = codepoint;
	l.color = color;
	l.transform = at;
	l.scale = scale;

	return l;
}

const ProjectFiles& projectFiles() {
	static const ProjectFiles files = [] {
		ProjectFiles f;
		slughorn::Atlas atlas(512);
		slughorn::CompositeShape ok;
		slughorn::CompositeShape big;

		slughorn::freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", atlas);
		ok.layers = {layer('O', {1, 0, 0, 1}), layer('K', {0, 0, 1, 0.5f}, {0.6f, 0, 0})};
		big.layers = {layer('g', {0, 1, 0, 1}, {0, 0, 0}, 2)};
		atlas.addComposite("OK", ok);
		atlas.addComposite("big-g", big);
		atlas.build();
		slughorn::serial::write(atlas, f.json);
		slughorn::serial::write(atlas, f.binary);

		return f;
	}();

	return files;
}

// A scene as the plugin builds it: the background's ClearNode (background=), over the upright
// transform (unless upright=off), over one Geode of osgSlug drawables.
struct Scene {
	osg::ref_ptr<osg::Node> root;
	osg::ClearNode* background = nullptr;
	osg::MatrixTransform* upright = nullptr;
	osg::Geode* geode = nullptr;
	std::vector<osgSlug::ShapeDrawable*> drawables;
};

Scene readScene(const std::string& file, const std::string& options = "") {
	Scene s;

	plugin();

	osg::ref_ptr<osgDB::Options> o = new osgDB::Options(options);

	s.root = osgDB::readRefNodeFile(file, o.get());

	osg::Node* node = s.root.get();

	s.background = dynamic_cast<osg::ClearNode*>(node);

	if(s.background) node = s.background->getNumChildren() == 1 ? s.background->getChild(0) : nullptr;

	s.upright = dynamic_cast<osg::MatrixTransform*>(node);

	if(s.upright) node = s.upright->getNumChildren() == 1 ? s.upright->getChild(0) : nullptr;

	s.geode = node ? node->asGeode() : nullptr;

	for(unsigned i = 0; s.geode && i < s.geode->getNumDrawables(); i++) {
		if(auto* d = dynamic_cast<osgSlug::ShapeDrawable*>(s.geode->getDrawable(i))) s.drawables.push_back(d);
	}

	return s;
}

// Layer boxes in the atlas plane (no expand), in draw order.
std::vector<slughorn::Quad> layerBoxes(const osgSlug::ShapeDrawable& drawable) {
	std::vector<slughorn::Quad> boxes;

	for(const slughorn::Layer& l : drawable.getComposite().layers) {
		const slughorn::Shape* shape = drawable.getAtlas()->getShape(l.key);

		if(shape) boxes.push_back(shape->computeQuad(l.transform, l.scale, 0));
	}

	return boxes;
}

bool overlap(const slughorn::Quad& a, const slughorn::Quad& b) {
	return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// The CPU renderer's picture of the drawables in `view` (object space = the atlas plane): each
// layer's coverage times its alpha, composited in draw order the way the GPU blends
// (premultiplied over). Only the pixels of each layer's box are sampled.
slughorn::render::Grid expectedAlpha(const std::vector<osgSlug::ShapeDrawable*>& drawables, const View& view) {
	slughorn::render::Grid grid;
	std::map<std::pair<const osgSlug::Atlas*, slughorn::Key>, slughorn::render::Sampler> samplers;
	const osg::Matrixd toWindow = view.view * view.projection * osg::Matrixd::translate(1.0, 1.0, 1.0) * osg::Matrixd::scale(0.5 * view.width, 0.5 * view.height, 0.5);

	grid.width = uint32_t(view.width);
	grid.height = uint32_t(view.height);
	grid.pixels.assign(std::size_t(grid.width) * grid.height, 0);

	for(const osgSlug::ShapeDrawable* drawable : drawables) {
		const osgSlug::Atlas* atlas = drawable->getAtlas();

		for(const slughorn::Layer& l : drawable->getComposite().layers) {
			const slughorn::Shape* shape = atlas->getShape(l.key);

			if(!l.visible || !shape || shape->empty()) continue;

			auto found = samplers.find({atlas, l.key});

			if(found == samplers.end()) found = samplers.emplace(std::make_pair(atlas, l.key), slughorn::render::decode(*atlas, l.key)).first;

			const slughorn::render::Sampler& sampler = found->second;
			const slughorn::Quad q = shape->computeQuad(l.transform, l.scale, 0);
			double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;

			for(const osg::Vec3d corner : {osg::Vec3d(q.x0, q.y0, 0), osg::Vec3d(q.x1, q.y0, 0), osg::Vec3d(q.x0, q.y1, 0), osg::Vec3d(q.x1, q.y1, 0)}) {
				const osg::Vec3d w = corner * toWindow;

				x0 = std::min(x0, w.x()), x1 = std::max(x1, w.x()), y0 = std::min(y0, w.y()), y1 = std::max(y1, w.y());
			}

			const int col0 = std::max(0, int(std::floor(x0)) - 1), col1 = std::min(view.width - 1, int(std::ceil(x1)) + 1);
			const int row0 = std::max(0, int(std::floor(view.height - y1)) - 1), row1 = std::min(view.height - 1, int(std::ceil(view.height - y0)) + 1);
			const double scale = l.scale;

			for(int row = row0; row <= row1; row++) {
				for(int col = col0; col <= col1; col++) {
					const osg::Vec3d p = unproject(view, row, col);
					const osg::Vec3d px = unproject(view, row, col + 1);
					const osg::Vec3d py = unproject(view, row + 1, col);
					const double emPerPixel = std::sqrt((px - p).length() * (py - p).length()) / scale;
					const double emX = (p.x() - l.transform.x) / scale;
					const double emY = (p.y() - l.transform.y) / scale;
					const double a = sampler.renderSampleBanded(slughorn::cv(emX), slughorn::cv(emY), slughorn::cv(1.0 / emPerPixel)).fill * l.color.a;
					slughorn::slug_t& dst = grid.at(uint32_t(row), uint32_t(col));

					dst = slughorn::cv(a + dst * (1.0 - a));
				}
			}
		}
	}

	return grid;
}

// An orthographic view of the atlas plane: the box with a margin at `pixelsPerUnit`.
slughorn::GridFrame frameAround(const osg::BoundingBox& box, double pixelsPerUnit) {
	const double margin = 0.2;

	return {box.xMin() - margin, box.yMax() + margin, pixelsPerUnit, uint32_t(std::ceil((box.xMax() - box.xMin() + 2 * margin) * pixelsPerUnit)), uint32_t(std::ceil((box.yMax() - box.yMin() + 2 * margin) * pixelsPerUnit))};
}

// Renders the whole scene (root included) looking at the atlas plane and compares its alpha
// with the CPU renderer's.
void expectPixelsMatchCpu(const Scene& scene, const slughorn::GridFrame& frame) {
	View expected = View::ortho(frame);
	View camera = expected;

	// The camera sees the x-z plane the way `expected` sees the atlas plane.
	camera.view = osg::Matrixd::inverse(UPRIGHT);

	osg::ref_ptr<osg::Image> image = render(scene.root.get(), camera);
	const Difference d = compare(*image, expectedAlpha(scene.drawables, expected));

	std::printf("    %dx%d: %s (%d lit pixels)\n", camera.width, camera.height, d.summary().c_str(), d.litPixels);

	EXPECT_GT(d.litPixels, 200);
	EXPECT_LE(d.max, 2) << d.summary();
}

// ---------------------------------------------------------------------------------------------
// The plugin as osgDB sees it

TEST(PluginRegistration, BothExtensionsFindTheSamePlugin) {
	osgDB::ReaderWriter* binary = plugin("slugb");
	osgDB::ReaderWriter* json = plugin("slug");

	ASSERT_NE(binary, nullptr) << "osgdb_slugb.so not found under " << OSGDB_SLUG_LIBRARY_PATH;
	ASSERT_NE(json, nullptr);
	EXPECT_EQ(binary, json);
	EXPECT_STREQ(binary->className(), "slughorn atlas reader/writer (osgSlug)");

	EXPECT_EQ(binary->supportedOptions().size(), PLUGIN_OPTIONS.size());

	for(const char* option : PLUGIN_OPTIONS) EXPECT_EQ(binary->supportedOptions().count(option), 1u) << option;

	const std::filesystem::path dir = std::filesystem::path(OSGDB_SLUG_LIBRARY_PATH) / ("osgPlugins-" + std::string(osgGetVersion()));

	EXPECT_TRUE(std::filesystem::is_regular_file(dir / "osgdb_slug.so"));
	ASSERT_TRUE(std::filesystem::is_symlink(dir / "osgdb_slugb.so"));
	EXPECT_EQ(std::filesystem::read_symlink(dir / "osgdb_slugb.so"), "osgdb_slug.so");
}

// ---------------------------------------------------------------------------------------------
// Atlas files read into scenes

// The four atlas files: written by this library and by slughorn 1.x, each as .slug and .slugb.
std::string atlasFile(const std::string& kind) {
	if(kind == "ProjectJson") return projectFiles().json;
	if(kind == "ProjectBinary") return projectFiles().binary;

	return kind == "Slughorn1Json" ? UPSTREAM_JSON : UPSTREAM_BINARY;
}

class AtlasFile: public testing::TestWithParam<std::string> {};

// Every file kind: the upright transform over a Geode with the atlas StateSet and osgSlug
// drawables; bounds exact; the pixels of the whole scene those of the CPU renderer.
TEST_P(AtlasFile, ReadsIntoASceneThatRendersAsTheCpuRenderer) {
	const Scene scene = readScene(atlasFile(GetParam()));

	ASSERT_NE(scene.root, nullptr);
	ASSERT_NE(scene.upright, nullptr) << scene.root->className();
	ASSERT_NE(scene.geode, nullptr);
	ASSERT_EQ(scene.drawables.size(), scene.geode->getNumDrawables());
	ASSERT_FALSE(scene.drawables.empty());
	EXPECT_TRUE(scene.upright->getMatrix() == UPRIGHT);
	ASSERT_NE(scene.geode->getStateSet(), nullptr);
	EXPECT_NE(scene.geode->getStateSet()->getTextureAttribute(osgSlug::Atlas::CURVE_TEXTURE_UNIT, osg::StateAttribute::TEXTURE), nullptr);

	const osgSlug::Atlas* atlas = scene.drawables.front()->getAtlas();

	// path=auto: the base class preferring SSBO, which each context's first draw settles.
	for(const osgSlug::ShapeDrawable* d : scene.drawables) {
		EXPECT_STREQ(d->className(), "ShapeDrawable");
		EXPECT_EQ(d->getDrawPath(), osgSlug::ShapeDrawable::SSBO);
		EXPECT_EQ(d->getAtlas(), atlas);
		EXPECT_TRUE(d->isCompiled());
	}

	// What is shown: every composite, in atlas order; an atlas without composites: one grid of
	// its shapes with curves.
	if(atlas->compositeKeys().empty()) {
		std::size_t drawn = 0;

		for(const slughorn::Shape& shape : atlas->shapes()) drawn += !shape.empty();

		ASSERT_EQ(scene.drawables.size(), 1u);
		EXPECT_EQ(scene.drawables[0]->getName(), "shapes");
		EXPECT_EQ(scene.drawables[0]->getNumLayers(), drawn);
	} else {
		ASSERT_EQ(scene.drawables.size(), atlas->compositeKeys().size());

		for(std::size_t i = 0; i < scene.drawables.size(); i++) EXPECT_EQ(scene.drawables[i]->getName(), atlas->compositeKeys()[i].str());
	}

	// Bounds: the Geode's box is that of the layers' shape boxes; the root's lies in the x-z plane.
	osg::BoundingBox layers;
	std::vector<slughorn::Quad> boxes;

	for(const osgSlug::ShapeDrawable* d : scene.drawables) {
		const std::vector<slughorn::Quad> b = layerBoxes(*d);

		for(const slughorn::Quad& q : b) layers.expandBy(osg::BoundingBox(q.x0, q.y0, 0, q.x1, q.y1, 0));

		boxes.insert(boxes.end(), b.begin(), b.end());
	}

	osg::BoundingBox drawn;

	for(const osgSlug::ShapeDrawable* d : scene.drawables) drawn.expandBy(d->getBoundingBox());

	EXPECT_NEAR(drawn.xMin(), layers.xMin(), 0.05);
	EXPECT_NEAR(drawn.xMax(), layers.xMax(), 0.05);
	EXPECT_NEAR(drawn.yMin(), layers.yMin(), 0.05);
	EXPECT_NEAR(drawn.yMax(), layers.yMax(), 0.05);

	const osg::BoundingSphere root = scene.root->getBound();

	EXPECT_NEAR(root.center().x(), layers.center().x(), 0.05);
	EXPECT_NEAR(root.center().y(), 0.0, 1e-5);
	EXPECT_NEAR(root.center().z(), layers.center().y(), 0.05);

	// Grid cells never overlap: every composite's box, or every glyph's, stands alone.
	for(const osgSlug::ShapeDrawable* a : scene.drawables) {
		for(const osgSlug::ShapeDrawable* b : scene.drawables) {
			if(a != b) {
				EXPECT_FALSE(a->getBoundingBox().intersects(b->getBoundingBox())) << a->getName() << " / " << b->getName();
			}
		}
	}

	if(atlas->compositeKeys().empty()) {
		for(std::size_t i = 0; i < boxes.size(); i++) {
			for(std::size_t j = i + 1; j < boxes.size(); j++) EXPECT_FALSE(overlap(boxes[i], boxes[j])) << i << " / " << j;
		}
	}

	expectPixelsMatchCpu(scene, frameAround(drawn, 24));
}

INSTANTIATE_TEST_SUITE_P(Kinds, AtlasFile, testing::Values("ProjectJson", "ProjectBinary", "Slughorn1Json", "Slughorn1Binary"),
	[](const testing::TestParamInfo<std::string>& info) { return info.param; });

// An ordinary window's osg::State (osgviewer's) does not supply osg_ModelViewProjectionMatrix
// unless asked; the drawables ask on their first draw, and that first frame is already right.
TEST(PluginScene, DrawsInAContextThatDidNotAskForMatrixUniforms) {
	const Scene scene = readScene(UPSTREAM_BINARY, "text=Slug");

	ASSERT_EQ(scene.drawables.size(), 1u);

	const slughorn::GridFrame frame = frameAround(scene.drawables[0]->getBoundingBox(), 24);

	renderer(int(frame.width), int(frame.height)).context()->getState()->setUseModelViewAndProjectionUniforms(false);
	expectPixelsMatchCpu(scene, frame);
}

// A font atlas shows its glyphs in key (codepoint) order: rows left to right, top row first, each
// row on one baseline, about as many columns as rows.
TEST(ShapeGrid, ReadsInKeyOrderOnSharedBaselines) {
	const Scene scene = readScene(UPSTREAM_BINARY);

	ASSERT_EQ(scene.drawables.size(), 1u);

	const std::vector<slughorn::Layer>& layers = scene.drawables[0]->getComposite().layers;

	ASSERT_EQ(layers.size(), 94u); // 95 printable ASCII shapes less the empty space

	for(std::size_t i = 0; i < layers.size(); i++) {
		EXPECT_EQ(layers[i].key, slughorn::Key(uint32_t('!' + i))) << i;
		EXPECT_EQ(layers[i].scale, 1.0f) << i;
	}

	// 94 glyphs: 10 columns (the smallest square that holds them).
	for(std::size_t i = 0; i < layers.size(); i++) {
		const std::size_t row = i / 10;
		const std::size_t col = i % 10;

		EXPECT_EQ(layers[i].transform.y, layers[row * 10].transform.y) << i;
		EXPECT_EQ(layers[i].transform.x, layers[col].transform.x) << i;

		if(col > 0) {
			EXPECT_GT(layers[i].transform.x, layers[i - 1].transform.x) << i;
		}
		if(row > 0) {
			EXPECT_LT(layers[i].transform.y, layers[i - 10].transform.y) << i;
		}
	}
}

TEST(ShapeGrid, GridSetsTheColumnsAndSizeScalesEverything) {
	const Scene three = readScene(UPSTREAM_BINARY, "grid=3");
	const Scene one = readScene(UPSTREAM_BINARY);
	const Scene twice = readScene(UPSTREAM_BINARY, "size=2");

	ASSERT_EQ(three.drawables.size(), 1u);
	ASSERT_EQ(one.drawables.size(), 1u);
	ASSERT_EQ(twice.drawables.size(), 1u);

	const std::vector<slughorn::Layer>& l3 = three.drawables[0]->getComposite().layers;
	const std::vector<slughorn::Layer>& l1 = one.drawables[0]->getComposite().layers;
	const std::vector<slughorn::Layer>& l2 = twice.drawables[0]->getComposite().layers;

	ASSERT_EQ(l3.size(), 94u);
	EXPECT_EQ(l3[2].transform.y, l3[0].transform.y);
	EXPECT_LT(l3[3].transform.y, l3[0].transform.y);
	EXPECT_EQ(l3[3].transform.x, l3[0].transform.x);
	EXPECT_EQ(l3[93].transform.x, l3[0].transform.x); // 93 = 31 * 3: the first column of the last row

	// Scaling by a power of two is exact: the layout at size 2 is the one at size 1, doubled.
	ASSERT_EQ(l2.size(), l1.size());

	for(std::size_t i = 0; i < l1.size(); i++) {
		EXPECT_EQ(l2[i].transform.x, 2 * l1[i].transform.x) << i;
		EXPECT_EQ(l2[i].transform.y, 2 * l1[i].transform.y) << i;
		EXPECT_EQ(l2[i].scale, 2.0f) << i;
	}
}

// ---------------------------------------------------------------------------------------------
// Options

TEST(PluginOptions, CompositeShowsOnlyThatOneOrThatShape) {
	const Scene ok = readScene(projectFiles().binary, "composite=OK");

	ASSERT_EQ(ok.drawables.size(), 1u);
	EXPECT_EQ(ok.drawables[0]->getName(), "OK");
	EXPECT_EQ(ok.drawables[0]->getComposite(), *ok.drawables[0]->getAtlas()->getComposite("OK"));

	// A shape key: one white layer at the origin; U+XXXX and the character are the same key.
	for(const char* key : {"composite=g", "composite=U+0067"}) {
		const Scene g = readScene(projectFiles().binary, key);

		ASSERT_EQ(g.drawables.size(), 1u) << key;
		ASSERT_EQ(g.drawables[0]->getNumLayers(), 1u) << key;

		const slughorn::Layer& l = g.drawables[0]->getComposite().layers[0];

		EXPECT_EQ(l.key, slughorn::Key('g'));
		EXPECT_EQ(l.transform, slughorn::Transform{});
		EXPECT_EQ(l.color, (slughorn::Color{1, 1, 1, 1}));
	}

	const Scene big = readScene(projectFiles().binary, "composite=big-g size=3");

	ASSERT_EQ(big.drawables.size(), 1u);
	EXPECT_EQ(big.drawables[0]->getComposite().layers[0].scale, 6.0f);

	expectPixelsMatchCpu(ok, frameAround(ok.drawables[0]->getBoundingBox(), 40));
}

// text=: glyphs along a baseline by their advances, '\n' (as typed: backslash n) 1.2 em down,
// spaces advance without a quad, characters the atlas lacks skipped.
TEST(PluginOptions, TextLaysOutGlyphsByTheirAdvances) {
	const Scene scene = readScene(UPSTREAM_BINARY, "text=\"AV A\\nlo\" size=2");

	ASSERT_EQ(scene.drawables.size(), 1u);
	EXPECT_EQ(scene.drawables[0]->getName(), "text");

	const osgSlug::Atlas& atlas = *scene.drawables[0]->getAtlas();
	const std::vector<slughorn::Layer>& layers = scene.drawables[0]->getComposite().layers;
	const auto advance = [&](char c) { return 2.0 * atlas.getShape(slughorn::Key(uint32_t(c)))->advance; };

	ASSERT_EQ(layers.size(), 5u);

	const std::vector<std::tuple<char, double, double>> expected = {
		{'A', 0.0, 0.0},
		{'V', advance('A'), 0.0},
		{'A', advance('A') + advance('V') + advance(' '), 0.0},
		{'l', 0.0, -2.4},
		{'o', advance('l'), -2.4}};

	for(std::size_t i = 0; i < expected.size(); i++) {
		const auto& [c, x, y] = expected[i];

		EXPECT_EQ(layers[i].key, slughorn::Key(uint32_t(c))) << i;
		EXPECT_FLOAT_EQ(layers[i].transform.x, float(x)) << i;
		EXPECT_FLOAT_EQ(layers[i].transform.y, float(y)) << i;
		EXPECT_EQ(layers[i].scale, 2.0f) << i;
	}

	const Scene missing = readScene(UPSTREAM_BINARY, "text=A\xE2\x82\xAC"); // 'A' and the euro sign, which ASCII lacks

	ASSERT_EQ(missing.drawables.size(), 1u);
	EXPECT_EQ(missing.drawables[0]->getNumLayers(), 1u);

	expectPixelsMatchCpu(scene, frameAround(scene.drawables[0]->getBoundingBox(), 20));
}

TEST(PluginOptions, PathGl3MakesGl3Drawables) {
	const Scene scene = readScene(projectFiles().json, "path=gl3");

	ASSERT_EQ(scene.drawables.size(), 2u);

	for(const osgSlug::ShapeDrawable* d : scene.drawables) EXPECT_NE(dynamic_cast<const osgSlug::GL3ShapeDrawable*>(d), nullptr);

	osg::BoundingBox all;

	for(const osgSlug::ShapeDrawable* d : scene.drawables) all.expandBy(d->getBoundingBox());

	expectPixelsMatchCpu(scene, frameAround(all, 24));
}

// path=auto (the default) and path=ssbo both draw through SSBO where a context has GL 4.3 and
// through GL3 elsewhere (PluginPathFallback); ssbo makes the class named for that path.
TEST(PluginOptions, PathAutoAndSsboPreferSsbo) {
	for(const char* options : {"", "path=auto"}) {
		const Scene scene = readScene(projectFiles().json, options);

		ASSERT_EQ(scene.drawables.size(), 2u) << options;

		for(const osgSlug::ShapeDrawable* d : scene.drawables) {
			EXPECT_STREQ(d->className(), "ShapeDrawable") << options;
			EXPECT_EQ(d->getDrawPath(), osgSlug::ShapeDrawable::SSBO) << options;
		}
	}

	const Scene ssbo = readScene(projectFiles().json, "path=ssbo");

	ASSERT_EQ(ssbo.drawables.size(), 2u);

	for(const osgSlug::ShapeDrawable* d : ssbo.drawables) EXPECT_NE(dynamic_cast<const osgSlug::SSBOShapeDrawable*>(d), nullptr);
}

// Installs a NoticeLog for as long as it lives.
class CapturedNotices {
public:
	CapturedNotices(): _previous(osg::getNotifyHandler()), _level(osg::getNotifyLevel()) {
		osg::setNotifyHandler(_log.get());
		osg::setNotifyLevel(osg::NOTICE);
	}

	~CapturedNotices() {
		osg::setNotifyHandler(_previous.get());
		osg::setNotifyLevel(_level);
	}

	std::string text() { return _log->text(); }

private:
	osg::ref_ptr<NoticeLog> _log = new NoticeLog;
	osg::ref_ptr<osg::NotifyHandler> _previous;
	osg::NotifySeverity _level;
};

std::size_t occurrences(const std::string& text, const std::string& part) {
	std::size_t count = 0;

	for(std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) count++;

	return count;
}

// Values keep their spaces in single quotes, double quotes or as %20 (osgDB splits at spaces);
// \' and %25 are a single quote and a percent sign.
TEST(PluginOptions, QuotesAndPercentEscapesKeepSpaces) {
	const Scene plain = readScene(UPSTREAM_BINARY, "text=\"A V\"");

	ASSERT_EQ(plain.drawables.size(), 1u);
	ASSERT_EQ(plain.drawables[0]->getNumLayers(), 2u);

	const osgSlug::Atlas& atlas = *plain.drawables[0]->getAtlas();
	const auto advance = [&](char c) { return atlas.getShape(slughorn::Key(uint32_t(c)))->advance; };

	EXPECT_FLOAT_EQ(plain.drawables[0]->getComposite().layers[1].transform.x, advance('A') + advance(' '));

	for(const char* options : {"text='A V'", "text=A%20V", "size=1 'text=A V' grid=2", "text=\"A\"' 'V"}) {
		const Scene scene = readScene(UPSTREAM_BINARY, options);

		ASSERT_EQ(scene.drawables.size(), 1u) << options;
		EXPECT_EQ(scene.drawables[0]->getComposite(), plain.drawables[0]->getComposite()) << options;
	}

	const std::vector<std::pair<std::string, std::vector<char>>> literal = {
		{"text=\"don't\"", {'d', 'o', 'n', '\'', 't'}},
		{"text=don\\'t", {'d', 'o', 'n', '\'', 't'}},
		{"text='say \"hi\"'", {'s', 'a', 'y', '"', 'h', 'i', '"'}},
		{"text=100%25", {'1', '0', '0', '%'}},
		{"text=%2520", {'%', '2', '0'}},
	};

	for(const auto& [options, keys] : literal) {
		const Scene scene = readScene(UPSTREAM_BINARY, options);

		ASSERT_EQ(scene.drawables.size(), 1u) << options;

		const std::vector<slughorn::Layer>& layers = scene.drawables[0]->getComposite().layers;

		ASSERT_EQ(layers.size(), keys.size()) << options;

		for(std::size_t i = 0; i < keys.size(); i++) EXPECT_EQ(layers[i].key, slughorn::Key(uint32_t(keys[i]))) << options << " " << i;
	}
}

// Words that are none of this plugin's options are named in one warning per read, which says
// how to keep a value's spaces; a read without such words warns about nothing.
TEST(PluginOptions, UnknownWordsAreWarnedAboutByName) {
	CapturedNotices notices;
	const Scene split = readScene(UPSTREAM_BINARY, "text=Hello, world noTriStripPolygons other=3");

	ASSERT_EQ(split.drawables.size(), 1u);
	EXPECT_EQ(split.drawables[0]->getNumLayers(), 6u); // "Hello,"

	const std::string text = notices.text();

	EXPECT_EQ(occurrences(text, "osgdb_slug: '"), 1u) << text;
	EXPECT_NE(text.find("dejavu-ascii.slugb': ignoring 'world' 'noTriStripPolygons' 'other=3': not an option of this plugin"), std::string::npos) << text;
	EXPECT_NE(text.find("text='a b' or text=\"a b\", or %20: text=a%20b"), std::string::npos) << text;

	readScene(UPSTREAM_BINARY, "text='Hello, world' size=2");
	EXPECT_EQ(notices.text(), text);

	// Writing to a stream warns the same way.
	std::ostringstream out;
	osg::ref_ptr<osgDB::Options> stray = new osgDB::Options("format=slug compressed");

	ASSERT_TRUE(plugin()->writeNode(*split.root, out, stray.get()).success());
	EXPECT_NE(notices.text().find("osgdb_slug: '<stream>': ignoring 'compressed'"), std::string::npos) << notices.text();
}

// color= multiplies every layer's color: the white glyphs take it, composites are tinted. The
// pixels: each channel is the color times the CPU renderer's coverage (premultiplied output).
TEST(PluginOptions, ColorMultipliesEveryLayersColor) {
	const Scene orange = readScene(UPSTREAM_BINARY, "text=Slug color=#ff8000");

	ASSERT_EQ(orange.drawables.size(), 1u);

	for(const slughorn::Layer& l : orange.drawables[0]->getComposite().layers) EXPECT_EQ(l.color, (slughorn::Color{1, 128.0f / 255.0f, 0, 1}));

	const Scene half = readScene(projectFiles().binary, "composite=OK color=0.5,1,1,0.5");

	ASSERT_EQ(half.drawables.size(), 1u);

	const std::vector<slughorn::Layer>& tinted = half.drawables[0]->getComposite().layers;

	ASSERT_EQ(tinted.size(), 2u);
	EXPECT_EQ(tinted[0].color, (slughorn::Color{0.5f, 0, 0, 0.5f}));
	EXPECT_EQ(tinted[1].color, (slughorn::Color{0, 0, 1, 0.25f}));

	EXPECT_EQ(readScene(UPSTREAM_BINARY, "text=A color=#00ff0080").drawables[0]->getComposite().layers[0].color, (slughorn::Color{0, 1, 0, 128.0f / 255.0f}));

	const slughorn::GridFrame frame = frameAround(orange.drawables[0]->getBoundingBox(), 24);
	View camera = View::ortho(frame);
	const slughorn::render::Grid coverage = expectedAlpha(orange.drawables, camera);

	camera.view = osg::Matrixd::inverse(UPRIGHT);

	osg::ref_ptr<osg::Image> image = render(orange.root.get(), camera);
	const float gains[4] = {1.0f, 128.0f / 255.0f, 0.0f, 1.0f};

	for(int c = 0; c < 4; c++) {
		const Difference d = compare(*image, coverage, c, gains[c]);

		EXPECT_GT(d.litPixels, 200) << c;
		EXPECT_LE(d.max, 2) << "channel " << c << ": " << d.summary();
	}
}

// background= puts a ClearNode over the scene: its clear color is the background behind the
// glyphs, and a scene without one leaves the viewer's clear color alone.
TEST(PluginOptions, BackgroundClearsTheViewBehindTheScene) {
	const Scene scene = readScene(UPSTREAM_BINARY, "text=Slug color=1,1,0 background=#204060");

	ASSERT_NE(scene.background, nullptr);
	ASSERT_NE(scene.upright, nullptr);
	ASSERT_EQ(scene.drawables.size(), 1u);

	const osg::Vec4 background(32.0f / 255.0f, 64.0f / 255.0f, 96.0f / 255.0f, 1.0f);

	EXPECT_EQ(scene.background->getClearColor(), background);
	EXPECT_TRUE(scene.background->getRequiresClear());
	EXPECT_EQ(readScene(UPSTREAM_BINARY, "background=0,0.5,1").background->getClearColor(), osg::Vec4(0, 0.5f, 1, 1));
	EXPECT_EQ(readScene(UPSTREAM_BINARY).background, nullptr);

	const slughorn::GridFrame frame = frameAround(scene.drawables[0]->getBoundingBox(), 24);
	View camera = View::ortho(frame);
	const slughorn::render::Grid coverage = expectedAlpha(scene.drawables, camera);

	camera.view = osg::Matrixd::inverse(UPRIGHT);

	osg::ref_ptr<osg::Image> image = render(scene.root.get(), camera);
	const osg::Vec4 yellow(1, 1, 0, 1);
	int worst = 0, backgroundPixels = 0, glyphPixels = 0;

	// Premultiplied over the clear color: background * (1 - coverage) + color * coverage.
	for(uint32_t row = 0; row < coverage.height; row++) {
		for(uint32_t col = 0; col < coverage.width; col++) {
			const float a = coverage.at(row, col);

			backgroundPixels += a == 0.0f;
			glyphPixels += a >= 0.99f;

			for(unsigned c = 0; c < 4; c++) {
				const float want = background[c] * (1.0f - a) + yellow[c] * a;

				worst = std::max(worst, int(std::abs(std::lround(want * 255.0f) - long(image->data(col, unsigned(image->t() - 1 - int(row)))[c]))));
			}
		}
	}

	std::printf("    %d background pixels, %d glyph pixels, max |difference| %d/255\n", backgroundPixels, glyphPixels, worst);

	EXPECT_GT(backgroundPixels, 1000);
	EXPECT_GT(glyphPixels, 100);
	EXPECT_LE(worst, 3);

	// The same renderer without a ClearNode in the scene clears to its camera's transparent black.
	const Scene plain = readScene(UPSTREAM_BINARY, "text=Slug");
	osg::ref_ptr<osg::Image> after = render(plain.root.get(), camera);

	EXPECT_EQ(channel(*after, 0, 0, 3), 0.0f);
	EXPECT_EQ(channel(*after, 0, 0, 2), 0.0f);
}

// textmode=on, quality=exact and debug=N switch the scene's StateSet as osgSlug::setTextMode,
// setQualityMode and setDebugMode do; the pictures change accordingly.
TEST(PluginOptions, TextModeAndDebugModeSwitchTheSceneState) {
	const Scene normal = readScene(UPSTREAM_BINARY, "text=Slug");
	const Scene text = readScene(UPSTREAM_BINARY, "text=Slug textmode=on");
	const Scene quads = readScene(UPSTREAM_BINARY, "text=Slug debug=6");

	ASSERT_EQ(text.drawables.size(), 1u);
	ASSERT_EQ(quads.drawables.size(), 1u);

	const osg::StateSet* textState = text.geode->getStateSet();
	const osg::StateSet* quadState = quads.geode->getStateSet();
	int mode = 0;

	EXPECT_NE(textState->getDefinePair("OSGSLUG_TEXT"), nullptr);
	EXPECT_EQ(readScene(UPSTREAM_BINARY, "textmode=off").geode->getStateSet()->getDefinePair("OSGSLUG_TEXT"), nullptr);
	EXPECT_EQ(normal.geode->getStateSet()->getDefinePair("OSGSLUG_TEXT"), nullptr);
	EXPECT_NE(quadState->getDefinePair("OSGSLUG_DEBUG"), nullptr);
	ASSERT_NE(quadState->getUniform("osgSlug_debugMode"), nullptr);
	EXPECT_TRUE(quadState->getUniform("osgSlug_debugMode")->get(mode));
	EXPECT_EQ(mode, 6);
	EXPECT_EQ(readScene(UPSTREAM_BINARY, "debug=0").geode->getStateSet()->getDefinePair("OSGSLUG_DEBUG"), nullptr);
	EXPECT_EQ(osgSlug::getQualityMode(readScene(UPSTREAM_BINARY, "quality=exact").geode->getStateSet()), osgSlug::QualityMode::Exact);
	EXPECT_EQ(osgSlug::getQualityMode(readScene(UPSTREAM_BINARY, "quality=rays").geode->getStateSet()), osgSlug::QualityMode::Rays);

	const slughorn::GridFrame frame = frameAround(normal.drawables[0]->getBoundingBox(), 24);
	View camera = View::ortho(frame);
	const slughorn::render::Grid coverage = expectedAlpha(normal.drawables, camera);

	camera.view = osg::Matrixd::inverse(UPRIGHT);

	osg::ref_ptr<osg::Image> plainImage = render(normal.root.get(), camera);
	osg::ref_ptr<osg::Image> textImage = render(text.root.get(), camera);
	osg::ref_ptr<osg::Image> quadImage = render(quads.root.get(), camera);

	// Text mode: 2 x 2 samples per pixel, close to the CPU renderer's coverage but not its pixels.
	const Difference textDifference = compare(*textImage, coverage);
	const Difference plainDifference = compare(*plainImage, coverage);

	std::printf("    text mode: %s\n", textDifference.summary().c_str());
	EXPECT_LE(plainDifference.max, 2);
	EXPECT_GT(textDifference.max, plainDifference.max);
	EXPECT_LT(textDifference.mean, 2.0);

	// Debug mode 6: every quad pixel the glyphs leave empty shows half white.
	int halfWhite = 0;

	for(uint32_t row = 0; row < coverage.height; row++) {
		for(uint32_t col = 0; col < coverage.width; col++) {
			if(coverage.at(row, col) == 0.0f && std::abs(channel(*quadImage, int(row), int(col), 3) - 0.5f) < 0.01f) halfWhite++;
		}
	}

	std::printf("    debug=6: %d empty pixels inside quads\n", halfWhite);
	EXPECT_GT(halfWhite, 200);
}

// upright=off leaves the atlas plane in x-y: the Geode is the scene.
TEST(PluginOptions, UprightOffKeepsTheAtlasPlane) {
	const Scene flat = readScene(UPSTREAM_BINARY, "text=Slug upright=off");
	const Scene standing = readScene(UPSTREAM_BINARY, "text=Slug upright=on");

	ASSERT_NE(flat.geode, nullptr);
	EXPECT_EQ(flat.root.get(), flat.geode);
	EXPECT_EQ(flat.upright, nullptr);
	ASSERT_NE(standing.upright, nullptr);
	EXPECT_TRUE(standing.upright->getMatrix() == UPRIGHT);

	const osg::BoundingSphere bound = flat.root->getBound();
	const osg::BoundingBox box = flat.drawables[0]->getBoundingBox();

	EXPECT_NEAR(bound.center().y(), box.center().y(), 1e-5);
	EXPECT_NEAR(bound.center().z(), 0.0, 1e-5);
	EXPECT_NEAR(standing.root->getBound().center().z(), box.center().y(), 1e-5);

	// With background=: the ClearNode over the Geode.
	const Scene both = readScene(UPSTREAM_BINARY, "upright=off background=0,0,0");

	ASSERT_NE(both.background, nullptr);
	EXPECT_EQ(both.background->getChild(0), both.geode);
}

// Words of other plugins are left alone; a bad value of this plugin's options is an error naming
// the option.
TEST(PluginOptions, BadValuesAreErrorsNamingTheOption) {
	EXPECT_NE(readScene(UPSTREAM_BINARY, "noTriStripPolygons other=3 size=1").root, nullptr);

	const std::vector<std::pair<std::string, std::string>> cases = {
		{"size=0", "option size=0: wants a positive number"},
		{"size=abc", "option size=abc: wants a positive number"},
		{"size=inf", "option size=inf: wants a positive number"},
		{"grid=0", "option grid=0: wants a whole number of columns"},
		{"grid=2.5", "option grid=2.5: wants a whole number of columns"},
		{"path=gl2", "option path=gl2: wants auto (SSBO where a context has GL 4.3, else GL3), ssbo or gl3 (GL 3.3)"},
		{"color=red", "option color=red: wants #rrggbb, #rrggbbaa (hex) or r,g,b or r,g,b,a (each 0 to 1)"},
		{"color=#12345", "option color=#12345: wants #rrggbb"},
		{"color=#12345g", "option color=#12345g: wants #rrggbb"},
		{"color=1,1", "option color=1,1: wants #rrggbb"},
		{"color=1,1,1,1,1", "option color=1,1,1,1,1: wants #rrggbb"},
		{"color=2,0,0", "option color=2,0,0: wants #rrggbb"},
		{"color=1,,0", "option color=1,,0: wants #rrggbb"},
		{"background=nan,0,0", "option background=nan,0,0: wants #rrggbb"},
		{"textmode=yes", "option textmode=yes: wants on or off"},
		{"quality=best", "option quality=best: wants rays (two rays per pixel, the default) or exact (the area inside each pixel)"},
		{"upright=1", "option upright=1: wants on or off"},
		{"debug=7", "option debug=7: wants a debug mode 0 to 6 (0 none, 1 checkerboard bands"},
		{"debug=-1", "option debug=-1: wants a debug mode 0 to 6"},
		{"debug=two", "option debug=two: wants a debug mode 0 to 6"},
		{"text='open", "a single quote is not closed (\\' is a literal one)"},
		{"format=svg", "option format=svg: wants slug (JSON) or slugb (binary)"},
		{"composite=U+D800", "option composite=U+D800: "},
		{"text=", "option text=: the text is empty"},
		{"text=\xFF", "option text=\xFF: "},
		{"text=\"open", "a double quote is not closed"},
		{"composite=OK text=x", "options composite= and text= exclude each other"},
		{"composite=ring", "'ring'"},
		{"text=\xE2\x82\xAC", "text=: no character of the text has a glyph with curves in the atlas"},
	};

	for(const auto& [options, message] : cases) {
		const osgDB::ReaderWriter::ReadResult result = readResult(UPSTREAM_BINARY, options);

		EXPECT_EQ(result.status(), ReadStatus::ERROR_IN_READING_FILE) << options;
		EXPECT_NE(result.message().find(message), std::string::npos) << options << ": " << result.message();
		EXPECT_NE(result.message().find("dejavu-ascii.slugb"), std::string::npos) << options << ": " << result.message();
	}
}

// ---------------------------------------------------------------------------------------------
// path=auto on a context without storage buffers (ctest -R osgSlug_gl33_fallback)

// The default path and path=ssbo draw through GL3 there, the same pixels as the CPU renderer
// (an SSBO draw would leave the view empty).
TEST(PluginPathFallback, AutoAndSsboDrawThroughGl3WithoutStorageBuffers) {
	if(!std::getenv("MESA_GL_VERSION_OVERRIDE")) GTEST_SKIP() << "needs a GL 3.3 context: ctest -R osgSlug_gl33_fallback";

	for(const char* options : {"text=Slug", "text=Slug path=auto", "text=Slug path=ssbo"}) {
		const Scene scene = readScene(UPSTREAM_BINARY, options);

		ASSERT_EQ(scene.drawables.size(), 1u) << options;

		const slughorn::GridFrame frame = frameAround(scene.drawables[0]->getBoundingBox(), 24);
		View camera = View::ortho(frame);
		const slughorn::render::Grid coverage = expectedAlpha(scene.drawables, camera);
		TestRenderer gl33(camera.width, camera.height, 3.3);

		ASSERT_LT(gl33.context()->glVersion(), 4.3) << "MESA_GL_VERSION_OVERRIDE did not give a GL 3.3 context";

		camera.view = osg::Matrixd::inverse(UPRIGHT);
		gl33.camera()->setViewMatrix(camera.view);
		gl33.camera()->setProjectionMatrix(camera.projection);
		gl33.setSceneData(scene.root.get());

		osg::ref_ptr<osg::Image> image = gl33.render();
		const Difference d = compare(*image, coverage);

		gl33.setSceneData(nullptr);
		std::printf("    %s on GL %.1f: %s\n", options, gl33.context()->glVersion(), d.summary().c_str());
		EXPECT_GT(d.litPixels, 200) << options;
		EXPECT_LE(d.max, 2) << options << ": " << d.summary();
	}
}

// ---------------------------------------------------------------------------------------------
// Bad files

TEST(PluginErrors, BadFilesGiveTheRightReadResult) {
	EXPECT_EQ(readResult(tempPath("missing.slugb")).status(), ReadStatus::FILE_NOT_FOUND);
	EXPECT_EQ(plugin()->readNode(UPSTREAM_BINARY + ".osgt", nullptr).status(), ReadStatus::FILE_NOT_HANDLED);

	const std::string upstream = fileBytes(UPSTREAM_BINARY);
	const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
		{"empty.slugb", "", "is empty"},
		{"text.slug", "not an atlas", "starts with neither '{' (.slug) nor 'S' (.slugb)"},
		{"truncated.slugb", upstream.substr(0, upstream.size() / 3), ""},
		{"header.slugb", upstream.substr(0, 20), ""},
		{"json.slug", "{\"asset\": {\"version\": \"9\"}}", "bufferViews: is missing"},
	};

	for(const auto& [name, bytes, message] : cases) {
		const std::string path = tempPath(name);

		writeBytes(path, bytes);

		const osgDB::ReaderWriter::ReadResult result = readResult(path);

		EXPECT_EQ(result.status(), ReadStatus::ERROR_IN_READING_FILE) << name;
		EXPECT_NE(result.message().find(path), std::string::npos) << name << ": " << result.message();
		EXPECT_NE(result.message().find(message), std::string::npos) << name << ": " << result.message();
		EXPECT_EQ(osgDB::readRefNodeFile(path), nullptr) << name;
	}
}

TEST(PluginStreams, ReadsFromAStream) {
	std::ifstream in(UPSTREAM_BINARY, std::ios::binary);
	osgDB::ReaderWriter::ReadResult good = plugin()->readNode(in, nullptr);

	ASSERT_TRUE(good.validNode()) << good.message();

	std::istringstream garbage("SLUG but not really");
	const osgDB::ReaderWriter::ReadResult bad = plugin()->readNode(garbage, nullptr);

	EXPECT_EQ(bad.status(), ReadStatus::ERROR_IN_READING_FILE);
	EXPECT_NE(bad.message().find("<stream>"), std::string::npos) << bad.message();
	std::istringstream json(fileBytes(UPSTREAM_JSON));

	EXPECT_TRUE(plugin()->readObject(json, nullptr).validObject());
}

// ---------------------------------------------------------------------------------------------
// Writing

// The bytes this library writes for the atlas in `file`.
std::string canonicalBinary(const std::string& file) {
	std::ostringstream out;

	slughorn::serial::writeBinary(slughorn::serial::read(file), out);

	return out.str();
}

TEST(PluginWrite, WritesTheSceneAtlasInEitherFormat) {
	for(const std::string& source : {projectFiles().binary, UPSTREAM_JSON}) {
		const Scene scene = readScene(source, "text=Hi");

		ASSERT_NE(scene.root, nullptr);

		const std::string json = tempPath("written.slug");
		const std::string binary = tempPath("written.slugb");

		ASSERT_TRUE(osgDB::writeNodeFile(*scene.root, json));
		ASSERT_TRUE(osgDB::writeNodeFile(*scene.root, binary));

		EXPECT_EQ(fileBytes(json).front(), '{');
		EXPECT_EQ(fileBytes(binary), canonicalBinary(source)) << source;
		EXPECT_EQ(canonicalBinary(json), canonicalBinary(source)) << source;
	}

	// To a stream: binary unless format=slug.
	const Scene scene = readScene(projectFiles().json);
	std::ostringstream binary;
	std::ostringstream json;

	ASSERT_TRUE(plugin()->writeNode(*scene.root, binary, nullptr).success());
	osg::ref_ptr<osgDB::Options> asJson = new osgDB::Options("format=slug");

	ASSERT_TRUE(plugin()->writeNode(*scene.root, json, asJson.get()).success());
	EXPECT_EQ(binary.str(), canonicalBinary(projectFiles().json));
	EXPECT_EQ(json.str().front(), '{');
}

TEST(PluginWrite, ScenesWithoutOneAtlasAreErrors) {
	osg::ref_ptr<osg::Group> empty = new osg::Group;
	const osgDB::ReaderWriter::WriteResult none = plugin()->writeNode(*empty, tempPath("none.slugb"), nullptr);

	EXPECT_EQ(none.status(), osgDB::ReaderWriter::WriteResult::ERROR_IN_WRITING_FILE);
	EXPECT_NE(none.message().find("no osgSlug atlas"), std::string::npos) << none.message();
	EXPECT_FALSE(std::filesystem::exists(tempPath("none.slugb")));

	osg::ref_ptr<osg::Group> two = new osg::Group;

	two->addChild(readScene(UPSTREAM_BINARY).root);
	two->addChild(readScene(UPSTREAM_BINARY).root);

	const osgDB::ReaderWriter::WriteResult many = plugin()->writeNode(*two, tempPath("two.slugb"), nullptr);

	EXPECT_NE(many.message().find("2 osgSlug atlases"), std::string::npos) << many.message();

	const osgDB::ReaderWriter::WriteResult nowhere = plugin()->writeNode(*readScene(UPSTREAM_BINARY).root, "/nonexistent-dir/x.slugb", nullptr);

	EXPECT_EQ(nowhere.status(), osgDB::ReaderWriter::WriteResult::ERROR_IN_WRITING_FILE);
	EXPECT_NE(nowhere.message().find("/nonexistent-dir/x.slugb"), std::string::npos) << nowhere.message();
	EXPECT_EQ(plugin()->writeNode(*empty, tempPath("x.osgt"), nullptr).status(), osgDB::ReaderWriter::WriteResult::FILE_NOT_HANDLED);
}

// ---------------------------------------------------------------------------------------------
// The real programs: osgconv and osgviewer load the plugin through OSG_LIBRARY_PATH

struct RunResult {
	int status = -1;
	std::string output;
};

RunResult runCommand(const std::string& command) {
	const std::string log = tempPath("command.log");
	const int raw = std::system((command + " >'" + log + "' 2>&1").c_str());

	return {raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, fileBytes(log)};
}

std::string quoted(const std::string& text) {
	return "'" + text + "'";
}

std::string withPlugins(const std::string& libraryPath, const std::string& command) {
	return std::string("env ") + OSGDB_SLUG_PROGRAM_ENV + " OSG_LIBRARY_PATH=" + quoted(libraryPath) + " " + command;
}

// osgconv reads through readObject; .osgt keeps the scene graph, .slug goes back through writeNode.
TEST(Osgconv, ConvertsASlugbToOsgtAndToSlug) {
	const std::string osgt = tempPath("converted.osgt");
	const std::string slug = tempPath("converted.slug");

	std::filesystem::remove(osgt);
	std::filesystem::remove(slug);

	const RunResult toOsgt = runCommand(withPlugins(OSGDB_SLUG_LIBRARY_PATH, quoted(OSGCONV_PROGRAM) + " " + quoted(UPSTREAM_BINARY) + " " + quoted(osgt)));

	ASSERT_EQ(toOsgt.status, 0) << toOsgt.output;

	const std::string text = fileBytes(osgt);

	EXPECT_NE(text.find("osg::MatrixTransform"), std::string::npos);
	EXPECT_NE(text.find("osg::Geode"), std::string::npos);
	// The drawables and their atlas too (osgdb_serializers_osgslug), with nothing osgDB cannot write.
	EXPECT_NE(text.find("osgSlug::ShapeDrawable"), std::string::npos);
	EXPECT_NE(text.find("osgSlug::Atlas"), std::string::npos);
	EXPECT_EQ(toOsgt.output.find("Unsupported wrapper"), std::string::npos) << toOsgt.output;

	// The .osgt scene holds the atlas: converted on to .slug it is the atlas the .slugb gives directly.
	const std::string direct = tempPath("direct.slug");
	const std::string viaOsgt = tempPath("via-osgt.slug");
	const RunResult toDirect = runCommand(withPlugins(OSGDB_SLUG_LIBRARY_PATH, quoted(OSGCONV_PROGRAM) + " " + quoted(UPSTREAM_BINARY) + " " + quoted(direct)));
	const RunResult fromOsgt = runCommand(withPlugins(OSGDB_SLUG_LIBRARY_PATH, quoted(OSGCONV_PROGRAM) + " " + quoted(osgt) + " " + quoted(viaOsgt)));

	ASSERT_EQ(toDirect.status, 0) << toDirect.output;
	ASSERT_EQ(fromOsgt.status, 0) << fromOsgt.output;
	EXPECT_EQ(fromOsgt.output.find("Unsupported wrapper"), std::string::npos) << fromOsgt.output;
	EXPECT_EQ(canonicalBinary(viaOsgt), canonicalBinary(direct));

	const RunResult toSlug = runCommand(withPlugins(OSGDB_SLUG_LIBRARY_PATH, quoted(OSGCONV_PROGRAM) + " " + quoted(projectFiles().binary) + " " + quoted(slug)));

	ASSERT_EQ(toSlug.status, 0) << toSlug.output;
	EXPECT_EQ(canonicalBinary(slug), canonicalBinary(projectFiles().binary));

	const std::string bad = tempPath("bad.slugb");

	writeBytes(bad, "neither JSON nor binary");

	const RunResult failed = runCommand(withPlugins(OSGDB_SLUG_LIBRARY_PATH, quoted(OSGCONV_PROGRAM) + " " + quoted(bad) + " " + quoted(osgt)));

	EXPECT_NE(failed.status, 0);
	EXPECT_NE(failed.output.find("starts with neither"), std::string::npos) << failed.output;
}

// osgconv --formats shows every option with its description, as osgDB lists plugins.
TEST(Osgconv, FormatsListsEveryOption) {
	const RunResult formats = runCommand(withPlugins(OSGDB_SLUG_LIBRARY_PATH, quoted(OSGCONV_PROGRAM) + " --formats"));

	ASSERT_EQ(formats.status, 0) << formats.output;

	// Under whichever of its two names osgDB loaded it first (the other lists nothing).
	const std::size_t start = formats.output.find("ReaderWriter : slughorn atlas reader/writer (osgSlug)");

	ASSERT_NE(start, std::string::npos) << formats.output;

	const std::string ours = formats.output.substr(start, formats.output.find("\n    }", start) - start);

	ASSERT_NE(plugin(), nullptr);

	for(const auto& [option, description] : plugin()->supportedOptions()) {
		EXPECT_NE(ours.find(option), std::string::npos) << option << "\n" << ours;
		EXPECT_NE(ours.find(description), std::string::npos) << description << "\n" << ours;
	}
}

// `cmake --install` puts osgdb_slug.so and its second name under <prefix>/<libdir>/osgPlugins-*,
// where osgDB finds them with OSG_LIBRARY_PATH=<prefix>/<libdir> (and the plugin finds libosgSlug).
TEST(PluginInstall, OsgDBFindsTheInstalledPluginByBothNames) {
	const std::string prefix = tempPath("prefix");

	std::filesystem::remove_all(prefix);

	const RunResult install = runCommand(quoted(CMAKE_COMMAND_PATH) + " --install " + quoted(SLUGHORN_BUILD_DIR) + " --prefix " + quoted(prefix));

	ASSERT_EQ(install.status, 0) << install.output;

	const std::string libraryPath = prefix + "/" SLUGHORN_INSTALL_LIBDIR;
	const std::filesystem::path dir = libraryPath + "/osgPlugins-" + osgGetVersion();

	EXPECT_TRUE(std::filesystem::is_regular_file(dir / "osgdb_slug.so"));
	EXPECT_TRUE(std::filesystem::is_symlink(dir / "osgdb_slugb.so"));

	for(const std::string& source : {UPSTREAM_BINARY, UPSTREAM_JSON}) {
		const std::string out = tempPath("installed.slugb");

		std::filesystem::remove(out);

		const RunResult convert = runCommand(withPlugins(libraryPath, quoted(OSGCONV_PROGRAM) + " " + quoted(source) + " " + quoted(out)));

		ASSERT_EQ(convert.status, 0) << source << ": " << convert.output;
		EXPECT_EQ(fileBytes(out), canonicalBinary(source));
	}
}

// Xvfb's screen as its -fbdir file holds it (XWD): 24-bit TrueColor, 32 bits per pixel.
struct Screen {
	int width = 0;
	int height = 0;
	std::vector<uint8_t> rgb; // rows top to bottom

	float channel(int row, int col, int c) const { return float(rgb[(std::size_t(row) * std::size_t(width) + std::size_t(col)) * 3 + std::size_t(c)]) / 255.0f; }
};

// An empty screen and a reason when the file is not such an XWD image.
Screen readXwd(const std::string& path, std::string& why) {
	const std::string bytes = fileBytes(path);
	const auto field = [&](std::size_t i) {
		const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + i * 4;

		return uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | uint32_t(b[3]);
	};

	if(bytes.size() < 100) return why = "shorter than an XWD header", Screen{};

	const uint32_t headerSize = field(0), width = field(4), height = field(5), byteOrder = field(7), bitsPerPixel = field(11), bytesPerLine = field(12), colors = field(19);
	const uint32_t masks[3] = {field(14), field(15), field(16)};
	const std::size_t pixels = std::size_t(headerSize) + std::size_t(colors) * 12;

	if(field(1) != 7 || bitsPerPixel != 32 || byteOrder != 0 || bytes.size() < pixels + std::size_t(bytesPerLine) * height)
		return why = "not a 32-bit LSB-first XWD image", Screen{};

	Screen screen{int(width), int(height), std::vector<uint8_t>(std::size_t(width) * height * 3)};

	for(uint32_t row = 0; row < height; row++) {
		for(uint32_t col = 0; col < width; col++) {
			const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + pixels + std::size_t(row) * bytesPerLine + std::size_t(col) * 4;
			const uint32_t value = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;

			for(int c = 0; c < 3; c++) screen.rgb[(std::size_t(row) * width + col) * 3 + std::size_t(c)] = uint8_t((value & masks[c]) >> std::countr_zero(masks[c]));
		}
	}

	return screen;
}

void writeScreenPNG(const Screen& screen, const std::string& path) {
	osg::ref_ptr<osg::Image> image = new osg::Image;

	image->allocateImage(screen.width, screen.height, 1, GL_RGB, GL_UNSIGNED_BYTE);

	// osg::Image rows run bottom to top.
	for(int row = 0; row < screen.height; row++) std::copy_n(&screen.rgb[std::size_t(row) * std::size_t(screen.width) * 3], screen.width * 3, image->data(unsigned(0), unsigned(screen.height - 1 - row)));

	osgSlug::writePNG(*image, path);
}

// The real osgviewer on a .slugb under Xvfb, the camera on a path file straight in front of the
// glyph grid: it exits 0, and its window shows the glyphs where the CPU renderer puts them.
TEST(Osgviewer, ShowsTheGlyphsOfASlugbWhereTheCpuRendererDoes) {
	const Scene scene = readScene(UPSTREAM_BINARY);

	ASSERT_EQ(scene.drawables.size(), 1u);

	const int width = 320;
	const int height = 240;
	const osg::BoundingBox box = scene.drawables[0]->getBoundingBox();
	// osgViewer's default projection: a 0.26 m high screen seen from 0.5 m, at the window's aspect.
	const double fovy = osg::RadiansToDegrees(2.0 * std::atan2(0.26 / 2.0, 0.5));
	const double aspect = double(width) / height;
	const double halfHeight = 0.55 * std::max(double(box.yMax() - box.yMin()), (box.xMax() - box.xMin()) / aspect);
	const double distance = halfHeight / std::tan(osg::DegreesToRadians(fovy / 2.0));
	// The camera's view direction (-z) along +y and its up (+y) along +z, facing the x-z plane.
	const osg::Quat facing(osg::PI_2, osg::X_AXIS);
	const osg::Vec3d eye = osg::Vec3d(box.center().x(), 0.0, box.center().y()) - osg::Vec3d(0.0, distance, 0.0);
	const std::string path = tempPath("camera.path");

	std::ofstream(path) << std::setprecision(17) << "0 " << eye.x() << ' ' << eye.y() << ' ' << eye.z() << ' ' << facing.x() << ' ' << facing.y() << ' ' << facing.z() << ' ' << facing.w() << '\n';

	View view;

	view.width = width;
	view.height = height;
	view.view = UPRIGHT * osg::Matrixd::inverse(osg::Matrixd::rotate(facing) * osg::Matrixd::translate(eye));
	view.projection = osg::Matrixd::perspective(fovy, aspect, distance * 0.5, distance * 2.0);

	const std::string dir = tempPath("xvfb");
	const std::string shot = tempPath("osgviewer.xwd");

	std::filesystem::remove_all(dir);
	std::filesystem::create_directories(dir);
	std::filesystem::remove(shot);

	const std::string viewer = "OSG_WINDOW='0 0 " + std::to_string(width) + " " + std::to_string(height) + "' OSG_RUN_FRAME_COUNT=40 OSG_RUN_MAX_FRAME_RATE=20 OSG_SCREEN_HEIGHT=0.26 OSG_SCREEN_DISTANCE=0.5 " +
		quoted(OSGVIEWER_PROGRAM) + " -p " + quoted(path) + " " + quoted(UPSTREAM_BINARY);
	const RunResult run = runCommand(quoted(XVFB_RUN_PROGRAM) + " -a -s '-screen 0 " + std::to_string(width) + "x" + std::to_string(height) + "x24 -fbdir " + dir + "' sh " +
		quoted(OSGVIEWER_CAPTURE_SCRIPT) + " " + quoted(dir + "/Xvfb_screen0") + " " + quoted(shot) + " " + withPlugins(OSGDB_SLUG_LIBRARY_PATH, viewer));

	ASSERT_EQ(run.status, 0) << run.output;

	std::string why;
	const Screen screen = readXwd(shot, why);

	ASSERT_EQ(screen.width, width) << why;
	ASSERT_EQ(screen.height, height) << why;

	// Kept in the build tree for people to look at.
	const std::string png = SLUGHORN_BUILD_DIR "/test-output/osgviewer-dejavu-ascii.png";

	std::filesystem::create_directories(SLUGHORN_BUILD_DIR "/test-output");
	writeScreenPNG(screen, png);
	std::printf("    osgviewer's window: %s\n", png.c_str());

	// White glyphs blended (premultiplied) over osgViewer's clear color (0.2, 0.2, 0.4): the green
	// channel is 0.2 + 0.8 * coverage.
	const slughorn::render::Grid expected = expectedAlpha(scene.drawables, view);
	int covered = 0, coveredLit = 0, empty = 0, emptyDark = 0;
	double sum = 0;

	for(int row = 0; row < height; row++) {
		for(int col = 0; col < width; col++) {
			const double want = expected.at(uint32_t(row), uint32_t(col));
			const double got = (screen.channel(row, col, 1) - 0.2) / 0.8;

			sum += std::abs(want - got);

			if(want >= 0.9) covered++, coveredLit += got >= 0.75;
			if(want == 0.0) empty++, emptyDark += got <= 0.05;
		}
	}

	const double mean = sum / (width * height);

	std::printf("    %d fully covered pixels, %d lit; %d empty, %d dark; mean |difference| %.4f\n", covered, coveredLit, empty, emptyDark, mean);

	EXPECT_GT(covered, 500);
	EXPECT_EQ(coveredLit, covered);
	EXPECT_EQ(emptyDark, empty);
	EXPECT_LT(mean, 0.01);
}

} // namespace

namespace {

// readImage: the CPU renderer's picture of what readNode shows, framed by its box and a pixel of
// margin, rows from the bottom as osg::Image keeps them, straight alpha.
TEST(PluginImage, ReadImageIsTheCpuRenderersPicture) {
	osg::ref_ptr<osgDB::Options> options = new osgDB::Options("composite=A ppem=40");

	plugin();

	const osg::ref_ptr<osg::Image> image = osgDB::readImageFile(UPSTREAM_BINARY, options.get());

	ASSERT_TRUE(image.valid());

	const slughorn::Atlas atlas = slughorn::serial::read(UPSTREAM_BINARY);
	const slughorn::CompositeShape a = osgSlug::ShapeDrawable::compositeFor(atlas, 'A');
	const slughorn::Quad box = *a.boundingBox(atlas);
	const slughorn::GridFrame frame{box.x0 - 1.0 / 40, box.y1 + 1.0 / 40, 40, uint32_t(std::ceil(box.width() * 40.0)) + 2, uint32_t(std::ceil(box.height() * 40.0)) + 2};
	const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(atlas, a, frame);

	ASSERT_EQ(image->s(), int(frame.width));
	ASSERT_EQ(image->t(), int(frame.height));
	EXPECT_EQ(image->getPixelFormat(), GLenum(GL_RGBA));

	int worst = 0;
	std::size_t inked = 0;

	for(uint32_t row = 0; row < frame.height; row++) {
		for(uint32_t col = 0; col < frame.width; col++) {
			const unsigned char* p = image->data(col, frame.height - 1 - row);
			const float alpha = expected.at(row, col).a;

			worst = std::max(worst, std::abs(int(p[3]) - int(std::lround(alpha * 255.0f))));
			inked += alpha > 0.5f;

			// The glyph is white: straight color stays white wherever it covers.
			if(p[3] > 0) {
				EXPECT_EQ(int(p[0]), 255) << row << "," << col;
			}
		}
	}

	EXPECT_GT(inked, std::size_t(200));
	EXPECT_LE(worst, 1);

	// quality=exact: the exact area of each pixel, as renderComposite gives it in Quality::Exact
	// (pixels that differ from the rays' picture).
	const osg::ref_ptr<osgDB::Options> exactOptions = new osgDB::Options("composite=A ppem=40 quality=exact");
	const osg::ref_ptr<osg::Image> exactImage = osgDB::readImageFile(UPSTREAM_BINARY, exactOptions.get());
	const slughorn::render::ColorGrid exact = slughorn::render::renderComposite(atlas, a, frame, slughorn::render::Quality::Exact);
	int exactWorst = 0;
	int changed = 0;

	ASSERT_TRUE(exactImage.valid());

	for(uint32_t row = 0; row < frame.height; row++) {
		for(uint32_t col = 0; col < frame.width; col++) {
			const int alpha = exactImage->data(col, frame.height - 1 - row)[3];

			exactWorst = std::max(exactWorst, std::abs(alpha - int(std::lround(exact.at(row, col).a * 255.0f))));
			changed += alpha != image->data(col, frame.height - 1 - row)[3];
		}
	}

	EXPECT_LE(exactWorst, 1);
	EXPECT_GT(changed, 20);

	// Over background=, opaque: the red channel is the coverage over black.
	options = new osgDB::Options("composite=A ppem=40 background=#000000");

	const osg::ref_ptr<osg::Image> over = osgDB::readImageFile(UPSTREAM_BINARY, options.get());

	ASSERT_TRUE(over.valid());

	for(uint32_t row = 0; row < frame.height; row += 7) {
		for(uint32_t col = 0; col < frame.width; col += 5) {
			const unsigned char* p = over->data(col, frame.height - 1 - row);

			EXPECT_EQ(int(p[3]), 255);
			EXPECT_LE(std::abs(int(p[0]) - int(std::lround(expected.at(row, col).a * 255.0f))), 1);
		}
	}
}

TEST(PluginImage, APictureTooLargeIsRefusedByOption) {
	const osg::ref_ptr<osgDB::Options> huge = new osgDB::Options("ppem=4000");
	const osg::ref_ptr<osgDB::Options> zero = new osgDB::Options("ppem=0");
	osgDB::ReaderWriter::ReadResult result = plugin()->readImage(UPSTREAM_BINARY, huge.get());

	EXPECT_FALSE(result.validImage());
	EXPECT_NE(result.message().find("ppem=4000"), std::string::npos) << result.message();
	EXPECT_NE(result.message().find("16384"), std::string::npos) << result.message();

	const osgDB::ReaderWriter::ReadResult bad = plugin()->readImage(UPSTREAM_BINARY, zero.get());

	EXPECT_NE(bad.message().find("ppem"), std::string::npos) << bad.message();
}

} // namespace

namespace {

// "<font>.slug" with no such file: the font's atlas, built when read (OSG's pseudo-loader form).
TEST(PluginPseudoLoader, AFontNameWithTheExtensionReadsAsItsAtlas) {
	const std::string font = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
	const std::string file = tempPath("DejaVuSans-ascii.slugb");
	slughorn::Atlas atlas;

	slughorn::freetype::loadAsciiFont(font, atlas);
	atlas.build();
	slughorn::serial::write(atlas, file);
	plugin();

	const osg::ref_ptr<osgDB::Options> options = new osgDB::Options("composite=g ppem=48");
	const osg::ref_ptr<osg::Image> fromFont = osgDB::readImageFile(font + ".slug", options.get());
	const osg::ref_ptr<osg::Image> fromFile = osgDB::readImageFile(file, options.get());

	ASSERT_TRUE(fromFont.valid());
	ASSERT_TRUE(fromFile.valid());
	ASSERT_EQ(fromFont->getTotalSizeInBytes(), fromFile->getTotalSizeInBytes());
	EXPECT_EQ(std::memcmp(fromFont->data(), fromFile->data(), fromFile->getTotalSizeInBytes()), 0) << "the same atlas, so the same picture";

	// text= loads just the glyphs it draws.
	const Scene scene = readScene(font + ".slugb", "text=Hi");

	ASSERT_NE(scene.root, nullptr);
	ASSERT_EQ(scene.drawables.size(), 1u);
	EXPECT_EQ(scene.drawables[0]->getNumLayers(), 2u);
	EXPECT_EQ(scene.drawables[0]->getAtlas()->shapes().size(), 2u);

	osgDB::ReaderWriter::ReadResult missing = readResult("NoSuchFont.ttf.slug");

	EXPECT_FALSE(missing.validNode());
	EXPECT_NE(missing.message().find("NoSuchFont.ttf"), std::string::npos) << missing.message();
	EXPECT_EQ(readResult("no-such-atlas.slug").status(), osgDB::ReaderWriter::ReadResult::FILE_NOT_FOUND);
}

#ifdef SLUGHORN_HAS_SVG
// "<icon>.svg.slug": the SVG file's atlas, showing the file's composite (not its "#id" parts).
TEST(PluginPseudoLoader, AnSvgNameWithTheExtensionReadsAsItsComposite) {
	const std::string svg = tempPath("badge.svg");
	const std::string text = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 20 10'>"
		"<rect id='left' width='8' height='10' fill='#ff0000'/><circle id='right' cx='15' cy='5' r='4' fill='blue'/></svg>";

	std::ofstream(svg) << text;
	plugin();

	slughorn::Atlas atlas;
	const slughorn::svg::ImportResult imported = slughorn::svg::importSvgFile(atlas, svg);

	atlas.build();
	ASSERT_EQ(imported.elementKeys.size(), 2u);

	const Scene scene = readScene(svg + ".slug");

	ASSERT_NE(scene.root, nullptr);
	ASSERT_EQ(scene.drawables.size(), 1u) << "the file's composite alone";
	EXPECT_EQ(scene.drawables[0]->getNumLayers(), atlas.getComposite(imported.key)->size());

	// Its picture is the picture of the same composite in an atlas file.
	const std::string file = tempPath("badge-atlas.slugb");

	slughorn::serial::write(atlas, file);

	const osg::ref_ptr<osgDB::Options> options = new osgDB::Options("ppem=32 composite=" + imported.key.str());
	const osg::ref_ptr<osgDB::Options> ppem = new osgDB::Options("ppem=32");
	const osg::ref_ptr<osg::Image> fromSvg = osgDB::readImageFile(svg + ".slugb", ppem.get());
	const osg::ref_ptr<osg::Image> fromFile = osgDB::readImageFile(file, options.get());

	ASSERT_TRUE(fromSvg.valid());
	ASSERT_TRUE(fromFile.valid());
	ASSERT_EQ(fromSvg->getTotalSizeInBytes(), fromFile->getTotalSizeInBytes());
	EXPECT_EQ(std::memcmp(fromSvg->data(), fromFile->data(), fromFile->getTotalSizeInBytes()), 0);

	osgDB::ReaderWriter::ReadResult missing = readResult("no-such-icon.svg.slug");

	EXPECT_FALSE(missing.validNode());
	EXPECT_NE(missing.message().find("an SVG file 'no-such-icon.svg'"), std::string::npos) << missing.message();
}
#endif

} // namespace
