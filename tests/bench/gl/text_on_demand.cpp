// Frame times of a Text whose string changes every frame, to random strings over 3,000 codepoints
// that DejaVu Sans covers: osgSlug loading glyphs on demand (the atlas grows; each frame's
// context uploads the rows appended), the same strings with every glyph preloaded (setText and
// layout alone), and osgText (which also loads glyphs on demand, into its glyph textures). Each
// row is the median [p10 .. p90] of one block of frames, so the first block shows the atlas
// filling up and the later ones the steady state. Prints a table; not a test.
//
//   slughorn_bench_gl_text_on_demand [--frames N] [--size PIXELS]
//
// Frames are timed from the setText to the end of the frame's read-back (glReadPixels waits for
// the GPU). Ratios are only taken between rows of this run.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <osg/Geode>
#include <osgSlug/Font.hpp>
#include <osgSlug/HeadlessRenderer.hpp>
#include <osgSlug/Text.hpp>
#include <osgText/Text>

#include "../measure/charmap_strings.hpp"
#include "../measure/machine.hpp"
#include "../measure/timings.hpp"

namespace {

using slughorn::bench::Timings;

const char* const FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

constexpr std::size_t CODEPOINTS = 3000;
constexpr int BLOCKS = 3;
constexpr std::size_t STRING_LENGTH = 24;
constexpr float CHARACTER_SIZE = 20;

// `frames` random strings (the same for every row: one seed).
std::vector<std::string> randomStrings(const std::vector<uint32_t>& covered, int frames) {
	std::mt19937 random(20261217);
	std::vector<std::string> strings;

	for(int i = 0; i < frames; i++) strings.push_back(slughorn::bench::randomString(covered, STRING_LENGTH, random));

	return strings;
}

// Per block, the frame times of setting string i then rendering frame i.
std::vector<Timings> blockTimes(osgSlug::HeadlessRenderer& renderer, osg::Node* scene, const std::vector<std::string>& strings,
	const std::function<void(const std::string&)>& setText) {
	std::vector<Timings> blocks;
	const std::size_t perBlock = std::max<std::size_t>(1, strings.size() / BLOCKS);
	std::size_t next = 0;

	renderer.setSceneData(scene);
	setText("warm-up");
	renderer.render(3);

	for(int b = 0; b < BLOCKS; b++) {
		blocks.push_back(slughorn::bench::timeMs(int(perBlock), [&] {
			setText(strings[next++ % strings.size()]);
			renderer.render(1);
		}));
	}

	renderer.setSceneData(nullptr);

	return blocks;
}

osg::ref_ptr<osgSlug::Text> slugText(osgSlug::Font* font, float size) {
	osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text(font);

	text->setCharacterSize(CHARACTER_SIZE);
	text->setPosition(osg::Vec3(4, size / 2, 0));

	return text;
}

} // namespace

int main(int argc, char** argv) {
	int frames = 3000;
	int size = 512;

	for(int i = 1; i < argc; i++) {
		if(!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
		else if(!std::strcmp(argv[i], "--size") && i + 1 < argc) size = std::max(16, std::atoi(argv[++i]));
		else {
			std::fprintf(stderr, "usage: slughorn_bench_gl_text_on_demand [--frames N] [--size PIXELS]\n");
			return 2;
		}
	}

	try {
		const std::vector<uint32_t> covered = slughorn::bench::charmapCodepoints(FONT, CODEPOINTS);
		const std::vector<std::string> strings = randomStrings(covered, frames);
		osgSlug::HeadlessRenderer renderer(size, size, 4.3);

		renderer.camera()->setProjectionMatrixAsOrtho(0, size, 0, size, -1, 1);
		renderer.camera()->setViewMatrix(osg::Matrix::identity());

		// On demand: an atlas packed empty.
		osg::ref_ptr<osgSlug::Atlas> growing = new osgSlug::Atlas(512);
		osg::ref_ptr<osgSlug::Font> growingFont = new osgSlug::Font(FONT, growing.get());

		growing->packTextures();

		osg::ref_ptr<osgSlug::Text> onDemand = slugText(growingFont.get(), float(size));
		osg::ref_ptr<osg::Geode> onDemandScene = new osg::Geode;

		onDemandScene->addDrawable(onDemand.get());

		const std::vector<Timings> growingTimes = blockTimes(renderer, onDemandScene.get(), strings, [&](const std::string& s) { onDemand->setText(s); });
		const uint64_t uploaded = growing->getUploadedBytes();

		// Preloaded: every codepoint's glyph before packing.
		osg::ref_ptr<osgSlug::Atlas> full = new osgSlug::Atlas(512);
		osg::ref_ptr<osgSlug::Font> fullFont = new osgSlug::Font(FONT, full.get());

		fullFont->load(covered);

		for(const std::string& s : strings) fullFont->loadText(s);

		full->packTextures();

		osg::ref_ptr<osgSlug::Text> preloaded = slugText(fullFont.get(), float(size));
		osg::ref_ptr<osg::Geode> preloadedScene = new osg::Geode;

		preloadedScene->addDrawable(preloaded.get());

		const std::size_t preloadedShapes = full->shapes().size();
		const std::vector<Timings> preloadedTimes = blockTimes(renderer, preloadedScene.get(), strings, [&](const std::string& s) { preloaded->setText(s); });

		// osgText, on demand into its glyph textures.
		osg::ref_ptr<osgText::Text> texture = new osgText::Text;
		osg::ref_ptr<osg::Geode> textureScene = new osg::Geode;

		texture->setFont(FONT);
		texture->setCharacterSize(CHARACTER_SIZE);
		texture->setFontResolution(32, 32);
		texture->setPosition(osg::Vec3(4, float(size) / 2, 0));
		texture->setDataVariance(osg::Object::DYNAMIC);
		textureScene->addDrawable(texture.get());

		const std::vector<Timings> textureTimes = blockTimes(renderer, textureScene.get(), strings, [&](const std::string& s) { texture->setText(s, osgText::String::ENCODING_UTF8); });

		std::printf("%s\n", slughorn::bench::describeMachine().c_str());
		std::printf("GL: %s\n", renderer.context()->glRenderer().c_str());
		std::printf("%d frames of a %zu-character string over %zu codepoints, %dx%d, %zu frames per block; ms per frame, median [p10 .. p90]\n\n", frames,
			STRING_LENGTH, covered.size(), size, size, std::size_t(frames) / BLOCKS);
		std::printf("%-6s %-28s %-28s %-28s %-10s %-10s\n", "block", "osgSlug on demand", "osgSlug preloaded", "osgText", "on demand", "on demand");
		std::printf("%-6s %-28s %-28s %-28s %-10s %-10s\n", "", "", "", "", "/preload", "/osgText");

		for(int b = 0; b < BLOCKS; b++) {
			std::printf("%-6d %-28s %-28s %-28s %-10.2f %-10.2f\n", b + 1, growingTimes[std::size_t(b)].medianAndSpread().c_str(),
				preloadedTimes[std::size_t(b)].medianAndSpread().c_str(), textureTimes[std::size_t(b)].medianAndSpread().c_str(),
				growingTimes[std::size_t(b)].median() / preloadedTimes[std::size_t(b)].median(), growingTimes[std::size_t(b)].median() / textureTimes[std::size_t(b)].median());
		}

		std::printf("\non demand: %zu glyphs loaded (preloaded atlas: %zu), %llu bytes uploaded in all, %.0f per frame; final textures %zu bytes\n",
			growing->shapes().size(), preloadedShapes, static_cast<unsigned long long>(uploaded), double(uploaded) / frames,
			growing->getCurveTextureData().bytes.size() + growing->getBandTextureData().bytes.size());
	} catch(const std::exception& e) {
		std::fprintf(stderr, "slughorn_bench_gl_text_on_demand: %s\n", e.what());
		return 1;
	}

	return 0;
}
