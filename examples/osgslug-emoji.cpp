// Color glyphs: every glyph of the generated COLRv0 and COLRv1 test fonts (data/README.md lists
// their layers and paint graphs) in a grid, each one CompositeShape of flat and gradient layers.
//
//   osgslug-emoji [out.png] [--size N] [--window] [--cpu ref.png]

#include <cstdio>
#include <map>
#include <vector>

#include <slughorn/freetype_color.hpp>

#include "headless_view.hpp"

using namespace slughorn::literals;

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/emoji.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-emoji [out.png] [--size N] [--window] [--cpu ref.png]", defaults);

	if(!args) return 2;

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas;
		std::map<uint32_t, slughorn::CompositeShape> glyphs;

		// Each composite lands in `glyphs` under its codepoint, its layer shapes in the atlas.
		slughorn::freetype::loadEmojiFont(SLUGHORN_DATA_DIR "/SlughornTestCOLRv0.ttf", {0xE000, 0xE001}, *atlas, glyphs);
		slughorn::freetype::loadEmojiFont(SLUGHORN_DATA_DIR "/SlughornTestCOLRv1.ttf",
			{0xE100, 0xE101, 0xE102, 0xE103, 0xE104, 0xE105, 0xE106, 0xE107, 0xE108, 0xE109}, *atlas, glyphs);

		if(glyphs.size() != 12) throw std::runtime_error("expected 12 color glyphs from the test fonts, loaded " + std::to_string(glyphs.size()));

		// Four columns of 1.2 em cells, first row at the top: one composite of all their layers.
		slughorn::CompositeShape grid;
		int cell = 0;

		for(const auto& [codepoint, glyph] : glyphs) {
			const slughorn::CompositeShape at = example::placed(glyph, slughorn::cv(1.2 * (cell % 4)), slughorn::cv(-1.2 * (cell / 4)), 1_cv);

			grid.layers.insert(grid.layers.end(), at.layers.begin(), at.layers.end());
			cell++;
		}

		const osg::ref_ptr<osg::Node> scene = example::compositeScene(*atlas, grid);

		example::ViewOptions view;

		view.width = args->size;
		view.height = args->size * 3 / 4;
		example::present(scene.get(), view, *args);

		if(!args->cpuOut.empty()) example::writeCpuPNG(scene.get(), view, {{atlas.get(), &grid}}, args->cpuOut);
		std::printf("%zu color glyphs, %zu layers, %zu gradients\n", glyphs.size(), grid.layers.size(), atlas->gradients().size());
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-emoji: %s\n", e.what());

		return 1;
	}

	return 0;
}
