// SVG documents through slughorn::svg: units (1 em = the viewport width, y up), viewBox and
// preserveAspectRatio, the six transform forms and their nesting, use/defs/symbol, keys, and
// the errors and warnings the issue asks for.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <slughorn/exact_coverage.hpp>

#include "expect_error.hpp"
#include "svg_document.hpp"

using namespace slughorn;
using slughorn::test::importBody;
using slughorn::test::importDocument;
using slughorn::test::warned;

namespace {

struct Box {
	double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
};

Box boxOf(const Curves& curves) {
	Box b;

	for(const Curve& c : curves) {
		for(auto [x, y] : {std::pair{c.x1, c.y1}, std::pair{c.x3, c.y3}}) {
			b.x0 = std::min(b.x0, double(x)), b.y0 = std::min(b.y0, double(y));
			b.x1 = std::max(b.x1, double(x)), b.y1 = std::max(b.y1, double(y));
		}
	}

	return b;
}

void expectBox(const Curves& curves, double x0, double y0, double x1, double y1) {
	const Box b = boxOf(curves);

	EXPECT_NEAR(b.x0, x0, 1e-6);
	EXPECT_NEAR(b.y0, y0, 1e-6);
	EXPECT_NEAR(b.x1, x1, 1e-6);
	EXPECT_NEAR(b.y1, y1, 1e-6);
}

// The em-space end points of a unit square at the origin drawn under `transform` (100 x 100 box).
std::vector<std::pair<double, double>> squareCorners(const std::string& transform) {
	const auto svg = importBody("<path transform=\"" + transform + "\" d=\"M0 0 H10 V10 H0 Z\"/>");
	std::vector<std::pair<double, double>> out;

	EXPECT_TRUE(svg.result.warnings.empty()) << transform;

	for(const Curve& c : svg.layerCurves(0)) out.emplace_back(c.x1 * 100, (1 - c.y1) * 100);

	return out;
}

void expectCorners(const std::string& transform, std::vector<std::pair<double, double>> expected) {
	const auto got = squareCorners(transform);

	ASSERT_EQ(got.size(), expected.size()) << transform;

	for(std::size_t i = 0; i < got.size(); i++) {
		EXPECT_NEAR(got[i].first, expected[i].first, 1e-4) << transform << " corner " << i;
		EXPECT_NEAR(got[i].second, expected[i].second, 1e-4) << transform << " corner " << i;
	}
}

} // namespace

TEST(SvgDocument, OneEmIsTheViewportWidthWithTheOriginAtItsLowerLeft) {
	const auto svg = importBody("<rect x=\"20\" y=\"10\" width=\"50\" height=\"25\"/>", "width=\"200\" height=\"100\"");

	EXPECT_EQ(svg.result.width, 200);
	EXPECT_EQ(svg.result.height, 100);
	// x / 200, (100 - y) / 200.
	expectBox(svg.layerCurves(0), 0.1, 0.325, 0.35, 0.45);

	// Units on width and height; the viewBox fills them.
	const auto mm = importBody("<rect width=\"10\" height=\"10\"/>", "width=\"10mm\" height=\"5mm\" viewBox=\"0 0 20 10\"");

	EXPECT_NEAR(mm.result.width, 10 * 96 / 25.4, 1e-9);
	expectBox(mm.layerCurves(0), 0, 0, 0.5, 0.5);
}

TEST(SvgDocument, ViewBoxesFitAsPreserveAspectRatioSays) {
	const std::string root = "width=\"200\" height=\"100\" viewBox=\"0 0 10 10\" preserveAspectRatio=";
	const std::string square = "<rect width=\"10\" height=\"10\"/>";

	// meet: scale 10, centered in x (px 50 .. 150), then / 200.
	expectBox(importBody(square, "width=\"200\" height=\"100\" viewBox=\"0 0 10 10\"").layerCurves(0), 0.25, 0, 0.75, 0.5);
	expectBox(importBody(square, root + "\"xMinYMin meet\"").layerCurves(0), 0, 0, 0.5, 0.5);
	expectBox(importBody(square, root + "\"xMaxYMax\"").layerCurves(0), 0.5, 0, 1, 0.5);
	// slice: scale 20, the square 200 x 200 px aligned at the top (YMin): y from 0 to 200 px.
	expectBox(importBody(square, root + "\"xMidYMin slice\"").layerCurves(0), 0, -0.5, 1, 0.5);
	// none: each axis on its own.
	expectBox(importBody(square, root + "\"none\"").layerCurves(0), 0, 0, 1, 0.5);
	// A viewBox origin shifts the content.
	expectBox(importBody("<rect x=\"5\" y=\"5\" width=\"10\" height=\"10\"/>", "viewBox=\"5 5 10 10\"").layerCurves(0), 0, 0, 1, 1);
}

TEST(SvgDocument, TransformsOfEverySixFormsAndTheirComposition) {
	// Corners of the square (0,0) (10,0) (10,10) (0,10) in user units (y down).
	expectCorners("matrix(1 0 0 1 5 7)", {{5, 7}, {15, 7}, {15, 17}, {5, 17}});
	expectCorners("translate(20)", {{20, 0}, {30, 0}, {30, 10}, {20, 10}});
	expectCorners("scale(2 3)", {{0, 0}, {20, 0}, {20, 30}, {0, 30}});
	expectCorners("scale(2)", {{0, 0}, {20, 0}, {20, 20}, {0, 20}});
	// rotate(90) maps (x, y) to (-y, x); about (10, 10) it maps (x, y) to (20 - y, x).
	expectCorners("rotate(90 10 10)", {{20, 0}, {20, 10}, {10, 10}, {10, 0}});
	expectCorners("skewX(45)", {{0, 0}, {10, 0}, {20, 10}, {10, 10}});
	expectCorners("skewY(45)", {{0, 0}, {10, 10}, {10, 20}, {0, 10}});
	// A list applies right to left: scale first, then translate.
	expectCorners("translate(50,50) scale(2)", {{50, 50}, {70, 50}, {70, 70}, {50, 70}});

	// Nested groups compose the same way as a list.
	const auto nested = importBody("<g transform=\"translate(50 50)\"><g transform=\"scale(2)\"><path d=\"M0 0 H10 V10 H0 Z\"/></g></g>");
	const auto flat = importBody("<path transform=\"translate(50 50) scale(2)\" d=\"M0 0 H10 V10 H0 Z\"/>");

	slughorn::test::expectSameCurves(nested.layerCurves(0), flat.layerCurves(0));

	// A malformed transform is reported and ignored.
	const auto bad = importBody("<path transform=\"rotate(1 2)\" d=\"M0 0 H10 V10 Z\"/>");

	EXPECT_TRUE(warned(bad, "malformed transform 'rotate(1 2)' ignored"));
	EXPECT_EQ(bad.composite().size(), 1u);
}

TEST(SvgDocument, UseDrawsItsReferenceAtXYAndSymbolsFitTheirViewBox) {
	const auto svg = importBody(
		"<defs><path id=\"p\" d=\"M0 0 H10 V10 H0 Z\"/><symbol id=\"s\" viewBox=\"0 0 1 1\"><rect width=\"1\" height=\"1\"/></symbol></defs>"
		"<use id=\"u\" xlink:href=\"#p\" x=\"30\" y=\"40\"/><use href=\"#s\" x=\"50\" y=\"50\" width=\"20\" height=\"20\"/>");

	ASSERT_EQ(svg.composite().size(), 2u) << (svg.result.warnings.empty() ? "" : svg.result.warnings[0]);
	expectBox(svg.layerCurves(0), 0.3, 0.5, 0.4, 0.6);
	expectBox(svg.layerCurves(1), 0.5, 0.3, 0.7, 0.5);
	// The use's id names its instance; the referenced path's id inside defs draws nothing itself.
	EXPECT_EQ(svg.result.elementKeys, std::vector<Key>{"test#u"});

	// A use that refers to itself (through a group) stops with a warning.
	const auto cycle = importBody("<g id=\"g\"><rect width=\"5\" height=\"5\"/><use href=\"#g\" x=\"10\"/></g>");

	EXPECT_TRUE(warned(cycle, "refers to itself or nests too deep"));
	EXPECT_EQ(cycle.composite().size(), 1u);
	EXPECT_TRUE(warned(importBody("<use href=\"#nothing\"/>"), "href '#nothing' names no element"));
}

TEST(SvgDocument, KeysAreTheStemAndStemHashIdForEachElementWithLayers) {
	Atlas atlas;
	const std::string document = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 10 10\">"
								 "<g id=\"group\"><rect id=\"box\" width=\"5\" height=\"5\" stroke=\"red\"/>"
								 "<circle cx=\"7\" cy=\"7\" r=\"2\"/></g><rect id=\"empty\" width=\"0\" height=\"5\"/></svg>";
	const svg::ImportResult first = svg::importSvg(atlas, document, "icon.svg", "icon");
	const svg::ImportResult second = svg::importSvg(atlas, document, "again/icon.svg", "icon");

	EXPECT_EQ(first.key, Key("icon"));
	EXPECT_EQ(second.key, Key("icon_2"));
	// Document order of the element ends: the rect (fill and stroke), then the group (all three).
	EXPECT_EQ(first.elementKeys, (std::vector<Key>{"icon#box", "icon#group"}));
	EXPECT_EQ(second.elementKeys, (std::vector<Key>{"icon_2#box", "icon_2#group"}));
	ASSERT_NE(atlas.getComposite("icon#box"), nullptr);
	EXPECT_EQ(atlas.getComposite("icon#box")->size(), 2u);
	EXPECT_EQ(atlas.getComposite("icon#group")->size(), 3u);
	EXPECT_EQ(atlas.getComposite("icon")->size(), 3u);
	EXPECT_EQ(atlas.getComposite("icon#box")->layers[1].color, (Color{1, 0, 0, 1}));

	// importSvgFile keys by the file's stem.
	EXPECT_THROW(svg::importSvgFile(atlas, "/nonexistent/dir/x.svg"), std::runtime_error);
}

TEST(SvgDocument, MalformedXmlIsAnErrorNamingTheFileAndLine) {
	Atlas atlas;

	slughorn::test::expectThrowsWith(
		[&] { svg::importSvg(atlas, "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<path d=\"M0 0\">\n<g></path></svg>", "bad.svg", "bad"); },
		"bad.svg:3: malformed XML: ");
	slughorn::test::expectThrowsWith([&] { svg::importSvg(atlas, "<html/>", "page.svg", "page"); },
		"page.svg: the root element is <html>, not <svg>");
	slughorn::test::expectThrowsWith([&] { svg::importSvg(atlas, "<svg width=\"0\" height=\"10\"/>", "z.svg", "z"); },
		"z.svg: the viewport is empty");
	// Nothing was added by the failures.
	EXPECT_TRUE(atlas.compositeKeys().empty());
}

TEST(SvgDocument, UnsupportedThingsAreReportedWithElementIdAndLineAndSkipped) {
	const auto svg = importBody("<text id=\"label\" x=\"1\" y=\"1\">hi</text>\n"
								"<rect id=\"r\" width=\"10\" height=\"10\" clip-path=\"url(#c)\" filter=\"url(#f)\" frobnicate=\"1\"/>\n"
								"<image href=\"x.png\" width=\"5\" height=\"5\"/>");

	// The rect still draws, unclipped.
	EXPECT_EQ(svg.composite().size(), 1u);
	EXPECT_TRUE(warned(svg, "test.svg:2: <text> id='label': unsupported element; skipped")) << svg.result.warnings[0];
	EXPECT_TRUE(warned(svg, "test.svg:3: <rect> id='r': clip-path 'url(#c)' is not supported; ignored"));
	EXPECT_TRUE(warned(svg, "test.svg:3: <rect> id='r': filter 'url(#f)' is not supported; ignored"));
	EXPECT_TRUE(warned(svg, "test.svg:3: <rect> id='r': unsupported attribute 'frobnicate' ignored"));
	EXPECT_TRUE(warned(svg, "test.svg:4: <image>: unsupported element; skipped"));
	// Editors' namespaced attributes and elements are not reported.
	const auto inkscape = importDocument(
		"<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:sodipodi=\"s\" viewBox=\"0 0 10 10\" sodipodi:docname=\"a\">"
		"<sodipodi:namedview/><rect width=\"1\" height=\"1\" font-family=\"Cantarell\"/></svg>");

	EXPECT_TRUE(inkscape.result.warnings.empty()) << inkscape.result.warnings[0];
}

TEST(SvgDocument, BasicShapesMatchTheirGeometry) {
	const auto svg = importBody("<rect x=\"10\" y=\"10\" width=\"40\" height=\"20\" rx=\"5\"/>"
								"<circle cx=\"50\" cy=\"50\" r=\"20\"/><ellipse cx=\"50\" cy=\"50\" rx=\"30\" ry=\"10\"/>"
								"<polygon points=\"0,0 40,0 40,40\"/><polyline points=\"0 0 40 0 40 40\" fill=\"red\"/>"
								"<line x1=\"0\" y1=\"0\" x2=\"10\" y2=\"10\" stroke=\"black\" stroke-width=\"2\"/>");

	ASSERT_EQ(svg.composite().size(), 6u);
	const auto area = [&](std::size_t i) { return std::fabs(exact::signedArea(svg.layerCurves(i))); };
	const double pi = std::numbers::pi;

	// A rounded rect loses (4 - pi) r^2 at its corners.
	// Arcs are within 7.7e-5 of the radius (ARC_SEGMENTS_PER_TURN): areas within 2e-4.
	EXPECT_NEAR(area(0), 0.4 * 0.2 - (4 - pi) * 0.05 * 0.05, 2e-4 * 0.08);
	EXPECT_NEAR(area(1), pi * 0.2 * 0.2, 2e-4 * pi * 0.04);
	EXPECT_NEAR(area(2), pi * 0.3 * 0.1, 2e-4 * pi * 0.03);
	EXPECT_NEAR(area(3), 0.08, 1e-6);
	// A polyline fills as if closed.
	EXPECT_NEAR(area(4), 0.08, 1e-6);
	// A line is only stroked: a 2 x sqrt(200) rectangle.
	EXPECT_NEAR(area(5), 0.02 * std::sqrt(0.02), 1e-6);

	// Negative sizes are errors; the shape is not drawn.
	const auto negative = importBody("<rect width=\"-1\" height=\"5\"/>");

	EXPECT_TRUE(negative.composite().empty());
	EXPECT_TRUE(warned(negative, "negative width"));
}
