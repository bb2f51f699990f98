// GPU frame times on this machine's GL (llvmpipe in CI; a GPU through EGL's device platform
// with OSGSLUG_EGL_PLATFORM=device): a page of text, one screen-filling glyph and 1,000 labels
// through osgSlug, each beside its in-run baselines, and per scene the GPU-independent counters
// of a CPU model of the shader's traffic. Prints tables; not a test.
//
//   slughorn_bench_gl_page [--frames N] [--size PIXELS]
//
// Each frame is timed from its start to the end of the read-back of the color buffer
// (glReadPixels waits for the GPU); each row is N frames after 3 warm-up frames. Baselines, all
// measured in this run: the "empty pass" (the same quads, same vertex stage, a fragment shader
// that writes a constant: the cost of everything but coverage, measured first), a clear-only
// frame, and osgText (OSG's texture text) on the same page and labels. Ratios are only ever
// taken between rows of this run.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <osg/Geode>
#include <osg/MatrixTransform>
#include <osg/Program>
#include <osgSlug/Atlas.hpp>
#include <osgSlug/Font.hpp>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/HeadlessRenderer.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <osgSlug/Text.hpp>
#include <osgText/Text>

#include "../measure/machine.hpp"
#include "../measure/shader_traffic.hpp"
#include "../measure/timings.hpp"

namespace {

using slughorn::slug_t;
using slughorn::bench::Timings;

const char* const FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

constexpr int COLUMNS = 80;
constexpr int ROWS = 48;
constexpr double PIXELS_PER_EM = 20;
constexpr int WARM_UP_FRAMES = 3;

// The label scene: LABELS texts "Label N" at LABEL_PIXELS px/em on a LABEL_COLUMNS-wide grid.
constexpr int LABELS = 1000;
constexpr int LABEL_COLUMNS = 20;
constexpr double LABEL_PIXELS = 10;

// The page's characters: printable ASCII, cycling.
char pageChar(int row, int col) {
	return char('!' + (row * COLUMNS + col) % 94);
}

// A fragment stage that writes a constant: with the drawables' own vertex stage, it leaves
// rasterization, blending and the read-back, and takes away the coverage.
const char* const EMPTY_FRAGMENT_SHADER = R"(#version 430
out vec4 fragColor;
void main() { fragColor = vec4(0.5); }
)";

// The vertex shader of the program on a compiled osgSlug drawable's StateSet.
osg::Shader* vertexShaderOf(osg::Drawable& drawable) {
	osg::StateSet* stateSet = drawable.getStateSet();
	auto* program = stateSet ? dynamic_cast<osg::Program*>(stateSet->getAttribute(osg::StateAttribute::PROGRAM)) : nullptr;

	for(unsigned i = 0; program && i < program->getNumShaders(); i++) {
		if(program->getShader(i)->getType() == osg::Shader::VERTEX) return program->getShader(i);
	}

	throw std::runtime_error("the drawable's StateSet holds no program with a vertex shader");
}

// `scene` under a group whose program (the drawables' vertex stage, a constant fragment)
// overrides theirs.
osg::ref_ptr<osg::Node> emptyPass(osg::Node* scene, osg::Shader* vertexShader) {
	osg::ref_ptr<osg::Program> program = new osg::Program;

	program->setName("gl_page empty pass");
	program->addShader(vertexShader);
	program->addShader(new osg::Shader(osg::Shader::FRAGMENT, EMPTY_FRAGMENT_SHADER));

	osg::ref_ptr<osg::Group> group = new osg::Group;

	group->getOrCreateStateSet()->setAttribute(program.get(), osg::StateAttribute::ON | osg::StateAttribute::OVERRIDE);
	group->addChild(scene);

	return group;
}

Timings frameTimes(osgSlug::HeadlessRenderer& renderer, osg::Node* scene, int frames) {
	renderer.setSceneData(scene);
	renderer.render(WARM_UP_FRAMES);

	const Timings times = slughorn::bench::timeMs(frames, [&] { renderer.render(1); });

	renderer.setSceneData(nullptr);

	return times;
}

enum class Path { SSBO, GL3 };

osg::ref_ptr<osgSlug::ShapeDrawable> slugDrawable(osgSlug::Atlas* atlas, Path path, const slughorn::CompositeShape& composite, bool textMode,
	osgSlug::QualityMode quality = osgSlug::QualityMode::Rays) {
	osg::ref_ptr<osgSlug::ShapeDrawable> drawable;

	if(path == Path::GL3) drawable = new osgSlug::GL3ShapeDrawable(atlas, composite);
	else drawable = new osgSlug::SSBOShapeDrawable(atlas, composite);

	drawable->compile();
	drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());

	if(textMode) osgSlug::setTextMode(drawable->getOrCreateStateSet(), true);

	osgSlug::setQualityMode(drawable->getOrCreateStateSet(), quality);

	return drawable;
}

osg::ref_ptr<osg::Geode> geodeOf(osg::Drawable* drawable) {
	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable);

	return geode;
}

// The page: ROWS x COLUMNS glyphs at `scale` px/em, laid out by advance, top row first.
slughorn::CompositeShape pageComposite(const osgSlug::Atlas& atlas, double scale, int size) {
	slughorn::CompositeShape page;

	for(int row = 0; row < ROWS; row++) {
		double penX = 2;

		for(int col = 0; col < COLUMNS; col++) {
			const slughorn::Shape* glyph = atlas.getShape(slughorn::Key(uint32_t(pageChar(row, col))));
			slughorn::Layer layer;

			layer.key = glyph->key;
			layer.scale = slug_t(scale);
			layer.transform = {slug_t(penX), slug_t(size - (row + 1) * scale * 1.05), 0};
			page.layers.push_back(layer);
			penX += glyph->advance * scale;
		}
	}

	return page;
}

std::string pageCharacters() {
	std::string text;

	for(int row = 0; row < ROWS; row++) {
		for(int col = 0; col < COLUMNS; col++) text += pageChar(row, col);

		text += '\n';
	}

	return text;
}

// '@' scaled so that its box fills the view.
slughorn::CompositeShape atComposite(const osgSlug::Atlas& atlas, int size) {
	const slughorn::Shape* shape = atlas.getShape(slughorn::Key('@'));
	slughorn::Layer big;

	big.key = shape->key;
	big.scale = slug_t(double(size) / double(std::max(shape->width, shape->height)));
	big.transform = {slug_t(-shape->bearingX * big.scale), slug_t((shape->height - shape->bearingY) * big.scale), 0};

	slughorn::CompositeShape at;

	at.layers.push_back(big);

	return at;
}

// Where label `i` sits (its baseline origin), in pixels.
osg::Vec3 labelPosition(int i, int size) {
	const int rows = LABELS / LABEL_COLUMNS;

	return osg::Vec3(float(1 + (i % LABEL_COLUMNS) * size / LABEL_COLUMNS), float(size - (i / LABEL_COLUMNS + 1) * size / rows + 3), 0);
}

std::string labelText(int i) {
	return "Label " + std::to_string(i);
}

// One osgSlug::Text per label, each under its own transform.
osg::ref_ptr<osg::Group> slugLabels(osgSlug::Font* font, int size, std::vector<osg::ref_ptr<osgSlug::Text>>& texts) {
	osg::ref_ptr<osg::Group> group = new osg::Group;

	for(int i = 0; i < LABELS; i++) {
		osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(font);
		osg::ref_ptr<osg::MatrixTransform> at = new osg::MatrixTransform(osg::Matrix::translate(labelPosition(i, size)));

		text->setCharacterSize(float(LABEL_PIXELS));
		text->setText(labelText(i));
		at->addChild(text.get());
		group->addChild(at.get());
		texts.push_back(text);
	}

	return group;
}

// One osgText::Text per label in one Geode, as osgText scenes are built.
osg::ref_ptr<osg::Geode> osgTextLabels(osgText::Font* font, int size) {
	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	for(int i = 0; i < LABELS; i++) {
		osg::ref_ptr<osgText::Text> text = new osgText::Text;

		text->setFont(font);
		text->setCharacterSize(float(LABEL_PIXELS));
		text->setFontResolution(32, 32);
		text->setAlignment(osgText::Text::LEFT_BASE_LINE);
		text->setPosition(labelPosition(i, size));
		text->setText(labelText(i));
		geode->addDrawable(text.get());
	}

	return geode;
}

struct Row {
	std::string name;
	Timings ms;
};

void printRow(const Row& row) {
	std::printf("  %-46s %9.2f %9.2f %9.2f %9.2f %9.2f\n", row.name.c_str(), row.ms.median(), row.ms.percentile(0.1), row.ms.percentile(0.9), row.ms.min(),
		row.ms.max());
	std::fflush(stdout);
}

void printRatio(const Row& a, const Row& b) {
	std::printf("  %-80s %6.2f\n", (a.name + " / " + b.name).c_str(), a.ms.median() / b.ms.median());
}

// How much longer a row takes than another (its floor), or "not resolved" when the difference is
// within twice its standard error.
void printDifference(const Row& a, const Row& floor) {
	const slughorn::bench::Difference d = slughorn::bench::medianDifference(a.ms, floor.ms);
	char value[32] = "not resolved";

	if(d.resolved()) std::snprintf(value, sizeof value, "%.2f ms", d.value);

	std::printf("  %-80s %12s\n", (a.name + " - " + floor.name).c_str(), value);
}

void printTraffic(const char* scene, const slughorn::bench::SceneTraffic& t) {
	using slughorn::bench::Fetch;

	std::printf("  %-30s %9llu %8.2f %6.2f %6.2f %6.2f %6.2f %6.2f %7.2f %4u %8.2f\n", scene, static_cast<unsigned long long>(t.fragments),
		t.fetchesPerFragment(), t.fetchesPerFragment(Fetch::IndirectionSlot), t.fetchesPerFragment(Fetch::CellState),
		t.fetchesPerFragment(Fetch::BandHeader), t.fetchesPerFragment(Fetch::CurveList), t.fetchesPerFragment(Fetch::CurveTexel), t.meanChain(),
		t.longestChain, t.curvesPerFragment());
}

} // namespace

int main(int argc, char** argv) {
	int frames = 20;
	int size = 1024;

	for(int i = 1; i < argc; i++) {
		if(!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
		else if(!std::strcmp(argv[i], "--size") && i + 1 < argc) size = std::max(16, std::atoi(argv[++i]));
		else {
			std::fprintf(stderr, "usage: slughorn_bench_gl_page [--frames N] [--size PIXELS]\n");
			return 2;
		}
	}

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
		osg::ref_ptr<osgSlug::Font> font = new osgSlug::Font(FONT, atlas.get());

		font->load();
		atlas->build();
		atlas->packTextures();

		osgSlug::HeadlessRenderer renderer(size, size, 4.3);
		const osgSlug::EGLGraphicsContext& context = *renderer.context();

		renderer.camera()->setProjectionMatrixAsOrtho(0, size, 0, size, -1, 1);

		const double scale = PIXELS_PER_EM * size / 1024.0;
		const slughorn::CompositeShape page = pageComposite(*atlas, scale, size);
		const slughorn::CompositeShape at = atComposite(*atlas, size);

		const osg::ref_ptr<osgSlug::ShapeDrawable> ssboPage = slugDrawable(atlas.get(), Path::SSBO, page, false);
		const osg::ref_ptr<osgSlug::ShapeDrawable> ssboAt = slugDrawable(atlas.get(), Path::SSBO, at, false);
		osg::Shader* vertexShader = vertexShaderOf(*ssboPage);

		osg::ref_ptr<osgText::Text> osgTextPage = new osgText::Text;

		osgTextPage->setFont(FONT);
		osgTextPage->setCharacterSize(float(scale));
		osgTextPage->setFontResolution(32, 32);
		osgTextPage->setLineSpacing(0.05f);
		osgTextPage->setPosition(osg::Vec3(2, float(size - scale), 0));
		osgTextPage->setText(pageCharacters());

		std::vector<osg::ref_ptr<osgSlug::Text>> labelTexts;
		const osg::ref_ptr<osg::Group> labels = slugLabels(font.get(), size, labelTexts);
		const osg::ref_ptr<osgText::Font> osgTextFont = osgText::readRefFontFile(FONT);

		std::printf("slughorn_bench_gl_page: %dx%d; GL %.1f, %s / %s; EGL %s, vendor %s\n", size, size, context.glVersion(), context.glVendor().c_str(),
			context.glRenderer().c_str(), context.eglPlatform().c_str(), context.eglVendor().c_str());
		std::printf("  %s; build %s; %d frames per row after %d warm-up, each ending with a read-back\n", slughorn::bench::describeMachine().c_str(),
			SLUGHORN_BUILD_TYPE, frames, WARM_UP_FRAMES);
		std::printf("\n  %-46s %9s %9s %9s %9s %9s\n", "ms per frame (labels: 1,000 \"Label N\" at 10 px)", "median", "p10", "p90", "min", "max");

		const auto measure = [&](const char* name, osg::Node* scene) {
			const Row row{name, frameTimes(renderer, scene, frames)};

			printRow(row);

			return row;
		};

		// The floor first, then the rest in a fixed order.
		const Row pageFloor = measure("page: empty pass (SSBO quads)", emptyPass(geodeOf(ssboPage.get()).get(), vertexShader).get());
		const Row clear = measure("clear + read-back only", new osg::Geode);
		const Row pageSSBO = measure("page: osgSlug SSBO", geodeOf(ssboPage.get()).get());
		const Row pageGL3 = measure("page: osgSlug GL3", geodeOf(slugDrawable(atlas.get(), Path::GL3, page, false).get()).get());
		const Row pageText = measure("page: osgSlug SSBO text mode", geodeOf(slugDrawable(atlas.get(), Path::SSBO, page, true).get()).get());
		const Row pageExact = measure("page: osgSlug SSBO exact", geodeOf(slugDrawable(atlas.get(), Path::SSBO, page, false, osgSlug::QualityMode::Exact).get()).get());
		const Row pageOsgText = measure("page: osgText", geodeOf(osgTextPage.get()).get());
		const Row atFloor = measure("'@': empty pass (SSBO quad)", emptyPass(geodeOf(ssboAt.get()).get(), vertexShader).get());
		const Row atSSBO = measure("'@': osgSlug SSBO", geodeOf(ssboAt.get()).get());
		const Row atGL3 = measure("'@': osgSlug GL3", geodeOf(slugDrawable(atlas.get(), Path::GL3, at, false).get()).get());
		const Row labelFloor = measure("labels: empty pass (osgSlug::Text quads)", emptyPass(labels.get(), vertexShader).get());
		const Row labelSlug = measure("labels: osgSlug::Text", labels.get());
		const Row labelOsgText = measure("labels: osgText", osgTextLabels(osgTextFont.get(), size).get());

		std::printf("\n  ratios of medians, this run\n");
		printRatio(pageSSBO, pageOsgText);
		printRatio(pageGL3, pageSSBO);
		printRatio(pageText, pageSSBO);
		printRatio(pageExact, pageSSBO);
		printRatio(pageSSBO, pageFloor);
		printRatio(atGL3, atSSBO);
		printRatio(atSSBO, atFloor);
		printRatio(labelSlug, labelOsgText);
		printRatio(labelSlug, labelFloor);
		std::printf("\n  differences of medians, this run (\"not resolved\": within twice their standard error)\n");
		printDifference(pageSSBO, pageFloor);
		printDifference(pageGL3, pageFloor);
		printDifference(pageText, pageFloor);
		printDifference(pageExact, pageFloor);
		printDifference(pageFloor, clear);
		printDifference(atSSBO, atFloor);
		printDifference(labelSlug, labelFloor);

		// The shader's traffic, GPU-independent (tests/bench/measure/shader_traffic.hpp).
		const slughorn::bench::ShaderTrafficModel model(*atlas);
		slughorn::bench::SceneTraffic pagePlain;
		slughorn::bench::SceneTraffic pageTextMode;
		slughorn::bench::SceneTraffic pageExactMode;
		slughorn::bench::SceneTraffic atPlain;
		slughorn::bench::SceneTraffic labelPlain;
		const auto w = uint32_t(size);

		model.addComposite(pagePlain, page, 0, 0, w, w, slughorn::bench::FragmentMode::Plain);
		model.addComposite(pageTextMode, page, 0, 0, w, w, slughorn::bench::FragmentMode::Text);
		model.addComposite(pageExactMode, page, 0, 0, w, w, slughorn::bench::FragmentMode::Exact);
		model.addComposite(atPlain, at, 0, 0, w, w, slughorn::bench::FragmentMode::Plain);

		for(int i = 0; i < LABELS; i++) {
			const osg::Vec3 origin = labelPosition(i, size);

			model.addComposite(labelPlain, labelTexts[std::size_t(i)]->getComposite(), origin.x(), origin.y(), w, w, slughorn::bench::FragmentMode::Plain);
		}

		std::printf("\n  shader traffic per fragment (CPU model; fetches = texelFetch calls; chain = dependent fetches in sequence)\n");
		std::printf("  %-30s %9s %8s %6s %6s %6s %6s %6s %7s %4s %8s\n", "scene", "fragments", "fetches", "slot", "cell", "header", "list", "curve",
			"chain", "max", "curves");
		printTraffic("page", pagePlain);
		printTraffic("page, text mode", pageTextMode);
		printTraffic("page, exact", pageExactMode);
		printTraffic("'@'", atPlain);
		printTraffic("1,000 labels", labelPlain);
	} catch(const std::exception& e) {
		std::fprintf(stderr, "slughorn_bench_gl_page: %s\n", e.what());

		return 1;
	}

	return 0;
}
