// Styling through slughorn::svg: CSS Color 3 syntax and currentColor, the cascade (presentation
// attribute < sheet rules by specificity and order < style attribute < !important),
// inheritance, opacities, fill-rule, display and visibility.

#include <gtest/gtest.h>

#include <string>

#include <slughorn/composite_render.hpp>

#include "svg_document.hpp"

using namespace slughorn;
using slughorn::test::importBody;
using slughorn::test::warned;

namespace {

Color fillOf(const std::string& element) {
	const auto svg = importBody(element);

	EXPECT_EQ(svg.composite().size(), 1u) << element;
	EXPECT_TRUE(svg.result.warnings.empty()) << (svg.result.warnings.empty() ? "" : svg.result.warnings[0]);

	return svg.composite().empty() ? Color{} : svg.composite()[0].color;
}

Color rectWithFill(const std::string& fill) {
	return fillOf("<rect width=\"10\" height=\"10\" fill=\"" + fill + "\"/>");
}

void expectColor(const Color& got, const Color& want) {
	EXPECT_NEAR(got.r, want.r, 1e-6);
	EXPECT_NEAR(got.g, want.g, 1e-6);
	EXPECT_NEAR(got.b, want.b, 1e-6);
	EXPECT_NEAR(got.a, want.a, 1e-6);
}

} // namespace

TEST(SvgStyle, ColorsInEveryCss3Syntax) {
	expectColor(rectWithFill("red"), {1, 0, 0, 1});
	expectColor(rectWithFill("CornflowerBlue"), {100 / 255.0f, 149 / 255.0f, 237 / 255.0f, 1});
	expectColor(rectWithFill("#0f8"), {0, 1, 0x88 / 255.0f, 1});
	expectColor(rectWithFill("#2e3436"), {0x2e / 255.0f, 0x34 / 255.0f, 0x36 / 255.0f, 1});
	expectColor(rectWithFill("rgb(255, 128, 0)"), {1, 128 / 255.0f, 0, 1});
	expectColor(rectWithFill("rgb(100%, 50%, 0%)"), {1, 0.5f, 0, 1});
	expectColor(rectWithFill("rgba(0, 0, 255, 0.25)"), {0, 0, 1, 0.25f});
	expectColor(rectWithFill("hsl(120, 100%, 25%)"), {0, 0.5f, 0, 1});
	expectColor(rectWithFill("hsla(0, 100%, 50%, 0.5)"), {1, 0, 0, 0.5f});
	// Out-of-range channels clamp (CSS).
	expectColor(rectWithFill("rgb(300, -5, 0)"), {1, 0, 0, 1});
	expectColor(fillOf("<rect width=\"10\" height=\"10\" color=\"#00f\" fill=\"currentColor\"/>"), {0, 0, 1, 1});
	// currentColor inherits as a keyword: it takes the color of the element it paints.
	expectColor(fillOf("<g fill=\"currentColor\" color=\"red\"><rect width=\"10\" height=\"10\" color=\"lime\"/></g>"), {0, 1, 0, 1});
	// The default fill is black.
	expectColor(fillOf("<rect width=\"10\" height=\"10\"/>"), {0, 0, 0, 1});

	// transparent paints nothing; a malformed color is reported and the inherited fill kept.
	EXPECT_TRUE(importBody("<rect width=\"10\" height=\"10\" fill=\"transparent\"/>").composite().empty());
	const auto bad = importBody("<rect width=\"10\" height=\"10\" fill=\"#12\"/>");

	EXPECT_TRUE(warned(bad, "unsupported value '#12' for fill ignored"));
	expectColor(bad.composite()[0].color, {0, 0, 0, 1});
}

TEST(SvgStyle, TheCascadeOrdersAttributesRulesStyleAndImportant) {
	const std::string sheet = "<style>rect { fill: red } .a { fill: lime } #x { fill: blue } .b.a { fill: yellow }"
							  " rect.imp { fill: navy !important } /* a comment */ circle, .c { fill: teal }</style>";
	const auto fill = [&](const std::string& attributes) { return fillOf(sheet + "<rect width=\"10\" height=\"10\" " + attributes + "/>"); };

	// A type rule beats the presentation attribute.
	expectColor(fill("fill=\"black\""), {1, 0, 0, 1});
	// Class beats type, id beats class, two classes beat one.
	expectColor(fill("class=\"a\""), {0, 1, 0, 1});
	expectColor(fill("class=\"a\" id=\"x\""), {0, 0, 1, 1});
	expectColor(fill("class=\"b a\""), {1, 1, 0, 1});
	// The style attribute beats the rules.
	expectColor(fill("class=\"a\" id=\"x\" style=\"fill: #fff\""), {1, 1, 1, 1});
	// !important beats the style attribute.
	expectColor(fill("class=\"imp\" style=\"fill: #fff\""), {0, 0, 128 / 255.0f, 1});
	// Selector lists.
	expectColor(fill("class=\"c\""), {0, 128 / 255.0f, 128 / 255.0f, 1});

	// Unsupported selectors are reported and their rules skipped.
	const auto descendant = importBody("<style>g rect { fill: red } rect:hover { fill: red }</style><rect width=\"1\" height=\"1\"/>");

	EXPECT_TRUE(warned(descendant, "selector or rule 'g rect' is not supported; skipped"));
	EXPECT_TRUE(warned(descendant, "selector or rule 'rect:hover' is not supported; skipped"));
	expectColor(descendant.composite()[0].color, {0, 0, 0, 1});
}

TEST(SvgStyle, InheritanceAndOpacities) {
	// fill inherits; fill-opacity and opacity multiply into the layer's alpha.
	expectColor(fillOf("<g fill=\"red\" fill-opacity=\"0.5\"><rect width=\"10\" height=\"10\"/></g>"), {1, 0, 0, 0.5f});
	expectColor(fillOf("<g opacity=\"0.5\"><g opacity=\"50%\"><rect width=\"10\" height=\"10\" fill=\"red\" fill-opacity=\"0.5\"/></g></g>"),
		{1, 0, 0, 0.125f});
	// inherit takes the parent's value, and a child may override.
	expectColor(fillOf("<g fill=\"red\"><g fill=\"blue\"><rect width=\"10\" height=\"10\" fill=\"inherit\"/></g></g>"), {0, 0, 1, 1});

	const auto stroked = importBody("<rect width=\"10\" height=\"10\" fill=\"none\" stroke=\"red\" stroke-opacity=\"0.25\" opacity=\"0.5\"/>");

	ASSERT_EQ(stroked.composite().size(), 1u);
	expectColor(stroked.composite()[0].color, {1, 0, 0, 0.125f});

	// Group opacity over several layers is per layer, and says so.
	const auto group = importBody("<g opacity=\"0.5\"><rect width=\"10\" height=\"10\"/><rect x=\"5\" width=\"10\" height=\"10\"/></g>");

	EXPECT_TRUE(warned(group, "opacity applies to each of its 2 layers (exact only where they do not overlap)"));
}

TEST(SvgStyle, DisplayVisibilityAndFillRule) {
	EXPECT_TRUE(importBody("<g display=\"none\"><rect width=\"10\" height=\"10\"/></g>").composite().empty());
	// visibility inherits but a child may be visible again; display none hides the whole subtree.
	const auto visibility = importBody("<g visibility=\"hidden\"><rect width=\"10\" height=\"10\"/>"
									   "<rect width=\"10\" height=\"10\" visibility=\"visible\" fill=\"red\"/></g>");

	ASSERT_EQ(visibility.composite().size(), 1u);
	expectColor(visibility.composite()[0].color, {1, 0, 0, 1});

	// Two squares wound the same way: evenodd leaves the inner one empty, nonzero fills it.
	const std::string d = "M10 10 H90 V90 H10 Z M30 30 H70 V70 H30 Z";
	GridFrame frame;
	frame.left = 0.5;
	frame.top = 0.5;
	frame.pixelsPerEm = 100;
	frame.width = 1;
	frame.height = 1;

	for(const auto& [rule, alpha] : {std::pair{"evenodd", 0.0f}, std::pair{"nonzero", 1.0f}}) {
		auto svg = importBody("<path fill-rule=\"" + std::string(rule) + "\" d=\"" + d + "\"/>");

		svg.atlas.build();
		EXPECT_NEAR(render::renderComposite(svg.atlas, svg.composite(), frame).pixels[0].a, alpha, 1e-6) << rule;
	}
}
