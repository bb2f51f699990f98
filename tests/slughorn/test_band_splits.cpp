#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include <slughorn/render.hpp>
#include <slughorn/slughorn.hpp>
#if SLUGHORN_HAS_FREETYPE
#include <slughorn/freetype.hpp>
#endif

#include "curves_per_pixel.hpp"
#include "test_shapes.hpp"

using namespace slughorn;

namespace {

using Strategy = std::pair<std::vector<slug_t>, std::vector<slug_t>> (*)(const Curves&, uint32_t, uint32_t);

// The sampler of `curves` built with the splits `strategy` gives for n x n bands (n = 0: the
// atlas' automatic uniform bands).
render::Sampler placed(const Curves& curves, Strategy strategy, uint32_t n) {
	Atlas atlas(256);
	Atlas::ShapeInfo info;

	info.curves = curves;

	if(n > 0) std::tie(info.splitsX, info.splitsY) = strategy(curves, n, n);

	atlas.addShape("s", info);
	atlas.build();

	return render::decode(atlas, "s");
}

// Curves per pixel of `curves` so built.
test::CurvesPerPixel measure(const Curves& curves, Strategy strategy, uint32_t n) {
	return test::curvesPerPixel(placed(curves, strategy, n));
}

bool onSlots(const std::vector<slug_t>& splits) {
	for(std::size_t i = 0; i < splits.size(); i++) {
		const double slot = double(splits[i]) * Atlas::INDIRECTION_SIZE;

		if(slot != std::round(slot) || slot < 1 || slot > Atlas::INDIRECTION_SIZE - 1) return false;
		if(i > 0 && !(splits[i - 1] < splits[i])) return false;
	}

	return true;
}

} // namespace

TEST(CostSplits, AreSortedSlotsAndAtMostTheBandsAsked) {
	std::mt19937 rng(9);

	for(uint32_t n : {2u, 5u, 9u, 16u, 32u, 40u}) {
		const Curves curves = test::joined(test::randomContour(rng, 0.5, 0.5, 0.5, 30), test::circle(0.2, 0.8, 0.1, 8));
		const auto [sx, sy] = Atlas::computeCostSplits(curves, n, n);

		EXPECT_TRUE(onSlots(sx)) << n;
		EXPECT_TRUE(onSlots(sy)) << n;
		EXPECT_LE(sx.size() + 1, std::min(n, Atlas::INDIRECTION_SIZE));
		EXPECT_LE(sy.size() + 1, std::min(n, Atlas::INDIRECTION_SIZE));
		EXPECT_GT(sx.size(), 0u);
	}
}

TEST(CostSplits, NoSplitsWhereNoneCanHelp) {
	const Curves square = test::rectangle(0, 0, 1, 1);

	// One band asked, no curves, or a shape with no extent on an axis.
	EXPECT_EQ(Atlas::computeCostSplits(square, 1, 0), (std::pair<std::vector<slug_t>, std::vector<slug_t>>{}));
	EXPECT_TRUE(Atlas::computeCostSplits({}, 8, 8).first.empty());
	EXPECT_TRUE(Atlas::computeCostSplits({test::line(0, 0.5, 1, 0.5)}, 8, 8).second.empty());

	// A square's sides are lines parallel to one axis' bands: each ray meets only the two sides
	// across it, in every band, so more bands cannot lower the cost.
	const auto [sx, sy] = Atlas::computeCostSplits(square, 8, 8);

	EXPECT_TRUE(sx.empty());
	EXPECT_TRUE(sy.empty());
}

// The user guide's 10.5.1 stroked rounded rectangle: the cost-based placement finds the guide's
// hand-placed splits' work on its own and needs at least a quarter fewer curves per pixel than
// uniform bands of the same count. (It cannot reach zero curves in the empty center, as the
// guide hoped: each ray there still crosses the strokes on the far sides to know its winding.)
TEST(CostSplits, StrokedRoundedRectangleMatchesHandPlacement) {
	const Curves rect = test::strokedRoundedRect();
	const auto handPlaced = [](const Curves&, uint32_t, uint32_t) {
		const std::vector<slug_t> splits = {Atlas::SPLIT_01, Atlas::SPLIT_02, Atlas::SPLIT_03, Atlas::SPLIT_04, Atlas::SPLIT_28, Atlas::SPLIT_29,
			Atlas::SPLIT_30, Atlas::SPLIT_31};

		return std::pair{splits, splits};
	};
	const test::CurvesPerPixel automatic = measure(rect, nullptr, 0);
	const test::CurvesPerPixel uniform = measure(rect, &Atlas::computeUniformSplits, 9);
	const test::CurvesPerPixel adaptive = measure(rect, &Atlas::computeAdaptiveSplits, 9);
	const test::CurvesPerPixel manual = measure(rect, handPlaced, 9);
	const test::CurvesPerPixel cost = measure(rect, &Atlas::computeCostSplits, 9);

	std::cout << "[splits] stroked rounded rect, mean (worst) curves per pixel: automatic " << automatic.mean << " ("
		<< automatic.worst << "), uniform 9 " << uniform.mean << " (" << uniform.worst << "), adaptive 9 " << adaptive.mean
		<< " (" << adaptive.worst << "), hand-placed " << manual.mean << " (" << manual.worst << "), cost 9 " << cost.mean << " ("
		<< cost.worst << ")\n";

	EXPECT_LE(cost.mean, manual.mean);
	EXPECT_LE(cost.worst, manual.worst);
	EXPECT_LE(cost.mean, 0.75 * uniform.mean);
	EXPECT_LE(cost.mean, automatic.mean);
	EXPECT_LT(cost.mean, adaptive.mean);
}

// Random soups: the cost-based placement renders the pixels that evaluating every curve gives
// (as uniform placement does), and evaluates fewer curves in total than uniform placement with
// the same band counts.
TEST(CostSplits, SamePixelsFewerCurvesOnRandomShapes) {
	std::mt19937 rng(31);
	uint64_t costTotal = 0;
	uint64_t uniformTotal = 0;

	for(int i = 0; i < 20; i++) {
		const Curves curves = test::joined(test::randomContour(rng, 0.5, 0.5, 0.5, 8 + i * 3), test::randomContour(rng, 0.9, 0.2, 0.2, 5));
		const uint32_t n = 4 + uint32_t(i % 3) * 4;
		const render::Sampler cost = placed(curves, &Atlas::computeCostSplits, n);
		const render::Sampler uniform = placed(curves, &Atlas::computeUniformSplits, n);
		// One frame for all three (both shapes have the same em box), at a pixel size the cells
		// exceed, so constant cells, early exits and every curve all decide some pixels.
		const GridFrame frame = cost.fitFrame(96, 96);
		const render::Grid all = cost.renderFrame(frame, false);
		const render::Grid costPixels = cost.renderFrame(frame);
		const render::Grid uniformPixels = uniform.renderFrame(frame);

		ASSERT_EQ(uniform.fitFrame(96, 96).left, frame.left);

		for(std::size_t p = 0; p < all.pixels.size(); p++) {
			// Banded and all-curve sums differ only in their order of addition.
			ASSERT_NEAR(costPixels.pixels[p], all.pixels[p], 2e-5) << "shape " << i << ", pixel " << p;
			ASSERT_NEAR(uniformPixels.pixels[p], all.pixels[p], 2e-5) << "shape " << i << ", pixel " << p;
		}

		costTotal += test::curvesPerPixel(cost).total;
		uniformTotal += test::curvesPerPixel(uniform).total;
	}

	std::cout << "[splits] random shapes: cost / uniform curves evaluated = " << double(costTotal) / double(uniformTotal) << "\n";
	EXPECT_LT(costTotal, uniformTotal);
}

#if SLUGHORN_HAS_FREETYPE
// Printable ASCII of DejaVu Sans: fewer curves per pixel in total than uniform and adaptive
// placement with the same band counts.
TEST(CostSplits, DejaVuAsciiFewerCurvesThanUniformAndAdaptive) {
	Atlas font;

	freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", font);

	for(uint32_t n : {4u, 8u}) {
		uint64_t totals[3] = {0, 0, 0};
		const Strategy strategies[3] = {&Atlas::computeUniformSplits, &Atlas::computeAdaptiveSplits, &Atlas::computeCostSplits};

		for(const Shape& glyph : font.shapes()) {
			if(glyph.curves.empty()) continue;

			for(int s = 0; s < 3; s++) totals[s] += measure(glyph.curves, strategies[s], n).total;
		}

		std::cout << "[splits] DejaVu ASCII " << n << "x" << n << " bands, curves evaluated: uniform " << totals[0]
			<< ", adaptive " << totals[1] << ", cost " << totals[2] << "\n";
		EXPECT_LT(totals[2], totals[0]) << n;
		EXPECT_LT(totals[2], totals[1]) << n;
	}
}
#endif
