// Gradient spreads (pad, reflect, repeat) and two-circle radials against their definitions:
// spreadParameter() against its formula, gradientParameter() against a root search of
// |q - c(t)| = r(t) over the circles themselves, sampleGradient() against the pad ramp at the
// spread t, validation and the Canvas's two-circle form.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <slughorn/canvas.hpp>
#include <slughorn/composite_render.hpp>
#include <slughorn/gradient.hpp>

using namespace slughorn;
using namespace slughorn::literals;
using Spread = GradientInfo::Spread;

namespace {

const Color RED{1, 0, 0, 1}, BLUE{0, 0, 1, 1}, GREEN{0, 1, 0, 1};

GradientInfo twoCircle(double fx, double fy, double rho) {
	GradientInfo g;
	g.type = GradientInfo::Type::Radial;
	g.transform = Matrix{};
	g.innerRadius = cv(rho);
	g.focalX = cv(fx);
	g.focalY = cv(fy);
	g.stops = {{0_cv, RED}, {1_cv, BLUE}};
	return g;
}

// f(t) = |q - c(t)| - r(t) for the circles of `g` (GradientInfo: c(t) = F (1 - t), r(t) = rho + t (1 - rho)).
double onCircle(const GradientInfo& g, double qx, double qy, double t) {
	const double fx = g.focalX, fy = g.focalY, rho = g.innerRadius;

	return std::hypot(qx - fx * (1 - t), qy - fy * (1 - t)) - (rho + t * (1 - rho));
}

// The largest t in [lo, hi] with f(t) = 0 and r(t) >= 0, found by scanning for sign changes and
// bisecting (NaN when none): the definition, by brute force.
double largestCircle(const GradientInfo& g, double qx, double qy, double lo, double hi) {
	const int steps = 400000;
	const double rho = g.innerRadius;
	double best = std::nan("");
	double previous = onCircle(g, qx, qy, lo);

	for(int i = 1; i <= steps; i++) {
		const double b = lo + (hi - lo) * i / steps;
		const double fb = onCircle(g, qx, qy, b);

		if((previous <= 0) != (fb <= 0)) {
			double a = lo + (hi - lo) * (i - 1) / steps, x = b;

			for(int k = 0; k < 80; k++) {
				const double m = (a + x) / 2;

				((onCircle(g, qx, qy, a) <= 0) == (onCircle(g, qx, qy, m) <= 0) ? a : x) = m;
			}

			if(rho + a * (1 - rho) >= -1e-12) best = a;
		}

		previous = fb;
	}

	return best;
}

} // namespace

TEST(GradientModes, SpreadParameterFollowsItsDefinition) {
	for(double t : {-2.75, -1.25, -0.25, 0.0, 0.3, 1.0, 1.25, 2.0, 2.5, 3.75}) {
		const double period = t - 2 * std::floor(t / 2);

		EXPECT_DOUBLE_EQ(spreadParameter(Spread::Pad, t), std::clamp(t, 0.0, 1.0)) << t;
		EXPECT_DOUBLE_EQ(spreadParameter(Spread::Repeat, t), t - std::floor(t)) << t;
		EXPECT_DOUBLE_EQ(spreadParameter(Spread::Reflect, t), period > 1 ? 2 - period : period) << t;
	}

	// Values that show the shapes: mirrored periods, restarted periods.
	EXPECT_DOUBLE_EQ(spreadParameter(Spread::Reflect, 1.25), 0.75);
	EXPECT_DOUBLE_EQ(spreadParameter(Spread::Reflect, -0.25), 0.25);
	EXPECT_DOUBLE_EQ(spreadParameter(Spread::Reflect, 2.25), 0.25);
	EXPECT_DOUBLE_EQ(spreadParameter(Spread::Repeat, 1.25), 0.25);
	EXPECT_DOUBLE_EQ(spreadParameter(Spread::Repeat, -0.25), 0.75);

	// Infinities have no period to tell: pad takes an end, the others the first stop.
	const double inf = std::numeric_limits<double>::infinity();

	EXPECT_EQ(spreadParameter(Spread::Pad, inf), 1.0);
	EXPECT_EQ(spreadParameter(Spread::Pad, -inf), 0.0);
	EXPECT_EQ(spreadParameter(Spread::Repeat, inf), 0.0);
	EXPECT_EQ(spreadParameter(Spread::Reflect, -inf), 0.0);
	EXPECT_EQ(spreadParameter(Spread::Reflect, std::nan("")), 0.0);
}

TEST(GradientModes, TwoCircleParameterIsTheLargestCircleThroughThePoint) {
	std::mt19937 random(7);
	std::uniform_real_distribution<double> point(-3, 3);
	// Start circles inside the end circle (a cone-free gradient), touching it from inside (A = 0
	// exactly: the linear case), crossing it and outside it (a cone), a point on it, and a start
	// circle larger than the end circle.
	const GradientInfo gradients[] = {twoCircle(0.3, 0.2, 0), twoCircle(-0.5, 0.1, 0.2), twoCircle(0.5, 0, 0.5),
		twoCircle(1.6, -0.4, 0), twoCircle(2, 1, 0.5), twoCircle(0.2, 0, 1.5), twoCircle(0, -1, 0)};
	int painted = 0, unpainted = 0;

	for(const GradientInfo& g : gradients) {
		for(int i = 0; i < 40; i++) {
			const double qx = point(random), qy = point(random);
			const double t = render::gradientParameter(g, qx, qy);
			const double expected = largestCircle(g, qx, qy, -100, 100);

			if(std::isnan(expected)) {
				EXPECT_TRUE(std::isnan(t)) << g.focalX << " " << g.focalY << " " << g.innerRadius << " at " << qx << ", " << qy << ": " << t;
				unpainted++;
			} else {
				EXPECT_NEAR(t, expected, 1e-6) << g.focalX << " " << g.focalY << " " << g.innerRadius << " at " << qx << ", " << qy;
				// The point lies on that circle.
				EXPECT_NEAR(onCircle(g, qx, qy, t), 0, 1e-9);
				painted++;
			}
		}
	}

	// Both kinds of point were seen (the cones leave points on no circle).
	EXPECT_GT(painted, 200);
	EXPECT_GT(unpainted, 10);

	// Known values: the focal point itself is t = 0 for a point focus; the end circle t = 1.
	const GradientInfo focus = twoCircle(0.5, 0, 0);
	EXPECT_NEAR(render::gradientParameter(focus, 0.5, 0), 0, 1e-12);
	EXPECT_NEAR(render::gradientParameter(focus, -1, 0), 1, 1e-12);
	EXPECT_NEAR(render::gradientParameter(focus, 0, 1), 1, 1e-12);
	// Half way from the focus to the end circle along +x (0.5 to 1): t = 1 on it.
	EXPECT_NEAR(render::gradientParameter(focus, 1, 0), 1, 1e-12);
	EXPECT_NEAR(render::gradientParameter(focus, 0.75, 0), 0.5, 1e-12);
}

TEST(GradientModes, ConcentricRadialsKeepTheirFormula) {
	GradientInfo g = twoCircle(0, 0, 0.25);

	g.transform = buildRadialGradientMatrix(0.5_cv, 0.5_cv, 0.4_cv);

	for(double x : {0.1, 0.5, 0.62, 0.9})
		for(double y : {0.2, 0.5, 0.8}) {
			const double qx = double(g.transform.xx) * x + double(g.transform.x0), qy = double(g.transform.yy) * y + double(g.transform.y0);

			EXPECT_EQ(render::gradientParameter(g, x, y), (std::hypot(qx, qy) - 0.25) / 0.75) << x << " " << y;
		}
}

TEST(GradientModes, SampledColorsFollowTheSpread) {
	Atlas atlas(64);
	GradientInfo pad;

	pad.type = GradientInfo::Type::Linear;
	pad.transform = buildLinearGradientMatrix(0_cv, 0_cv, 1_cv, 0_cv);
	pad.stops = {{0_cv, RED}, {0.5_cv, GREEN}, {1_cv, BLUE}};

	GradientInfo reflect = pad, repeat = pad;

	reflect.spread = Spread::Reflect;
	repeat.spread = Spread::Repeat;

	const uint32_t padId = atlas.addGradient(pad), reflectId = atlas.addGradient(reflect), repeatId = atlas.addGradient(repeat);
	const uint32_t focalId = atlas.addGradient(twoCircle(1.6, 0, 0));

	atlas.build();

	const auto same = [](const Color& a, const Color& b) {
		return std::fabs(a.r - b.r) < 1e-6 && std::fabs(a.g - b.g) < 1e-6 && std::fabs(a.b - b.b) < 1e-6 && std::fabs(a.a - b.a) < 1e-6;
	};

	for(double x : {-1.7, -0.3, 0.1, 0.8, 1.2, 1.9, 2.6, 5.35}) {
		const Color reflected = render::sampleGradient(atlas, reflectId, x, 0.3);
		const Color repeated = render::sampleGradient(atlas, repeatId, x, 0.3);

		EXPECT_TRUE(same(reflected, render::sampleGradient(atlas, padId, spreadParameter(Spread::Reflect, x), 0.3))) << x;
		EXPECT_TRUE(same(repeated, render::sampleGradient(atlas, padId, spreadParameter(Spread::Repeat, x), 0.3))) << x;
	}

	// Beyond the end, pad keeps the last color; the others go on changing.
	EXPECT_TRUE(same(render::sampleGradient(atlas, padId, 1.25, 0), BLUE));
	EXPECT_FALSE(same(render::sampleGradient(atlas, reflectId, 1.25, 0), BLUE));
	EXPECT_TRUE(same(render::sampleGradient(atlas, reflectId, 1.5, 0), render::sampleGradient(atlas, padId, 0.5, 0)));
	EXPECT_TRUE(same(render::sampleGradient(atlas, repeatId, 1.5, 0), render::sampleGradient(atlas, padId, 0.5, 0)));
	EXPECT_NEAR(render::sampleGradient(atlas, repeatId, 1.5, 0).g, 1.0, 2.0 / 255);

	// A focus outside the end circle: a cone; behind the focus nothing is painted.
	EXPECT_TRUE(same(render::sampleGradient(atlas, focalId, 3, 0), Color{0, 0, 0, 0}));
	EXPECT_TRUE(same(render::sampleGradient(atlas, focalId, 0, 0), BLUE));
	EXPECT_FALSE(same(render::sampleGradient(atlas, focalId, 1.3, 0), Color{0, 0, 0, 0}));
}

TEST(GradientModes, ValidationNamesWhatIsWrong) {
	GradientInfo linear;

	linear.stops = {{0_cv, RED}, {1_cv, BLUE}};
	linear.transform = buildLinearGradientMatrix(0_cv, 0_cv, 1_cv, 0_cv);
	linear.focalX = 0.5_cv;
	EXPECT_EQ(validateGradient(linear), "a focal point belongs to radial gradients only");

	EXPECT_EQ(validateGradient(twoCircle(0, 0, 1)), "its start and end circles coincide");
	EXPECT_EQ(validateGradient(twoCircle(0.1, 0, 1)), "");
	EXPECT_EQ(validateGradient(twoCircle(0, 0, 1.5)), "");
	EXPECT_NE(validateGradient(twoCircle(2e4, 0, 0)).find("is not finite or beyond 10000 radii"), std::string::npos);
	EXPECT_NE(validateGradient(twoCircle(std::nan(""), 0, 0)).find("focal point (nan, 0)"), std::string::npos);
	EXPECT_NE(validateGradient(twoCircle(0, 0, -0.5)).find("innerRadius -0.5 is outside [0, 10000]"), std::string::npos);
}

TEST(GradientModes, CanvasTwoCircleRadials) {
	Atlas atlas(64);
	canvas::Canvas canvas(atlas);

	// Start circle (30, 20, 5), end circle (10, 20, 40): the focus 0.5 end radii to +x.
	const canvas::GradientHandle h = canvas.createRadialGradient(30_cv, 20_cv, 5_cv, 10_cv, 20_cv, 40_cv, {{0_cv, RED}, {1_cv, BLUE}}, Spread::Repeat);

	EXPECT_EQ(h.info.type, GradientInfo::Type::Radial);
	EXPECT_FLOAT_EQ(h.info.focalX, 0.5f);
	EXPECT_FLOAT_EQ(h.info.focalY, 0.0f);
	EXPECT_FLOAT_EQ(h.info.innerRadius, 0.125f);
	EXPECT_EQ(h.info.spread, Spread::Repeat);
	EXPECT_EQ(atlas.gradients().at(h.id - 1), h.info);
	// On the start circle t = 0, on the end circle t = 1, in the canvas's user space.
	EXPECT_NEAR(render::gradientParameter(h.info, 35, 20), 0, 1e-6);
	EXPECT_NEAR(render::gradientParameter(h.info, 10, 60), 1, 1e-6);

	// Through a scaling CTM the circles stay circles in user space.
	canvas.scale(2_cv, 2_cv);
	const canvas::GradientHandle scaled = canvas.createRadialGradient(30_cv, 20_cv, 5_cv, 10_cv, 20_cv, 40_cv, {{0_cv, RED}, {1_cv, BLUE}});
	EXPECT_NEAR(render::gradientParameter(scaled.info, 70, 40), 0, 1e-6);
	EXPECT_NEAR(render::gradientParameter(scaled.info, 20, 120), 1, 1e-6);

	// The spread reaches the other factories.
	EXPECT_EQ(canvas.createLinearGradient(0_cv, 0_cv, 1_cv, 0_cv, {{0_cv, RED}, {1_cv, BLUE}}, Spread::Reflect).info.spread, Spread::Reflect);
	EXPECT_EQ(canvas.createSweepGradient(0_cv, 0_cv, 0, 1, {{0_cv, RED}, {1_cv, BLUE}}, Spread::Repeat).info.spread, Spread::Repeat);

	try {
		canvas.createRadialGradient(10_cv, 20_cv, 40_cv, 10_cv, 20_cv, 40_cv, {{0_cv, RED}, {1_cv, BLUE}});
		FAIL() << "equal circles were accepted";
	} catch(const std::invalid_argument& e) {
		EXPECT_NE(std::string(e.what()).find("its start and end circles coincide"), std::string::npos) << e.what();
	}

	try {
		canvas.createRadialGradient(10_cv, 20_cv, -1_cv, 10_cv, 20_cv, 40_cv, {{0_cv, RED}, {1_cv, BLUE}});
		FAIL() << "a negative radius was accepted";
	} catch(const std::invalid_argument& e) {
		EXPECT_NE(std::string(e.what()).find("need r0 >= 0 and r1 > 0"), std::string::npos) << e.what();
	}
}
