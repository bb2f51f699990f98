// Paints through slughorn::svg: linear and radial gradients against their definitions
// (gradientUnits, gradientTransform, href inheritance, stops, fr, focal points, spreadMethod), and strokes through the
// Canvas stroker against the exact offset geometry (widths, caps, joins, miter limit, dashes,
// non-uniform transforms).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include <slughorn/composite_render.hpp>
#include <slughorn/exact_coverage.hpp>
#include <slughorn/path.hpp>

#include "svg_document.hpp"

using namespace slughorn;
using slughorn::test::importBody;
using slughorn::test::warned;

namespace {

constexpr double PI = std::numbers::pi;

// The gradient parameter of layer 0 at user point (x, y) of the 100 x 100 test box.
double parameterAt(const slughorn::test::ImportedSvg& svg, double x, double y) {
	const Layer& layer = svg.composite().layers.at(0);

	EXPECT_NE(layer.gradientId, 0u);

	const GradientInfo& g = svg.atlas.gradients().at(layer.gradientId - 1);

	return render::gradientParameter(g, x / 100 - layer.transform.x, 1 - y / 100 - layer.transform.y);
}

const std::string STOPS = "<stop offset=\"0\" stop-color=\"red\"/><stop offset=\"1\" stop-color=\"blue\"/>";

// The 100 x 100 test box filled by a userSpaceOnUse radial gradient of STOPS with `geometry`.
slughorn::test::ImportedSvg userRadial(const std::string& geometry) {
	return importBody("<radialGradient id=\"g\" gradientUnits=\"userSpaceOnUse\" " + geometry + ">" + STOPS +
		"</radialGradient><rect width=\"100\" height=\"100\" fill=\"url(#g)\"/>");
}

// The em^2 area the strokes of `element` cover (its only layer), in user units^2.
double strokeArea(const std::string& element) {
	const auto svg = importBody(element);

	EXPECT_EQ(svg.composite().size(), 1u) << element;

	return svg.composite().empty() ? 0.0 : std::fabs(exact::signedArea(svg.layerCurves(0))) * 1e4;
}

double strokeAreaCoverage(const std::string& element, uint32_t pixelsPerEm = 200) {
	// Where outline pieces overlap (inner sides of joins) signed areas count twice: integrate the
	// nonzero coverage instead (exact per pixel; supersampled only where pieces overlap).
	const auto svg = importBody(element);
	GridFrame frame;
	frame.left = 0;
	frame.top = 1;
	frame.pixelsPerEm = pixelsPerEm;
	frame.width = pixelsPerEm;
	frame.height = pixelsPerEm;

	double sum = 0;

	for(double c : exact::coverage(svg.layerCurves(0), frame)) sum += c;

	// Pixels to user units^2 (1 em = 100 user units).
	return sum * 1e4 / (double(pixelsPerEm) * pixelsPerEm);
}

} // namespace

TEST(SvgPaint, LinearGradientsFollowTheirDefinition) {
	// objectBoundingBox (the default): x1 = 0 .. x2 = 1 spans the rect's box, 10 .. 90.
	const auto bbox = importBody("<linearGradient id=\"g\">" + STOPS + "</linearGradient><rect x=\"10\" y=\"10\" width=\"80\" height=\"40\" fill=\"url(#g)\"/>");

	for(double x : {10.0, 30.0, 50.0, 90.0}) EXPECT_NEAR(parameterAt(bbox, x, 20), (x - 10) / 80, 1e-5) << x;

	EXPECT_EQ(bbox.atlas.gradients().at(bbox.composite()[0].gradientId - 1).stops,
		(std::vector<GradientStop>{{0, {1, 0, 0, 1}}, {1, {0, 0, 1, 1}}}));

	// userSpaceOnUse with a gradientTransform: rotate(90 50 50) turns the x axis into y.
	const auto user = importBody("<linearGradient id=\"g\" gradientUnits=\"userSpaceOnUse\" x1=\"0\" x2=\"100\" "
								 "gradientTransform=\"rotate(90 50 50)\">" + STOPS + "</linearGradient>"
								 "<rect width=\"100\" height=\"100\" fill=\"url(#g)\"/>");

	for(double y : {0.0, 25.0, 80.0}) EXPECT_NEAR(parameterAt(user, 37, y), y / 100, 1e-5) << y;

	// href: stops and units come from the referenced gradient unless set here.
	const auto href = importBody("<linearGradient id=\"base\" gradientUnits=\"userSpaceOnUse\" x2=\"50\">" + STOPS +
		"</linearGradient><linearGradient id=\"g\" xlink:href=\"#base\" x1=\"50\" x2=\"100\"/>"
		"<rect width=\"100\" height=\"100\" fill=\"url(#g)\"/>");

	EXPECT_NEAR(parameterAt(href, 75, 5), 0.5, 1e-5);
	EXPECT_EQ(href.atlas.gradients().at(href.composite()[0].gradientId - 1).stops.size(), 2u);
}

TEST(SvgPaint, GradientStopsClampAndInheritStyle) {
	const auto svg = importBody("<style>.s { stop-color: lime }</style><linearGradient id=\"g\">"
								"<stop offset=\"0.5\" stop-color=\"red\" stop-opacity=\"0.5\"/><stop offset=\"0.3\" class=\"s\"/>"
								"<stop offset=\"150%\" style=\"stop-color: blue\"/></linearGradient>"
								"<rect width=\"10\" height=\"10\" fill=\"url(#g)\" fill-opacity=\"0.5\"/>");
	const GradientInfo& g = svg.atlas.gradients().at(svg.composite()[0].gradientId - 1);

	EXPECT_EQ(g.stops, (std::vector<GradientStop>{{0.5f, {1, 0, 0, 0.5f}}, {0.5f, {0, 1, 0, 1}}, {1, {0, 0, 1, 1}}}));
	// With a gradient the layer's alpha is the opacity multiplier.
	EXPECT_EQ(svg.composite()[0].color, (Color{1, 1, 1, 0.5f}));

	// One stop paints its color; no stops paint nothing.
	const auto one = importBody("<linearGradient id=\"g\"><stop stop-color=\"red\"/></linearGradient><rect width=\"10\" height=\"10\" fill=\"url(#g)\"/>");

	EXPECT_EQ(one.composite()[0].gradientId, 0u);
	EXPECT_EQ(one.composite()[0].color, (Color{1, 0, 0, 1}));
	EXPECT_TRUE(importBody("<linearGradient id=\"g\"/><rect width=\"10\" height=\"10\" fill=\"url(#g)\"/>").composite().empty());
	// A missing reference takes the fallback color.
	const auto fallback = importBody("<rect width=\"10\" height=\"10\" fill=\"url(#none) lime\"/>");

	EXPECT_EQ(fallback.composite()[0].color, (Color{0, 1, 0, 1}));
}

TEST(SvgPaint, RadialGradientsFollowTheirDefinition) {
	// t = (distance - fr) / (r - fr) from the center.
	const auto svg = userRadial("cx=\"50\" cy=\"50\" r=\"40\" fr=\"10\"");

	EXPECT_TRUE(svg.result.warnings.empty());
	EXPECT_NEAR(parameterAt(svg, 60, 50), 0.0, 1e-5);
	EXPECT_NEAR(parameterAt(svg, 50, 90), 1.0, 1e-5);
	EXPECT_NEAR(parameterAt(svg, 50 - 25 * std::cos(0.3), 50 + 25 * std::sin(0.3)), 0.5, 1e-5);

	// objectBoundingBox on a 80 x 40 rect: the unit circle stretched to an ellipse.
	const auto box = importBody("<radialGradient id=\"g\">" + STOPS + "</radialGradient><rect x=\"10\" y=\"30\" width=\"80\" height=\"40\" fill=\"url(#g)\"/>");

	EXPECT_NEAR(parameterAt(box, 90, 50), 1.0, 1e-5);
	EXPECT_NEAR(parameterAt(box, 50, 60), 0.5, 1e-5);
}

TEST(SvgPaint, FocalRadialsAreTwoCircleGradients) {
	// Focus (30, 50), end circle (50, 50, 40): along y = 50 the circle of parameter t has center
	// 30 + 20 t and radius 40 t, so t = (x - 30) / 60 right of the focus and (30 - x) / 20 left of it.
	const auto svg = userRadial("cx=\"50\" cy=\"50\" r=\"40\" fx=\"30\"");

	EXPECT_TRUE(svg.result.warnings.empty());
	EXPECT_NEAR(parameterAt(svg, 30, 50), 0.0, 1e-5);
	EXPECT_NEAR(parameterAt(svg, 60, 50), 0.5, 1e-5);
	EXPECT_NEAR(parameterAt(svg, 90, 50), 1.0, 1e-5);
	EXPECT_NEAR(parameterAt(svg, 20, 50), 0.5, 1e-5);
	EXPECT_NEAR(parameterAt(svg, 10, 50), 1.0, 1e-5);

	// A focal radius: the start circle (30, 50, 10) is t = 0 (its right edge at 40).
	const auto fr = userRadial("cx=\"50\" cy=\"50\" r=\"40\" fx=\"30\" fr=\"10\"");

	EXPECT_NEAR(parameterAt(fr, 40, 50), 0.0, 1e-5);
	EXPECT_NEAR(parameterAt(fr, 90, 50), 1.0, 1e-5);

	// A focus outside the end circle makes a cone (SVG 2, as librsvg draws it): behind the focus
	// and outside the cone no circle passes, nothing is painted.
	const auto cone = userRadial("cx=\"50\" cy=\"50\" r=\"30\" fx=\"95\"");

	// On y = 50 the circles have center 95 - 45 t and radius 30 t: x = 85 lies on those of t = 2/15
	// and 2/3, the end circle's center on t = 0.6 and 3; the larger wins.
	EXPECT_TRUE(std::isnan(parameterAt(cone, 99, 50)));
	EXPECT_TRUE(std::isnan(parameterAt(cone, 50, 5)));
	EXPECT_NEAR(parameterAt(cone, 85, 50), 2.0 / 3, 1e-5);
	EXPECT_NEAR(parameterAt(cone, 50, 50), 3.0, 1e-5);
}

// Stops of different opacity blend as straight colors, as librsvg (cairo) blends them: half way
// from opaque red to transparent blue is (0.5, 0, 0.5) at alpha 0.5, not the premultiplied
// blend's (1, 0, 0) at 0.5. The ramp holds it at every texel.
TEST(SvgPaint, TranslucentStopsBlendAsStraightColors) {
	auto svg = importBody("<linearGradient id=\"g\" gradientUnits=\"userSpaceOnUse\" x1=\"0\" x2=\"100\">"
						  "<stop offset=\"0\" stop-color=\"red\"/><stop offset=\"1\" stop-color=\"blue\" stop-opacity=\"0\"/></linearGradient>"
						  "<rect width=\"100\" height=\"100\" fill=\"url(#g)\"/>");
	const Layer layer = svg.composite().layers.at(0);
	const GradientInfo& g = svg.atlas.gradients().at(layer.gradientId - 1);

	svg.atlas.build();

	EXPECT_EQ(g.stops.size(), 256u);
	EXPECT_EQ(g.stops.front(), (GradientStop{0, {1, 0, 0, 1}}));
	EXPECT_EQ(g.stops.back(), (GradientStop{1, {0, 0, 1, 0}}));

	for(double x : {12.5, 50.0, 80.0}) {
		const double f = x / 100;
		const Color c = render::sampleGradient(svg.atlas, layer.gradientId, x / 100 - layer.transform.x, 0.5 - layer.transform.y);
		const double alpha = 1 - f;

		// Premultiplied straight blend; the ramp's 8 bits allow 1/255 and a texel's interpolation.
		EXPECT_NEAR(c.r, (1 - f) * alpha, 2.0 / 255) << x;
		EXPECT_NEAR(c.b, f * alpha, 2.0 / 255) << x;
		EXPECT_NEAR(c.a, alpha, 2.0 / 255) << x;
	}

	// Equal opacities add nothing.
	const auto opaque = importBody("<linearGradient id=\"g\">" + STOPS + "</linearGradient><rect width=\"10\" height=\"10\" fill=\"url(#g)\"/>");

	EXPECT_EQ(opaque.atlas.gradients().at(opaque.composite()[0].gradientId - 1).stops.size(), 2u);
}

TEST(SvgPaint, SpreadMethodsReflectAndRepeat) {
	for(const auto& [method, spread] : {std::pair{"pad", GradientInfo::Spread::Pad}, std::pair{"reflect", GradientInfo::Spread::Reflect},
			std::pair{"repeat", GradientInfo::Spread::Repeat}}) {
		// x1 = 20 .. x2 = 40 in user space; the rect spans 0 .. 100 (t from -1 to 4): x = 55 is t = 1.75.
		const auto svg = importBody(std::string("<linearGradient id=\"g\" gradientUnits=\"userSpaceOnUse\" x1=\"20\" x2=\"40\" spreadMethod=\"") + method +
			"\">" + STOPS + "</linearGradient><rect width=\"100\" height=\"100\" fill=\"url(#g)\"/>");
		const GradientInfo& g = svg.atlas.gradients().at(svg.composite()[0].gradientId - 1);

		EXPECT_TRUE(svg.result.warnings.empty()) << method;
		EXPECT_EQ(g.spread, spread) << method;
		EXPECT_NEAR(parameterAt(svg, 55, 50), 1.75, 1e-5) << method;
		EXPECT_NEAR(spreadParameter(g.spread, parameterAt(svg, 55, 50)), spread == GradientInfo::Spread::Pad ? 1.0 : (spread == GradientInfo::Spread::Reflect ? 0.25 : 0.75), 1e-5)
			<< method;
	}

	// Inherited through href like the other attributes; an unknown value is said and drawn as pad.
	const auto inherited = importBody("<radialGradient id=\"a\" spreadMethod=\"repeat\">" + STOPS +
		"</radialGradient><radialGradient id=\"g\" href=\"#a\" r=\"0.2\"/><rect width=\"10\" height=\"10\" fill=\"url(#g)\"/>");

	EXPECT_EQ(inherited.atlas.gradients().at(inherited.composite()[0].gradientId - 1).spread, GradientInfo::Spread::Repeat);
	EXPECT_TRUE(warned(importBody("<linearGradient id=\"g\" spreadMethod=\"mirror\">" + STOPS + "</linearGradient><rect width=\"10\" height=\"10\" fill=\"url(#g)\"/>"),
		"spreadMethod 'mirror' is not pad, reflect or repeat; drawn as pad"));
}

TEST(SvgPaint, StrokesMatchTheExactOffset) {
	// A ring: every outline point lies on one of the two offset circles.
	const auto ring = importBody("<circle cx=\"50\" cy=\"50\" r=\"30\" fill=\"none\" stroke=\"black\" stroke-width=\"10\"/>");
	const double tolerance = 10 * double(canvas::STROKE_TOLERANCE) + 35 * 1e-4;

	ASSERT_EQ(ring.composite().size(), 1u);

	for(const Curve& c : ring.layerCurves(0)) {
		const double x = (0.25 * c.x1 + 0.5 * c.x2 + 0.25 * c.x3) * 100 - 50;
		const double y = (1 - (0.25 * c.y1 + 0.5 * c.y2 + 0.25 * c.y3)) * 100 - 50;
		const double d = std::hypot(x, y);

		EXPECT_TRUE(std::fabs(d - 25) < tolerance || std::fabs(d - 35) < tolerance) << d;
	}

	EXPECT_NEAR(strokeArea("<circle cx=\"50\" cy=\"50\" r=\"30\" fill=\"none\" stroke=\"black\" stroke-width=\"10\"/>"),
		PI * (35 * 35 - 25 * 25), 0.2);

	// Caps on a 60-long line 10 wide.
	const std::string line = "<line x1=\"20\" y1=\"50\" x2=\"80\" y2=\"50\" stroke=\"black\" stroke-width=\"10\" ";

	EXPECT_NEAR(strokeArea(line + "/>"), 600, 1e-3);
	EXPECT_NEAR(strokeArea(line + "stroke-linecap=\"square\"/>"), 700, 1e-3);
	EXPECT_NEAR(strokeArea(line + "stroke-linecap=\"round\"/>"), 600 + PI * 25, 0.05);

	// Joins on the corners of a 60 x 60 square, 10 wide: miter 70^2 - 50^2, bevel cuts a 5 x 5
	// triangle per corner, round a corner of 25 (1 - pi / 4); a miter limit under sqrt 2 bevels.
	const std::string square = "<rect x=\"20\" y=\"20\" width=\"60\" height=\"60\" fill=\"none\" stroke=\"black\" stroke-width=\"10\" ";

	EXPECT_NEAR(strokeAreaCoverage(square + "/>"), 2400, 0.5);
	EXPECT_NEAR(strokeAreaCoverage(square + "stroke-linejoin=\"bevel\"/>"), 2350, 0.5);
	EXPECT_NEAR(strokeAreaCoverage(square + "stroke-linejoin=\"round\"/>"), 2400 - 100 * (1 - PI / 4), 0.5);
	EXPECT_NEAR(strokeAreaCoverage(square + "stroke-miterlimit=\"1.4\"/>"), 2350, 0.5);
}

TEST(SvgPaint, StrokesUnderNonUniformTransformsAreExact) {
	// Stroked in user space, then mapped: scale(1, 2) doubles the width of a horizontal line,
	// scale(2, 1) its length.
	const std::string line = "<line x1=\"20\" y1=\"20\" x2=\"80\" y2=\"20\" stroke=\"black\" stroke-width=\"10\" transform=\"";

	EXPECT_NEAR(strokeArea(line + "scale(1 2)\"/>"), 1200, 1e-3);
	EXPECT_NEAR(strokeArea(line + "scale(0.5 1)\"/>"), 300, 1e-3);
}

TEST(SvgPaint, DashesCutTheCenterline) {
	const std::string line = "<line x1=\"0\" y1=\"50\" x2=\"100\" y2=\"50\" stroke=\"black\" stroke-width=\"2\" ";
	const auto dashes = [&](const std::string& attributes) {
		const auto svg = importBody(line + attributes + "/>");

		EXPECT_EQ(svg.composite().size(), 1u);

		return std::pair{svg.atlas.getShapeContours(svg.composite()[0].key).size(), std::fabs(exact::signedArea(svg.layerCurves(0))) * 1e4};
	};

	// Five dashes of 10.
	const auto even = dashes("stroke-dasharray=\"10 10\"");

	EXPECT_EQ(even.first, 5u);
	EXPECT_NEAR(even.second, 100, 1e-3);
	// An odd list repeats: "10" is "10 10"; an offset shifts the pattern (5 + 4 x 10 + 5).
	EXPECT_EQ(dashes("stroke-dasharray=\"10\"").first, 5u);
	const auto shifted = dashes("stroke-dasharray=\"10, 10\" stroke-dashoffset=\"5\"");

	EXPECT_EQ(shifted.first, 6u);
	EXPECT_NEAR(shifted.second, 100, 1e-3);

	// Along a curve the dashes keep their arc length: a half circle of radius 30 (length 30 pi)
	// in 14.5 periods of a 3-long dash: 15 dashes, each 2 wide.
	const double gap = 30 * PI / 14.5 - 3;
	const auto arc = importBody("<path d=\"M20 50 A30 30 0 0 1 80 50\" fill=\"none\" stroke=\"black\" stroke-width=\"2\" "
								"stroke-dasharray=\"3 " + std::to_string(gap) + "\"/>");

	EXPECT_EQ(arc.atlas.getShapeContours(arc.composite()[0].key).size(), 15u);
	EXPECT_NEAR(std::fabs(exact::signedArea(arc.layerCurves(0))) * 1e4, 15 * 3 * 2, 0.05);

	// A pattern that would make millions of dashes strokes solid, with a warning.
	const auto fine = importBody(line + "stroke-dasharray=\"0.00001\"/>");

	EXPECT_TRUE(warned(fine, "dashes; stroked solid"));
	EXPECT_NEAR(std::fabs(exact::signedArea(fine.layerCurves(0))) * 1e4, 200, 1e-3);
}

TEST(SvgPaint, StrokesOfCubicsWithAControlPointOnAnEnd) {
	// Editors write "c 0,0 ..." (the first control point on the start): the stroke has a finite
	// outline (it had NaN centers of curvature there) that matches a nudged control point's
	// (round caps, which do not depend on the end tangent).
	const std::string style = "fill=\"none\" stroke=\"black\" stroke-width=\"11\" stroke-linecap=\"round\"";
	const double cusp = strokeAreaCoverage("<path " + style + " d=\"M30 30 c0 0 12.5559 -1.0064 12.5559 10.0412\"/>", 400);
	const double nudged = strokeAreaCoverage("<path " + style + " d=\"M30 30 c0.001 0 12.5559 -1.0064 12.5559 10.0412\"/>", 400);

	EXPECT_GT(cusp, 100);
	EXPECT_NEAR(cusp, nudged, 0.005 * nudged);
}
