// Backward ray walks (slughorn/ray_walk.hpp): the splits and spans derived from a shape's
// curves, the same coverage whichever way a ray walks, and fewer curves walked per pixel.

#include <gtest/gtest.h>

#include <iostream>
#include <limits>

#include <slughorn/freetype.hpp>
#include <slughorn/ray_walk.hpp>
#include <slughorn/render.hpp>

#include "curves_per_pixel.hpp"
#include "test_shapes.hpp"

using namespace slughorn;

namespace {

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
constexpr slug_t LOWEST = std::numeric_limits<slug_t>::lowest();

} // namespace

TEST(RayWalk, SplitsBalanceTheWalksAndSpansAreTheLongestCurve) {
	// A triangle with a horizontal base: the base is in no horizontal list, so spanX is the
	// slanted sides' extent along x (3), not the base's. Horizontal reaches 3 and 4: from x in
	// [1, 3] both walks pass both sides (below, a backward walk passes one; above, a forward
	// one): the middle of the tie. Vertical reaches 0 (the base) and 1, 1 with span 1: a backward
	// walk passes all three from any y >= 0, so y rays go forward.
	const Curves triangle = test::polygon({0, 0, 4, 0, 3, 1});
	const RayWalk walk = rayWalk(triangle.data(), triangle.size());

	EXPECT_NEAR(walk.splitX, 2.0f, 1e-6f);
	EXPECT_NEAR(walk.splitY, 0.0f, 1e-6f);
	EXPECT_FLOAT_EQ(walk.spanX, 3.0f);
	EXPECT_FLOAT_EQ(walk.spanY, 1.0f);
}

TEST(RayWalk, OpenOutlinesWalkForward) {
	Curves open = test::polygon({0, 0, 4, 0, 3, 1});

	open.pop_back();

	const RayWalk walk = rayWalk(open.data(), open.size());

	EXPECT_EQ(walk.splitX, LOWEST);
	EXPECT_EQ(walk.splitY, LOWEST);
	EXPECT_EQ(rayWalk(nullptr, 0), RayWalk{});
}

TEST(RayWalk, TheAtlasWalkIsTheSamplersWalk) {
	Atlas atlas(256);

	freetype::loadAsciiFont(FONT, atlas);
	atlas.build();

	std::size_t backward = 0;

	for(const Shape& shape : atlas.shapes()) {
		if(shape.empty()) continue;

		const render::Sampler sampler = render::decode(atlas, shape.key);

		EXPECT_EQ(rayWalk(shape, atlas.getCurveTextureData(), atlas.getBandTextureData()), sampler.walk()) << shape.key.str();

		if(sampler.walk().splitX != LOWEST) backward++;
	}

	// Font outlines are closed: every glyph walks backwards where that is shorter.
	EXPECT_EQ(backward, atlas.shapes().size() - 1);  // all but the space
}

// Font glyphs at text and display sizes, on both sides of the splits and in the fringe: the
// banded coverage (rays walking either way) equals the coverage of every curve walked forward,
// and walks fewer curves than forward walks did.
TEST(RayWalk, BothDirectionsGiveTheSameCoverage) {
	Atlas atlas(256);

	freetype::loadAsciiFont(FONT, atlas);
	atlas.build();

	for(const slug_t ppem : {20.0f, 64.0f}) {
		uint64_t samples = 0;
		uint64_t walked = 0;

		for(const Shape& shape : atlas.shapes()) {
			if(shape.empty()) continue;

			const render::Sampler sampler = render::decode(atlas, shape.key);
			const GridFrame frame = sampler.fitFrame(uint32_t(shape.width * ppem) + 2, uint32_t(shape.height * ppem) + 2);

			for(uint32_t row = 0; row < frame.height; row++) {
				for(uint32_t col = 0; col < frame.width; col++) {
					const slug_t x = cv(frame.left + (col + 0.5) / frame.pixelsPerEm);
					const slug_t y = cv(frame.top - (row + 0.5) / frame.pixelsPerEm);
					const render::Sample all = sampler.renderSample(x, y, cv(frame.pixelsPerEm));
					const render::Sample banded = sampler.renderSampleBanded(x, y, cv(frame.pixelsPerEm));

					ASSERT_NEAR(all.fill, banded.fill, 2e-5) << shape.key.str() << " at " << x << ", " << y;
					ASSERT_NEAR(all.xcov, banded.xcov, 2e-5);
					ASSERT_NEAR(all.ycov, banded.ycov, 2e-5);
					samples++;
					walked += banded.iters;
				}
			}
		}

		const double perPixel = double(walked) / double(samples);

		std::cout << "[ray walk] " << ppem << " px/em: " << samples << " samples, " << perPixel << " curves walked per pixel\n";
		// Measured 3.473 and 3.346 (4.520 and 4.352 with every ray walking forward).
		EXPECT_LT(perPixel, ppem == 20.0f ? 3.52 : 3.39);
	}
}
