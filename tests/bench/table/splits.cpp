// Band placement against shader work: curves evaluated per pixel (mean and worst, as the CPU
// renderer counts them with the shader's band lists and early exit) for the automatic uniform
// bands, uniform, adaptive, hand-placed and cost-based splits, on DejaVu Sans printable ASCII
// and the user guide's 10.5.1 stroked rounded rectangle; with osgSlug, also the GPU frame time
// of the rounded rectangle filling the screen. Prints a table; not a test.
//
//   slughorn_bench_splits [--pixels N] [--frames N]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <slughorn/freetype.hpp>
#include <slughorn/render.hpp>

#include "../../slughorn/curves_per_pixel.hpp"
#include "../../slughorn/test_shapes.hpp"

#if SLUGHORN_BENCH_GL
#include <osg/Geode>
#include <osgSlug/HeadlessRenderer.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#endif

namespace {

using namespace slughorn;

using Placement = std::function<std::pair<std::vector<slug_t>, std::vector<slug_t>>(const Curves&)>;

struct Strategy {
	std::string name;
	Placement place; // empty: the atlas' automatic bands
};

// The guide's LoadConfig example: min(16, max(1, curves / 2)) bands per axis.
uint32_t guideBandCount(const Curves& curves) {
	return uint32_t(std::min<std::size_t>(16, std::max<std::size_t>(1, curves.size() / 2)));
}

std::vector<Strategy> strategies() {
	std::vector<Strategy> list = {{"automatic (uniform)", {}}};

	for(uint32_t n : {8u, 16u}) {
		const std::string bands = " " + std::to_string(n) + "x" + std::to_string(n);

		list.push_back({"uniform" + bands, [n](const Curves& c) { return Atlas::computeUniformSplits(c, n, n); }});
		list.push_back({"adaptive" + bands, [n](const Curves& c) { return Atlas::computeAdaptiveSplits(c, n, n); }});
		list.push_back({"cost" + bands, [n](const Curves& c) { return Atlas::computeCostSplits(c, n, n); }});
	}

	list.push_back({"cost, guide's n", [](const Curves& c) { return Atlas::computeCostSplits(c, guideBandCount(c), guideBandCount(c)); }});
	list.push_back({"cost 32x32", [](const Curves& c) { return Atlas::computeCostSplits(c, 32, 32); }});

	return list;
}

// An atlas of the shapes, each placed by `strategy`.
void fill(Atlas& atlas, const std::vector<std::pair<Key, Curves>>& shapes, const Strategy& strategy) {
	for(const auto& [key, curves] : shapes) {
		Atlas::ShapeInfo info;

		info.curves = curves;

		if(strategy.place) std::tie(info.splitsX, info.splitsY) = strategy.place(curves);

		atlas.addShape(key, info);
	}

	atlas.build();
}

test::CurvesPerPixel measure(const Atlas& atlas, const Key& key, uint32_t pixels) {
	return test::curvesPerPixel(render::decode(atlas, key), pixels);
}

void printRow(const std::string& name, const test::CurvesPerPixel& all, const std::vector<test::CurvesPerPixel>& picked) {
	std::printf("  %-22s %8.2f %6u", name.c_str(), all.mean, all.worst);

	for(const test::CurvesPerPixel& p : picked) std::printf(" %8.2f %4u", p.mean, p.worst);

	std::printf("\n");
}

#if SLUGHORN_BENCH_GL
// Median frame time of the shape filling a size x size frame (SSBO path), read-back included.
double frameMs(osgSlug::HeadlessRenderer& renderer, osgSlug::Atlas* atlas, const Key& key, int size, int frames) {
	const Shape* shape = atlas->getShape(key);
	CompositeShape composite;
	Layer layer;

	layer.key = key;
	layer.scale = slug_t(double(size) / double(std::max(shape->width, shape->height)));
	layer.transform = {slug_t(-shape->bearingX * layer.scale), slug_t((shape->height - shape->bearingY) * layer.scale), 0};
	composite.layers.push_back(layer);

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = new osgSlug::SSBOShapeDrawable(atlas, composite);

	drawable->compile();
	drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable.get());
	renderer.setSceneData(geode.get());
	renderer.render(3);

	std::vector<double> times;

	for(int i = 0; i < frames; i++) {
		const auto start = std::chrono::steady_clock::now();

		renderer.render(1);
		times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
	}

	renderer.setSceneData(nullptr);
	std::sort(times.begin(), times.end());

	return times[times.size() / 2];
}
#endif

} // namespace

int main(int argc, char** argv) {
	uint32_t pixels = 64;
	int frames = 15;

	for(int i = 1; i < argc; i++) {
		if(!std::strcmp(argv[i], "--pixels") && i + 1 < argc) pixels = uint32_t(std::max(8, std::atoi(argv[++i])));
		else if(!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
		else {
			std::fprintf(stderr, "usage: slughorn_bench_splits [--pixels N] [--frames N]\n");
			return 2;
		}
	}

	std::printf("slughorn_bench_splits: build %s, %u threads, %u pixels on each shape's longer side, GPU median of %d frames\n",
		SLUGHORN_BUILD_TYPE, std::thread::hardware_concurrency(), pixels, frames);
	std::printf("curves evaluated per pixel (both rays, banded, early exit), mean and worst\n");

	// DejaVu Sans printable ASCII.
	Atlas font;

	freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", font);

	std::vector<std::pair<Key, Curves>> glyphs;

	for(const Shape& s : font.shapes()) {
		if(!s.curves.empty()) glyphs.emplace_back(s.key, s.curves);
	}

	std::printf("\nDejaVu Sans, %zu glyphs\n", glyphs.size());
	std::printf("  %-22s %8s %6s %13s %13s %13s\n", "placement", "mean", "worst", "'g'", "'@'", "'W'");

	for(const Strategy& strategy : strategies()) {
		Atlas atlas;
		test::CurvesPerPixel all;

		fill(atlas, glyphs, strategy);

		for(const auto& [key, curves] : glyphs) {
			const test::CurvesPerPixel p = measure(atlas, key, pixels);

			all.total += p.total;
			all.pixels += p.pixels;
			all.worst = std::max(all.worst, p.worst);
		}

		all.mean = double(all.total) / double(all.pixels);
		printRow(strategy.name, all, {measure(atlas, Key(uint32_t('g')), pixels), measure(atlas, Key(uint32_t('@')), pixels), measure(atlas, Key(uint32_t('W')), pixels)});
	}

	// The stroked rounded rectangle, with the guide's hand-placed splits beside the strategies.
	const Curves rect = test::strokedRoundedRect();
	std::vector<Strategy> rectStrategies = strategies();
	const std::vector<slug_t> hand = {Atlas::SPLIT_01, Atlas::SPLIT_02, Atlas::SPLIT_03, Atlas::SPLIT_04, Atlas::SPLIT_28, Atlas::SPLIT_29,
		Atlas::SPLIT_30, Atlas::SPLIT_31};

	rectStrategies.insert(rectStrategies.begin() + 1, {"uniform 9x9", [](const Curves& c) { return Atlas::computeUniformSplits(c, 9, 9); }});
	rectStrategies.insert(rectStrategies.begin() + 2, {"adaptive 9x9", [](const Curves& c) { return Atlas::computeAdaptiveSplits(c, 9, 9); }});
	rectStrategies.insert(rectStrategies.begin() + 3, {"hand-placed 9x9 (guide)", [hand](const Curves&) { return std::pair{hand, hand}; }});
	rectStrategies.insert(rectStrategies.begin() + 4, {"cost 9x9", [](const Curves& c) { return Atlas::computeCostSplits(c, 9, 9); }});

	std::printf("\nstroked rounded rectangle (guide 10.5.1), %zu curves\n", rect.size());
	std::printf("  %-22s %8s %6s %10s\n", "placement", "mean", "worst", "GPU ms");

#if SLUGHORN_BENCH_GL
	constexpr int size = 512;
	osgSlug::HeadlessRenderer renderer(size, size, 4.3);

	renderer.camera()->setProjectionMatrixAsOrtho(0, size, 0, size, -1, 1);
	const double emptyMs = [&] {
		renderer.setSceneData(new osg::Geode);
		renderer.render(3);
		const auto start = std::chrono::steady_clock::now();

		renderer.render(frames);
		return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
	}();
#endif

	for(const Strategy& strategy : rectStrategies) {
#if SLUGHORN_BENCH_GL
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
#else
		const auto atlas = std::make_unique<Atlas>(512);
#endif
		fill(*atlas, {{Key("rect"), rect}}, strategy);

		const test::CurvesPerPixel p = measure(*atlas, Key("rect"), pixels);

		std::printf("  %-22s %8.2f %6u", strategy.name.c_str(), p.mean, p.worst);
#if SLUGHORN_BENCH_GL
		atlas->packTextures();
		std::printf(" %10.2f", frameMs(renderer, atlas.get(), Key("rect"), size, frames));
#endif
		std::printf("\n");
	}

#if SLUGHORN_BENCH_GL
	std::printf("  (GPU: %dx%d frame, llvmpipe or this machine's GL, median of %d frames with read-back; empty frame %.2f ms)\n", size, size,
		frames, emptyMs);
#endif

	return 0;
}
