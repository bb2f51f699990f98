// The exact-area quality mode of the CPU renderer (render::Quality::Exact): against exact
// coverage, against the rays it is meant to beat, its band sum against the sum over every curve,
// and the shapes that get the rays instead.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <slughorn/exact_coverage.hpp>
#include <slughorn/render.hpp>
#include <slughorn/slughorn.hpp>
#if SLUGHORN_HAS_FREETYPE
#include <slughorn/freetype.hpp>
#endif

#include "coverage_check.hpp"
#include "test_shapes.hpp"

using namespace slughorn;
using namespace slughorn::literals;

namespace {

using render::Quality;

// The shape's box with a 2-pixel margin at `ppem`, the grid shifted by a fraction of a pixel so
// that edges do not line up with pixel sides by accident (the accuracy bench's frame).
GridFrame frameFor(const Curves& curves, double ppem) {
	const CurveExtent e = exactExtent(curves);
	const auto pixels = [&](double extent) { return uint32_t(std::ceil(extent * ppem + 4)); };

	return {e.minX - (2 + 0.37) / ppem, e.maxY + (2 + 0.21) / ppem, ppem, pixels(e.maxX - e.minX), pixels(e.maxY - e.minY)};
}

std::unique_ptr<Atlas> oneShape(const Curves& curves, FillRule rule, std::vector<slug_t> splitsX = {}, std::vector<slug_t> splitsY = {}) {
	auto atlas = std::make_unique<Atlas>(256);
	Atlas::ShapeInfo info;

	info.curves = curves;
	info.autoMetrics = false;
	info.fillRule = rule;
	info.splitsX = std::move(splitsX);
	info.splitsY = std::move(splitsY);
	atlas->addShape("s", info);
	atlas->build();

	return atlas;
}

#if SLUGHORN_HAS_FREETYPE
// Both qualities over DejaVu Sans printable ASCII at `ppem` against exact coverage.
struct AsciiErrors {
	test::ErrorStats exact;
	test::ErrorStats rays;
};

AsciiErrors asciiErrors(const Atlas& font, double ppem, std::size_t every = 1) {
	AsciiErrors errors;
	std::size_t i = 0;

	for(const Shape& glyph : font.shapes()) {
		if(glyph.curves.empty() || i++ % every != 0) continue;

		const GridFrame frame = frameFor(glyph.curves, ppem);
		const std::vector<double> exact = exact::coverage(glyph.curves, frame, glyph.fillRule);
		const render::Sampler sampler = render::decode(font, glyph.key);

		test::accumulate(errors.exact, test::compare(sampler.renderFrame(frame, true, Quality::Exact), exact));
		test::accumulate(errors.rays, test::compare(sampler.renderFrame(frame), exact));
	}

	return errors;
}

const Atlas& asciiFont() {
	static const std::unique_ptr<Atlas> font = [] {
		auto atlas = std::make_unique<Atlas>();

		freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", *atlas);
		atlas->build();

		return atlas;
	}();

	return *font;
}

// Mean, RMS and largest error about 20 % above the figures measured when they were set (what is
// left is the float rounding of the curve points and roots, 3e-8 to 6e-8 mean, 1e-6 to 1e-5
// worst); the rays' mean error is over 1000 times larger at every size.
TEST(ExactArea, DejaVuAsciiWithinBoundsAndFarCloserThanTheRays) {
	struct Size {
		double ppem;
		std::size_t every;
		test::ErrorBounds bounds;
		double max;
	};

	for(const Size& size : {Size{16, 1, {3.8e-8, 1.0e-7}, 9e-7}, Size{32, 1, {5.5e-8, 1.75e-7}, 2.2e-6}, Size{64, 1, {7.0e-8, 2.9e-7}, 5e-6},
			Size{256, 8, {8.0e-8, 6.0e-7}, 1.6e-5}}) {
		const AsciiErrors e = asciiErrors(asciiFont(), size.ppem, size.every);
		const std::string name = "DejaVu ASCII at " + std::to_string(int(size.ppem)) + " px/em";

		test::report(("exact " + name).c_str(), e.exact);
		test::report(("rays  " + name).c_str(), e.rays);
		test::expectWithin(e.exact, size.bounds, "exact " + name);
		EXPECT_LT(e.exact.max, size.max) << name;
		EXPECT_LT(e.exact.meanAbs * 1000, e.rays.meanAbs) << name;
	}
}
#endif

// Summed band by band (runs of slots of one band, walked either way) the area is the sum over
// every curve: on random contours with many bands, uniform and through indirection tables, at
// sizes where a pixel spans several bands and where a band spans many pixels.
TEST(ExactArea, BandSumEqualsTheSumOverEveryCurve) {
	std::mt19937 rng(7);
	double worst = 0;
	std::size_t pixels = 0;

	for(int shape = 0; shape < 12; shape++) {
		Curves curves = test::randomContour(rng, 0.5, 0.5, 0.45, 5 + shape);
		std::vector<slug_t> splitsY;
		std::vector<slug_t> splitsX;

		// Uneven splits need the indirection tables; every third shape keeps the automatic bands.
		if(shape % 3 != 0)
			for(slug_t s : {0.13_cv, 0.31_cv, 0.34_cv, 0.5_cv, 0.72_cv, 0.9_cv}) splitsY.push_back(s), splitsX.push_back(1_cv - s);

		const auto atlas = oneShape(curves, FillRule::NonZero, splitsX, splitsY);
		const render::Sampler sampler = render::decode(*atlas, "s");

		if(sampler.shape().windingOverlaps) continue;

		for(double ppem : {3.0, 11.0, 40.0, 300.0}) {
			const GridFrame frame = frameFor(curves, ppem);
			const render::Grid banded = sampler.renderFrame(frame, true, Quality::Exact);
			const render::Grid all = sampler.renderFrame(frame, false, Quality::Exact);

			for(std::size_t i = 0; i < banded.pixels.size(); i++) worst = std::max(worst, double(std::fabs(banded.pixels[i] - all.pixels[i])));

			pixels += banded.pixels.size();
		}
	}

	std::cout << "[exact area] band sum vs every curve: " << pixels << " pixels, worst difference " << worst << "\n";
	EXPECT_GT(pixels, 10000u);
	EXPECT_LT(worst, 1e-5);
}

// A shape whose windings overlap gets the rays (the summed area would count the overlap twice),
// pixel for pixel; one without, under the even-odd rule, is integrated exactly.
TEST(ExactArea, OverlappingWindingsGetTheRaysAndSimpleEvenOddIsExact) {
	const Curves overlapping = test::joined(test::rectangle(0, 0, 0.6, 0.6), test::rectangle(0.3, 0.3, 0.9, 0.9));
	const auto twice = oneShape(overlapping, FillRule::NonZero);
	const render::Sampler overlapSampler = render::decode(*twice, "s");
	const GridFrame frame = frameFor(overlapping, 37.3);

	ASSERT_TRUE(overlapSampler.shape().windingOverlaps);
	EXPECT_EQ(overlapSampler.renderFrame(frame, true, Quality::Exact).pixels, overlapSampler.renderFrame(frame).pixels);

	// A ring: the inner circle runs the other way, so every region has winding 0 or 1.
	const Curves ring = test::joined(test::circle(0.5, 0.5, 0.45, 16), test::circle(0.5, 0.5, 0.2, 12, true));
	const auto evenOdd = oneShape(ring, FillRule::EvenOdd);
	const render::Sampler ringSampler = render::decode(*evenOdd, "s");
	const GridFrame ringFrame = frameFor(ring, 29.7);

	ASSERT_FALSE(ringSampler.shape().windingOverlaps);

	const test::ErrorStats s = test::compare(ringSampler.renderFrame(ringFrame, true, Quality::Exact), exact::coverage(ring, ringFrame, FillRule::EvenOdd));

	test::report("exact even-odd ring", s);
	EXPECT_LT(s.max, 1e-4);
}

// One pixel by hand: a unit square's corner in a pixel, and a pixel wholly inside or outside.
TEST(ExactArea, KnownPixelAreas) {
	const Curves square = test::rectangle(0, 0, 1, 1);
	const auto atlas = oneShape(square, FillRule::NonZero);
	const render::Sampler sampler = render::decode(*atlas, "s");

	// Pixels of 0.1 em: centered on the corner (a quarter), 0.03 em inside both sides (0.08 x
	// 0.08 = 0.64 covered), on an edge (half), inside, outside.
	EXPECT_NEAR(sampler.renderSampleExact(0, 0, 10).fill, 0.25, 1e-6);
	EXPECT_NEAR(sampler.renderSampleExact(0.03_cv, 0.03_cv, 10).fill, 0.64, 1e-5);
	EXPECT_NEAR(sampler.renderSampleExact(0.5_cv, 1, 10).fill, 0.5, 1e-6);
	EXPECT_NEAR(sampler.renderSampleExact(0.5_cv, 0.5_cv, 10).fill, 1.0, 1e-6);
	EXPECT_EQ(sampler.renderSampleExact(1.2_cv, 0.5_cv, 10).fill, 0);
}

} // namespace
