// GPU frame times on this machine's GL (llvmpipe in CI): a page of text and one screen-filling
// glyph through osgSlug's SSBO and GL3 paths, beside osgText (OSG's texture text) on the same
// page. Prints a table; not a test.
//
//   slughorn_bench_gl_page [--frames N] [--size PIXELS]
//
// Each frame is timed from its start to the end of the read-back of the color buffer
// (glReadPixels waits for the GPU), median of N frames after 3 warm-up frames.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <osg/Geode>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/HeadlessRenderer.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <osgText/Text>
#include <slughorn/freetype.hpp>

namespace {

using slughorn::slug_t;

constexpr int COLUMNS = 80;
constexpr int ROWS = 48;
constexpr double PIXELS_PER_EM = 20;

// The page's characters: printable ASCII, cycling.
char pageChar(int row, int col) {
	return char('!' + (row * COLUMNS + col) % 94);
}

double medianMs(osgSlug::HeadlessRenderer& renderer, osg::Node* scene, int frames) {
	renderer.setSceneData(scene);
	renderer.render(3);

	std::vector<double> times;

	for(int i = 0; i < frames; i++) {
		const auto start = std::chrono::steady_clock::now();

		renderer.render(1);
		times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
	}

	std::sort(times.begin(), times.end());
	renderer.setSceneData(nullptr);

	return times[times.size() / 2];
}

osg::ref_ptr<osg::Geode> slugScene(osgSlug::Atlas* atlas, bool gl3, const slughorn::CompositeShape& composite) {
	osg::ref_ptr<osgSlug::ShapeDrawable> drawable;

	if(gl3) drawable = new osgSlug::GL3ShapeDrawable(atlas, composite);
	else drawable = new osgSlug::SSBOShapeDrawable(atlas, composite);

	drawable->compile();
	drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable.get());

	return geode;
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

		slughorn::freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", *atlas);
		atlas->build();
		atlas->packTextures();

		osgSlug::HeadlessRenderer renderer(size, size, 3.3);

		renderer.camera()->setProjectionMatrixAsOrtho(0, size, 0, size, -1, 1);

		// The page: ROWS x COLUMNS glyphs at PIXELS_PER_EM, laid out by advance, top row first.
		const double scale = PIXELS_PER_EM * size / 1024.0;
		slughorn::CompositeShape page;
		std::string text;

		for(int row = 0; row < ROWS; row++) {
			double penX = 2;

			for(int col = 0; col < COLUMNS; col++) {
				const slughorn::Shape* glyph = atlas->getShape(slughorn::Key(uint32_t(pageChar(row, col))));
				slughorn::Layer layer;

				layer.key = glyph->key;
				layer.scale = slug_t(scale);
				layer.transform = {slug_t(penX), slug_t(size - (row + 1) * scale * 1.05), 0};
				page.layers.push_back(layer);
				penX += glyph->advance * scale;
				text += pageChar(row, col);
			}

			text += '\n';
		}

		slughorn::CompositeShape at;
		slughorn::Layer big;
		const slughorn::Shape* atShape = atlas->getShape(slughorn::Key('@'));

		big.key = atShape->key;
		big.scale = slug_t(double(size) / double(std::max(atShape->width, atShape->height)));
		big.transform = {slug_t(-atShape->bearingX * big.scale), slug_t((atShape->height - atShape->bearingY) * big.scale), 0};
		at.layers.push_back(big);

		osg::ref_ptr<osgText::Text> osgTextPage = new osgText::Text;

		osgTextPage->setFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf");
		osgTextPage->setCharacterSize(float(scale));
		osgTextPage->setFontResolution(32, 32);
		osgTextPage->setLineSpacing(0.05f);
		osgTextPage->setPosition(osg::Vec3(2, float(size - scale), 0));
		osgTextPage->setText(text);

		osg::ref_ptr<osg::Geode> osgTextScene = new osg::Geode;

		osgTextScene->addDrawable(osgTextPage.get());

		const double ssboPage = medianMs(renderer, slugScene(atlas.get(), false, page).get(), frames);
		const double gl3Page = medianMs(renderer, slugScene(atlas.get(), true, page).get(), frames);
		const double textPage = medianMs(renderer, osgTextScene.get(), frames);
		const double ssboAt = medianMs(renderer, slugScene(atlas.get(), false, at).get(), frames);
		const double gl3At = medianMs(renderer, slugScene(atlas.get(), true, at).get(), frames);
		const double emptyFrame = medianMs(renderer, new osg::Geode, frames);

		std::printf("slughorn_bench_gl_page: %dx%d, GL %.1f, %u hardware threads, build %s, median of %d frames\n",
			size, size, renderer.context()->glVersion(), std::thread::hardware_concurrency(), SLUGHORN_BUILD_TYPE, frames);
		std::printf("%-44s %10s %10s\n", "case", "ms/frame", "vs SSBO");
		std::printf("%-44s %10.2f %10s\n", "empty frame (clear + read back)", emptyFrame, "");
		std::printf("%-44s %10.2f %10.2f\n", "page 80x48 @20px/em, osgSlug SSBO", ssboPage, 1.0);
		std::printf("%-44s %10.2f %10.2f\n", "page 80x48 @20px/em, osgSlug GL3", gl3Page, gl3Page / ssboPage);
		std::printf("%-44s %10.2f %10.2f\n", "page 80x48 @20px/em, osgText (texture)", textPage, textPage / ssboPage);
		std::printf("%-44s %10.2f %10.2f\n", "'@' filling the view, osgSlug SSBO", ssboAt, 1.0);
		std::printf("%-44s %10.2f %10.2f\n", "'@' filling the view, osgSlug GL3", gl3At, gl3At / ssboAt);
		std::printf("(slughorn 1.x shader, same machine per DESIGN.md: page 29.8 ms, '@' 43.8 ms; osgText page 68.3 ms)\n");
	} catch(const std::exception& e) {
		std::fprintf(stderr, "slughorn_bench_gl_page: %s\n", e.what());

		return 1;
	}

	return 0;
}
