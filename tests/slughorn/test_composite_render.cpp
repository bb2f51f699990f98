// The CPU color renderer (composite_render.hpp): gradient parameters against gradient.hpp's
// formulas, ramp sampling against the stops, and layer placement/compositing against exact
// coverage.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <slughorn/composite_render.hpp>
#include <slughorn/exact_coverage.hpp>
#include <slughorn/render.hpp>
#include <slughorn/slughorn.hpp>

#include "test_shapes.hpp"

using namespace slughorn;
using namespace slughorn::literals;

namespace {

const Color RED{1, 0, 0, 1}, BLUE{0, 0, 1, 1};

GradientInfo gradient(GradientInfo::Type type, const Matrix& transform, slug_t innerRadius = 0) {
	GradientInfo g;
	g.type = type;
	g.transform = transform;
	g.innerRadius = innerRadius;
	g.stops = {{0_cv, RED}, {1_cv, BLUE}};
	return g;
}

TEST(CompositeRender, GradientParameterOfEachType) {
	const GradientInfo linear = gradient(GradientInfo::Type::Linear, buildLinearGradientMatrix(0.1_cv, 0.5_cv, 0.9_cv, 0.5_cv));
	EXPECT_NEAR(render::gradientParameter(linear, 0.1, 0.2), 0.0, 1e-6);
	EXPECT_NEAR(render::gradientParameter(linear, 0.5, 0.9), 0.5, 1e-6);
	EXPECT_NEAR(render::gradientParameter(linear, 1.3, 0.5), 1.5, 1e-6);

	// A ring: t = 0 on the inner circle (0.1 = 0.25 * 0.4), 1 on the outer one.
	const GradientInfo radial = gradient(GradientInfo::Type::Radial, buildRadialGradientMatrix(0.5_cv, 0.5_cv, 0.4_cv), 0.25_cv);
	EXPECT_NEAR(render::gradientParameter(radial, 0.6, 0.5), 0.0, 1e-6);
	EXPECT_NEAR(render::gradientParameter(radial, 0.5, 0.9), 1.0, 1e-6);
	EXPECT_NEAR(render::gradientParameter(radial, 0.5, 0.25), (0.25 / 0.4 - 0.25) / 0.75, 1e-6);

	// Half a turn counter-clockwise from +y.
	const GradientInfo sweep = gradient(GradientInfo::Type::Sweep,
		buildSweepGradientMatrix(0_cv, 0_cv, cv(std::numbers::pi / 2), cv(std::numbers::pi)));
	EXPECT_NEAR(render::gradientParameter(sweep, -1.0, 1.0), 0.25, 1e-6);
	EXPECT_NEAR(render::gradientParameter(sweep, -1.0, 0.0), 0.5, 1e-6);
	EXPECT_NEAR(render::gradientParameter(sweep, -1.0, -1.0), 0.75, 1e-6);
	// Past the span (before it is clamped).
	EXPECT_NEAR(render::gradientParameter(sweep, 1.0, 0.0), 1.5, 1e-6);
}

TEST(CompositeRender, SampleGradientFollowsTheStopsAndChecksItsArguments) {
	Atlas atlas(64);
	const uint32_t id = atlas.addGradient(gradient(GradientInfo::Type::Linear, buildLinearGradientMatrix(0_cv, 0_cv, 1_cv, 0_cv)));

	EXPECT_THROW(render::sampleGradient(atlas, id, 0, 0), std::logic_error);

	atlas.build();

	for(const double x : {-0.5, 0.0, 0.3, 0.5, 1.0, 2.0}) {
		const Color c = render::sampleGradient(atlas, id, x, 0.7);
		const double t = std::clamp(x, 0.0, 1.0);

		EXPECT_NEAR(c.r, 1 - t, 1.0 / 255) << x;
		EXPECT_NEAR(c.b, t, 1.0 / 255) << x;
		EXPECT_EQ(c.a, 1_cv) << x;
	}

	try {
		render::sampleGradient(atlas, 2, 0, 0);
		FAIL() << "no exception";
	} catch(const std::out_of_range& e) {
		EXPECT_STREQ(e.what(), "render::sampleGradient: no gradient 2 in the atlas");
	}
}

// Two layers of one rectangle: one placed and scaled, with a half-transparent flat color; one
// hidden. Against exact coverage of the placed rectangle.
TEST(CompositeRender, LayersArePlacedScaledAndComposited) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;
	info.curves = test::rectangle(0, 0, 0.5, 0.25);
	info.autoMetrics = false;
	atlas.addShape("bar", info);
	atlas.build();

	CompositeShape composite;
	Layer placed;
	placed.key = "bar";
	placed.color = {0, 1, 0, 0.5_cv};
	placed.transform = {3, 2, 0};
	placed.scale = 4;
	Layer hidden = placed;
	hidden.color = RED;
	hidden.visible = false;
	composite.layers = {placed, hidden};

	const GridFrame frame{2.5, 4.0, 16, 48, 48};
	const render::ColorGrid image = render::renderComposite(atlas, composite, frame);
	const std::vector<double> exact = exact::coverage(test::rectangle(3, 2, 5, 3), frame);
	double worst = 0;

	ASSERT_EQ(image.pixels.size(), exact.size());

	for(std::size_t i = 0; i < exact.size(); i++) {
		const Color& c = image.pixels[i];

		EXPECT_EQ(c.r, 0);
		EXPECT_EQ(c.b, 0);
		EXPECT_FLOAT_EQ(c.g, c.a);
		worst = std::max(worst, std::fabs(double(c.a) - 0.5 * exact[i]));
	}

	// Straight edges: the coverage is exact but for float rounding.
	EXPECT_LT(worst, 1e-3);
}

// Each layer is evaluated only over the pixels its frame square reaches: the result must be the
// one every pixel of the grid gives, for glyphs placed inside, across the edges and outside the
// grid, at sizes from a few pixels to larger than the grid, with curves and an oblique edge.
TEST(CompositeRender, OnlyTheLayersReachIsEvaluatedWithTheSamePixels) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;
	info.curves = test::circle(0.4, 0.3, 0.25, 9);
	info.autoMetrics = false;
	atlas.addShape("dot", info);
	info.curves = {test::line(0, 0, 0.9, 0.1), test::line(0.9, 0.1, 0.2, 0.8), test::line(0.2, 0.8, 0, 0)};
	atlas.addShape("wedge", info);
	atlas.build();

	const GridFrame frame{-1.0, 3.0, 12, 40, 36};
	std::size_t drawn = 0;

	for(const char* key : {"dot", "wedge"}) {
		for(const auto& [x, y, scale] : {std::tuple{0.5, 1.0, 1.0}, {-1.3, 2.6, 0.8}, {1.9, -0.1, 1.5}, {0.1, 0.4, 0.15}, {-2.0, 4.0, 6.0},
				std::tuple{5.0, 5.0, 1.0}}) {
			CompositeShape composite;
			Layer layer;

			layer.key = key;
			layer.color = {0.2_cv, 0.6_cv, 1, 0.8_cv};
			layer.transform = {cv(x), cv(y), 0};
			layer.scale = cv(scale);
			composite.layers = {layer};

			const render::ColorGrid image = render::renderComposite(atlas, composite, frame);
			const render::Sampler sampler = render::decode(atlas, layer.key);

			for(uint32_t row = 0; row < frame.height; row++) {
				for(uint32_t col = 0; col < frame.width; col++) {
					const double emX = (frame.left + (col + 0.5) / frame.pixelsPerEm - double(layer.transform.x)) / double(layer.scale);
					const double emY = (frame.top - (row + 0.5) / frame.pixelsPerEm - double(layer.transform.y)) / double(layer.scale);
					const slug_t coverage = sampler.renderSampleBanded(cv(emX), cv(emY), cv(frame.pixelsPerEm * double(layer.scale))).fill;
					const slug_t alpha = coverage > 0 ? coverage * layer.color.a : 0;

					ASSERT_EQ(image.at(row, col).a, alpha) << key << " at " << x << ", " << y << " x " << scale << ", pixel " << row << ", " << col;
					drawn += alpha > 0;
				}
			}
		}
	}

	EXPECT_GT(drawn, 150u); // 209 drawn pixels: the placements are not all off the grid
}

// A gradient layer: ramp color times coverage times color.a, over a flat layer below.
TEST(CompositeRender, GradientLayerOverFlatLayer) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;
	info.curves = test::rectangle(0, 0, 1, 1);
	info.autoMetrics = false;
	atlas.addShape("square", info);

	CompositeShape composite;
	Layer below;
	below.key = "square";
	below.color = RED;
	Layer above = below;
	above.gradientId = atlas.addGradient(gradient(GradientInfo::Type::Linear, buildLinearGradientMatrix(0_cv, 0_cv, 1_cv, 0_cv)));
	above.color.a = 0.5_cv;
	composite.layers = {below, above};
	atlas.build();

	const GridFrame frame{0, 1, 8, 8, 8};
	const render::ColorGrid image = render::renderComposite(atlas, composite, frame);

	for(uint32_t col = 0; col < 8; col++) {
		const double t = (col + 0.5) / 8;
		const Color& c = image.at(4, col);

		// Half of (1 - t, 0, t) over red.
		EXPECT_NEAR(c.r, 0.5 * (1 - t) + 0.5, 2.0 / 255) << col;
		EXPECT_NEAR(c.b, 0.5 * t, 2.0 / 255) << col;
		EXPECT_NEAR(c.a, 1.0, 1e-6) << col;
	}
}

} // namespace
