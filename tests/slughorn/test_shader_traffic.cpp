// The benches' CPU model of the shader's texture traffic (tests/bench/measure/shader_traffic):
// counts worked out by hand on a unit square, and its curves per pixel against the CPU
// renderer's (the same traversal) on curved shapes.

#include <gtest/gtest.h>

#include <algorithm>

#include <slughorn/atlas.hpp>
#include <slughorn/render.hpp>

#include "../bench/measure/shader_traffic.hpp"
#include "test_shapes.hpp"

using namespace slughorn;
using bench::Fetch;
using bench::FragmentMode;
using bench::ShaderTrafficModel;
using bench::Traffic;

namespace {

// What one evaluation is expected to cost, worked out by hand.
struct Expected {
	uint32_t slots = 0;
	uint32_t cells = 0;
	uint32_t headers = 0;
	uint32_t lists = 0;
	uint32_t curveTexels = 0;
	uint32_t curves = 0;
	uint32_t chain = 0;
};

void expectTraffic(const Traffic& t, const Expected& e) {
	EXPECT_EQ(t.fetches[std::size_t(Fetch::IndirectionSlot)], e.slots);
	EXPECT_EQ(t.fetches[std::size_t(Fetch::CellState)], e.cells);
	EXPECT_EQ(t.fetches[std::size_t(Fetch::BandHeader)], e.headers);
	EXPECT_EQ(t.fetches[std::size_t(Fetch::CurveList)], e.lists);
	EXPECT_EQ(t.fetches[std::size_t(Fetch::CurveTexel)], e.curveTexels);
	EXPECT_EQ(t.fetches[std::size_t(Fetch::GradientRamp)], 0u);
	EXPECT_EQ(t.curves, e.curves);
	EXPECT_EQ(t.chain, e.chain);
}

// The unit square as the only shape (local units = em), with the given band layout.
struct Square {
	Atlas atlas{64};
	const Shape* shape = nullptr;

	explicit Square(uint32_t bandsX, uint32_t bandsY, std::vector<slug_t> splitsX = {}) {
		Atlas::ShapeInfo info;

		info.curves = test::rectangle(0, 0, 1, 1);
		info.autoMetrics = false;
		info.numBandsX = bandsX;
		info.numBandsY = bandsY;
		info.splitsX = std::move(splitsX);
		atlas.addShape(Key("square"), info);
		atlas.build();
		shape = atlas.getShape(Key("square"));
	}
};

} // namespace

// One band per axis: each ray reads its header, one list texel and the two edges across it
// (the near edge evaluated, the far one fetched and found behind the ray). Chain: header ->
// list -> near edge -> far edge (fetched only because the near edge was not behind).
TEST(ShaderTraffic, OneBandPerAxisReadsHeaderListAndBothEdges) {
	const Square square(1, 1);

	ASSERT_FALSE(square.shape->bandCells);
	ASSERT_FALSE(square.shape->bandIndirectX);

	const ShaderTrafficModel model(square.atlas);

	expectTraffic(model.coverage(*square.shape, 0.5f, 0.5f, 10.0f, 10.0f), {.headers = 2, .lists = 2, .curveTexels = 8, .curves = 2, .chain = 4});

	// 0.2 px from the left edge, left of the split (RayWalk): the horizontal ray walks backwards
	// from the left edge, evaluates it, and stops at the right one, which starts 9.8 px ahead.
	// Forwards it would have evaluated both.
	expectTraffic(model.coverage(*square.shape, 0.02f, 0.5f, 10.0f, 10.0f), {.headers = 2, .lists = 2, .curveTexels = 8, .curves = 2, .chain = 4});
}

// 4 x 4 uniform bands: the inner cells are constant, so a sample whose half-pixel window stays in
// one reads one cell texel and nothing else; a window wider than a quarter band skips the table.
TEST(ShaderTraffic, ConstantCellReadsOneTexel) {
	const Square square(4, 4);

	ASSERT_TRUE(square.shape->bandCells);

	const ShaderTrafficModel model(square.atlas);

	expectTraffic(model.coverage(*square.shape, 0.375f, 0.375f, 100.0f, 100.0f), {.cells = 1, .chain = 1});

	// 4 px per unit: the window reaches half a band, so both lists are walked as with one band.
	expectTraffic(model.coverage(*square.shape, 0.375f, 0.375f, 4.0f, 4.0f), {.headers = 2, .lists = 2, .curveTexels = 8, .curves = 2, .chain = 4});

	// Text mode: the pixel's window in the constant cell answers for its four samples.
	expectTraffic(model.fragment(*square.shape, 0.375f, 0.375f, 100.0f, FragmentMode::Text), {.cells = 1, .chain = 1});

	// At 4 px per unit: two rows and two columns, each walking its band's two curves.
	expectTraffic(model.fragment(*square.shape, 0.375f, 0.375f, 4.0f, FragmentMode::Text), {.headers = 4, .lists = 4, .curveTexels = 16, .curves = 4, .chain = 4});
}

// Splits at 1/4 and 1/2 on x make that axis indirect (32 slots -> 3 bands): the band of a sample
// costs a slot fetch, on which the cell fetch waits (chain 2). A window across a slot boundary
// also compares the two slots' bands (two more fetches, same level).
TEST(ShaderTraffic, IndirectAxisAddsSlotFetchesBeforeTheCell) {
	const Square square(0, 4, {0.25f, 0.5f});

	ASSERT_TRUE(square.shape->bandIndirectX);
	ASSERT_FALSE(square.shape->bandIndirectY);
	ASSERT_TRUE(square.shape->bandCells);

	const ShaderTrafficModel model(square.atlas);

	// x = 0.39: slot 12.48, its window (+-0.16 slot) inside slot 12.
	expectTraffic(model.coverage(*square.shape, 0.39f, 0.375f, 100.0f, 100.0f), {.slots = 1, .cells = 1, .chain = 2});

	// x = 13/32: the window spans slots 12 and 13, both band 1.
	expectTraffic(model.coverage(*square.shape, 13.0f / 32.0f, 0.375f, 100.0f, 100.0f), {.slots = 3, .cells = 1, .chain = 2});
}

// A composite's fragments: the quad of a 10 px square (expand 0) dilated by 0.5625 px each side
// (in text mode too) covers the 12 x 12 pixel centers from 4.5 to 15.5 when placed at (5, 5).
TEST(ShaderTraffic, CompositeShadesTheDilatedQuad) {
	const Square square(1, 1);
	const ShaderTrafficModel model(square.atlas);
	CompositeShape composite;
	Layer layer;

	layer.key = Key("square");
	layer.scale = 10;
	layer.expand = 0;
	layer.transform = {5, 5, 0};
	composite.layers.push_back(layer);

	bench::SceneTraffic scene;

	model.addComposite(scene, composite, 0, 0, 64, 64, FragmentMode::Plain);
	EXPECT_EQ(scene.fragments, 144u);

	bench::SceneTraffic text;

	model.addComposite(text, composite, 0, 0, 64, 64, FragmentMode::Text);
	EXPECT_EQ(text.fragments, 144u);

	// Clipped by the viewport: 8 columns (4.5 .. 11.5) remain.
	bench::SceneTraffic clipped;

	model.addComposite(clipped, composite, 0, 0, 12, 64, FragmentMode::Plain);
	EXPECT_EQ(clipped.fragments, 8u * 12u);
}

// The model walks the same lists as the CPU renderer (which mirrors the shader): the same
// curves evaluated at every pixel of curved shapes with automatic bands and cells, for the two
// rays and for the exact area (a walk per band the pixel's rows overlap).
TEST(ShaderTraffic, CurvesEvaluatedMatchTheCpuRenderer) {
	Atlas atlas(256);
	const std::vector<std::pair<Key, Curves>> shapes = {{Key("ring"), test::joined(test::circle(0.5, 0.5, 0.45, 16), test::circle(0.5, 0.5, 0.3, 16, true))},
		{Key("rounded"), test::roundedRectangle(0.1, 0.2, 0.9, 0.7, 0.15)}, {Key("stroked"), test::strokedRoundedRect()}};

	for(const auto& [key, curves] : shapes) {
		Atlas::ShapeInfo info;

		info.curves = curves;
		atlas.addShape(key, info);
	}

	atlas.build();

	// The constant-cell exit is part of what is compared.
	ASSERT_TRUE(std::any_of(atlas.shapes().begin(), atlas.shapes().end(), [](const Shape& s) { return s.bandCells; }));

	const ShaderTrafficModel model(atlas);

	for(const auto& [key, curves] : shapes) {
		const render::Sampler sampler = render::decode(atlas, key);

		for(const slug_t ppu : {8.0f, 40.0f, 300.0f}) {
			uint64_t evaluated = 0;
			uint64_t evaluatedExact = 0;

			for(int row = 0; row < 50; row++) {
				for(int col = 0; col < 50; col++) {
					const slug_t x = cv((col + 0.5) / 50.0);
					const slug_t y = cv((row + 0.5) / 50.0);
					const uint32_t expected = sampler.renderLocalBanded(x, y, ppu).iters;
					const uint32_t expectedExact = sampler.renderLocalExact(x, y, ppu).iters;

					ASSERT_EQ(model.coverage(sampler.shape(), x, y, ppu, ppu).curves, expected) << key.str() << " at (" << x << ", " << y << "), " << ppu << " px/unit";
					ASSERT_EQ(model.fragment(sampler.shape(), x, y, ppu, FragmentMode::Exact).curves, expectedExact)
						<< key.str() << " exact at (" << x << ", " << y << "), " << ppu << " px/unit";
					evaluated += expected;
					evaluatedExact += expectedExact;
				}
			}

			EXPECT_GT(evaluated, 0u) << key.str();
			EXPECT_GT(evaluatedExact, 0u) << key.str();
		}
	}
}
