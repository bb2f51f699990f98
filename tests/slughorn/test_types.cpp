#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <slughorn/slughorn.hpp>

#include "test_shapes.hpp"

using namespace slughorn;
using namespace slughorn::literals;

TEST(Scalar, LiteralsAndCvAreSlugT) {
	static_assert(std::is_same_v<decltype(0.5_cv), slug_t>);
	static_assert(std::is_same_v<decltype(1_cv), slug_t>);
	static_assert(std::is_same_v<decltype(cv(4) / 16_cv), slug_t>);
	EXPECT_EQ(0.25_cv, cv(1) / 4_cv);
}

TEST(Matrix, ComposeApplyInvert) {
	const Matrix m = Matrix::translation(2, 3) * Matrix::rotation(cv(std::numbers::pi / 2)) * Matrix::scaling(2, 1);
	slug_t x = 0;
	slug_t y = 0;

	// (1, 0) -> scale (2, 0) -> rotate (0, 2) -> translate (2, 5)
	m.apply(1, 0, x, y);
	EXPECT_NEAR(x, 2, 1e-6);
	EXPECT_NEAR(y, 5, 1e-6);
	EXPECT_NEAR(m.determinant(), 2, 1e-6);

	const auto inv = m.inverse();

	ASSERT_TRUE(inv);
	inv->apply(x, y, x, y);
	EXPECT_NEAR(x, 1, 1e-6);
	EXPECT_NEAR(y, 0, 1e-6);
	EXPECT_FALSE(Matrix::scaling(0, 1).inverse());
	EXPECT_FALSE((Matrix{std::nanf(""), 0, 0, 1, 0, 0}).inverse());
}

TEST(Layer, DefaultsFromTheGuide) {
	const Layer layer;

	EXPECT_EQ(layer.key, Key(0));
	EXPECT_EQ(layer.color, (Color{1, 1, 1, 1}));
	EXPECT_EQ(layer.transform, Transform{});
	EXPECT_EQ(layer.scale, 1_cv);
	EXPECT_EQ(layer.effectId, 0u);
	EXPECT_EQ(layer.gradientId, 0u);
	EXPECT_EQ(layer.expand, 0.01_cv);
	EXPECT_TRUE(layer.visible);
}

TEST(Shape, ComputeQuadPlacesTheEmBox) {
	Shape shape;

	shape.bearingX = 0.1_cv;
	shape.bearingY = 0.7_cv;
	shape.width = 0.5_cv;
	shape.height = 0.8_cv;

	const Quad q = shape.computeQuad({10, 20, 0}, 2, 0.01_cv);

	EXPECT_FLOAT_EQ(q.x0, 10 + (0.1f - 0.01f) * 2);
	EXPECT_FLOAT_EQ(q.y0, 20 + (0.7f - 0.8f - 0.01f) * 2);
	EXPECT_FLOAT_EQ(q.x1, 10 + (0.6f + 0.01f) * 2);
	EXPECT_FLOAT_EQ(q.y1, 20 + (0.7f + 0.01f) * 2);
}

TEST(CompositeShape, LayerAccessAndErrors) {
	CompositeShape clock;

	clock.layers.push_back(Layer{.key = "hourHand"});
	clock.layers.push_back(Layer{.key = "minuteHand"});
	clock.layer("minuteHand").effectId = 2;

	EXPECT_EQ(clock[1].effectId, 2u);
	EXPECT_EQ(clock.size(), 2u);
	EXPECT_FALSE(clock.empty());

	try {
		(void)clock.layer("secondHand");
		FAIL();
	} catch(const std::out_of_range& e) {
		EXPECT_NE(std::string(e.what()).find("secondHand"), std::string::npos);
	}
}

TEST(CompositeShape, BoundingBoxUnionsVisibleLayers) {
	Atlas atlas(64);
	Atlas::ShapeInfo square;

	square.curves = test::rectangle(0, 0, 1, 1);
	atlas.addShape("sq", square);
	atlas.addShape("empty", {});

	CompositeShape cs;

	cs.layers.push_back(Layer{.key = "sq", .transform = {2, 3, 0}});
	cs.layers.push_back(Layer{.key = "sq", .transform = {5, 3, 0}, .scale = 2});
	cs.layers.push_back(Layer{.key = "sq", .transform = {100, 100, 0}, .visible = false});
	cs.layers.push_back(Layer{.key = "missing"});
	cs.layers.push_back(Layer{.key = "empty", .transform = {-50, -50, 0}});

	const auto box = cs.boundingBox(atlas);

	ASSERT_TRUE(box);
	EXPECT_EQ(*box, (Quad{2, 3, 7, 5}));
	EXPECT_FALSE(CompositeShape{}.boundingBox(atlas));
}

TEST(Gradient, LinearMatrixMapsEndpointsToZeroAndOne) {
	const Matrix m = buildLinearGradientMatrix(0.1_cv, 0.5_cv, 0.9_cv, 0.5_cv);
	slug_t t = 0;
	slug_t other = 0;

	m.apply(0.1_cv, 0.5_cv, t, other);
	EXPECT_NEAR(t, 0, 1e-6);
	m.apply(0.9_cv, 0.2_cv, t, other);
	EXPECT_NEAR(t, 1, 1e-6);
	m.apply(0.5_cv, 0.9_cv, t, other);
	EXPECT_NEAR(t, 0.5, 1e-6);
	EXPECT_THROW(buildLinearGradientMatrix(1, 1, 1, 1), std::invalid_argument);
}

TEST(Gradient, RadialAndSweepMatrices) {
	const Matrix radial = buildRadialGradientMatrix(0.5_cv, 0.5_cv, 0.4_cv);
	slug_t qx = 0;
	slug_t qy = 0;

	radial.apply(0.9_cv, 0.5_cv, qx, qy);
	EXPECT_NEAR(std::hypot(qx, qy), 1, 1e-6);
	EXPECT_THROW(buildRadialGradientMatrix(0, 0, 0), std::invalid_argument);

	// Full turn from -pi: the direction -x maps to +x, scale 1 (span 2 pi).
	const Matrix sweep = buildSweepGradientMatrix(0.5_cv, 0.5_cv, cv(-std::numbers::pi), cv(2 * std::numbers::pi));

	sweep.apply(0.0_cv, 0.5_cv, qx, qy);
	EXPECT_GT(qx, 0);
	EXPECT_NEAR(qy, 0, 1e-6);
	EXPECT_NEAR(std::sqrt(std::fabs(sweep.determinant())), 1, 1e-6);

	// A quarter span: t = angle * sqrt|det| / 2pi reaches 1 at a quarter turn.
	const Matrix quarter = buildSweepGradientMatrix(0, 0, 0, cv(std::numbers::pi / 2));

	quarter.apply(0, 1, qx, qy);
	EXPECT_NEAR(std::atan2(qy, qx) * std::sqrt(std::fabs(quarter.determinant())) / (2 * std::numbers::pi), 1, 1e-5);
	EXPECT_THROW(buildSweepGradientMatrix(0, 0, 0, 0), std::invalid_argument);
	EXPECT_THROW(buildSweepGradientMatrix(0, 0, 0, 7), std::invalid_argument);
}

TEST(Gradient, ValidationSaysWhatIsWrong) {
	GradientInfo g;

	EXPECT_EQ(validateGradient(g), "it has no stops");
	g.stops = {{1.5_cv, {}}};
	EXPECT_NE(validateGradient(g).find("t = 1.5"), std::string::npos);
	g.stops = {{0.5_cv, {2, 0, 0, 1}}};
	EXPECT_NE(validateGradient(g).find("color channel 2"), std::string::npos);
	g.stops = {{0.5_cv, {1, 0, 0, 1}}};
	g.transform = Matrix::scaling(0, 0);
	EXPECT_NE(validateGradient(g).find("singular"), std::string::npos);
	g.transform = {};
	EXPECT_EQ(validateGradient(g), "");
}
