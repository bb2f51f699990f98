// osgSlug::Text's color gradients (osgText's setColorGradientMode / setColorGradientCorners): the
// pixels of both drawable paths against the CPU renderer's coverage of each glyph layer times the
// bilinear color of the corners over the text's or each glyph's ink box; and the shader code only
// in Texts that use it.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <osgSlug/Text.hpp>
#include <osgText/Text>
#include <slughorn/composite_render.hpp>

#include "gl_harness.hpp"
#include "sans_font.hpp"

namespace {

using namespace osgSlug::test;
using osgSlug::Text;

osg::ref_ptr<Text> makeText(Path path, const std::string& words) {
	osg::ref_ptr<Text> text = new Text(sharedSans());

	text->setDrawPath(path == Path::SSBO ? osgSlug::ShapeDrawable::SSBO : osgSlug::ShapeDrawable::GL3);
	text->setCharacterSize(24);
	text->setText(words);

	return text;
}

bool hasGradientDefine(const Text& text) {
	return text.getStateSet() && text.getStateSet()->getDefinePair("OSGSLUG_COLOR_GRADIENT") != nullptr;
}

// Bilinear over the corners (top left, bottom left, bottom right, top right) at (u, v) in [0, 1]^2,
// v up.
osg::Vec4 bilinear(const std::array<osg::Vec4, 4>& corners, double u, double v) {
	const auto fu = float(std::clamp(u, 0.0, 1.0));
	const auto fv = float(std::clamp(v, 0.0, 1.0));
	const osg::Vec4 top = corners[0] * (1 - fu) + corners[3] * fu;
	const osg::Vec4 bottom = corners[1] * (1 - fu) + corners[2] * fu;

	return bottom * (1 - fv) + top * fv;
}

TEST(TextColorGradient, EnumValuesAndDefaultsAreOsgText) {
	static_assert(int(Text::SOLID) == int(osgText::Text::SOLID));
	static_assert(int(Text::PER_CHARACTER) == int(osgText::Text::PER_CHARACTER));
	static_assert(int(Text::OVERALL) == int(osgText::Text::OVERALL));

	osg::ref_ptr<Text> ours = new Text;
	osg::ref_ptr<osgText::Text> theirs = new osgText::Text;

	EXPECT_EQ(int(ours->getColorGradientMode()), int(theirs->getColorGradientMode()));
	EXPECT_EQ(ours->getColorGradientTopLeft(), theirs->getColorGradientTopLeft());
	EXPECT_EQ(ours->getColorGradientBottomLeft(), theirs->getColorGradientBottomLeft());
	EXPECT_EQ(ours->getColorGradientBottomRight(), theirs->getColorGradientBottomRight());
	EXPECT_EQ(ours->getColorGradientTopRight(), theirs->getColorGradientTopRight());

	const osg::Vec4 a(0.1f, 0.2f, 0.3f, 1), b(0.4f, 0.5f, 0.6f, 1), c(0.7f, 0.8f, 0.9f, 1), d(1, 0, 1, 0.5f);

	ours->setColorGradientCorners(a, b, c, d);
	ours->setColorGradientMode(Text::PER_CHARACTER);
	EXPECT_EQ(ours->getColorGradientMode(), Text::PER_CHARACTER);
	EXPECT_EQ(ours->getColorGradientTopLeft(), a);
	EXPECT_EQ(ours->getColorGradientBottomLeft(), b);
	EXPECT_EQ(ours->getColorGradientBottomRight(), c);
	EXPECT_EQ(ours->getColorGradientTopRight(), d);
}

// The variant: a Text without a gradient compiles none of its code (no #define, no box
// attribute), one with it does, and leaving it removes it again.
TEST(TextColorGradient, OnlyTextsWithAGradientCompileIt) {
	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<Text> plain = makeText(path, "plain");
		osg::ref_ptr<Text> graded = makeText(path, "graded");

		graded->setColorGradientMode(Text::OVERALL);
		// Rendered together: drawing one must not hand the other its variant.
		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->addDrawable(plain.get());
		geode->addDrawable(graded.get());
		render(geode.get(), View::ortho({-4, 40, 1, 96, 64}));

		EXPECT_FALSE(hasGradientDefine(*plain)) << pathName(path);
		EXPECT_EQ(plain->getVertexAttribArray(osgSlug::ShapeDrawable::COLOR_GRADIENT_BOX_ATTRIBUTE), nullptr);
		EXPECT_TRUE(hasGradientDefine(*graded)) << pathName(path);
		ASSERT_NE(graded->getVertexAttribArray(osgSlug::ShapeDrawable::COLOR_GRADIENT_BOX_ATTRIBUTE), nullptr);
		EXPECT_EQ(graded->getVertexAttribArray(osgSlug::ShapeDrawable::COLOR_GRADIENT_BOX_ATTRIBUTE)->getNumElements(), graded->getNumLayers() * 4);

		graded->setColorGradientMode(Text::SOLID);
		EXPECT_FALSE(hasGradientDefine(*graded)) << pathName(path);
		EXPECT_EQ(graded->getVertexAttribArray(osgSlug::ShapeDrawable::COLOR_GRADIENT_BOX_ATTRIBUTE), nullptr);
	}
}

// Each glyph layer's coverage (the CPU renderer's) times its color times the bilinear color at
// the pixel's center over the ink box of all glyphs (OVERALL) or of its own glyph (PER_CHARACTER),
// composited in layer order; a range color multiplies the gradient, which replaces setColor().
TEST(TextColorGradient, PixelsAreCoverageTimesTheBilinearColor) {
	const slughorn::GridFrame frame{-6.13, 30.37, 1, 112, 44};
	const std::array<osg::Vec4, 4> corners{osg::Vec4(1, 0, 0, 1), osg::Vec4(0, 1, 0, 1), osg::Vec4(0, 0, 1, 0.6f), osg::Vec4(1, 1, 0.5f, 1)};
	const slughorn::Atlas& atlas = *sharedSans()->getAtlas();

	for(Path path : {Path::SSBO, Path::GL3}) {
		for(Text::ColorGradientMode mode : {Text::PER_CHARACTER, Text::OVERALL}) {
			osg::ref_ptr<Text> text = makeText(path, "Wg Hy");

			text->setColor({0.2f, 0.2f, 0.2f, 1});
			// 'g' (byte 1) in a range color.
			text->addColorRange(1, 2, {0.5f, 1, 1, 1});
			text->setColorGradientCorners(corners[0], corners[1], corners[2], corners[3]);
			text->setColorGradientMode(mode);

			const slughorn::CompositeShape& composite = text->getComposite();
			std::vector<osg::BoundingBox> boxes;
			osg::BoundingBox all;

			for(const slughorn::Layer& layer : composite.layers) {
				const slughorn::Quad q = atlas.getShape(layer.key)->computeQuad(layer.transform, layer.scale, 0);

				boxes.emplace_back(q.x0, q.y0, 0, q.x1, q.y1, 0);
				all.expandBy(boxes.back());
			}

			ASSERT_EQ(composite.layers.size(), 4u);
			// The gradient replaces the text's color; the range color stays, to be multiplied.
			EXPECT_EQ(composite.layers[0].color, (slughorn::Color{1, 1, 1, 1}));
			EXPECT_EQ(composite.layers[1].color, (slughorn::Color{0.5f, 1, 1, 1}));

			slughorn::render::ColorGrid expected;

			expected.width = frame.width;
			expected.height = frame.height;
			expected.pixels.assign(std::size_t(frame.width) * frame.height, slughorn::Color{0, 0, 0, 0});

			for(std::size_t i = 0; i < composite.layers.size(); i++) {
				slughorn::CompositeShape one;
				slughorn::Layer white = composite.layers[i];

				white.color = {1, 1, 1, 1};
				one.layers.push_back(white);

				const slughorn::render::ColorGrid coverage = slughorn::render::renderComposite(atlas, one, frame);
				const osg::BoundingBox& box = mode == Text::OVERALL ? all : boxes[i];
				const slughorn::Color& layerColor = composite.layers[i].color;

				for(uint32_t row = 0; row < frame.height; row++) {
					for(uint32_t col = 0; col < frame.width; col++) {
						const double x = frame.left + (col + 0.5) / frame.pixelsPerEm;
						const double y = frame.top - (row + 0.5) / frame.pixelsPerEm;
						const osg::Vec4 g = bilinear(corners, (x - box.xMin()) / (box.xMax() - box.xMin()), (y - box.yMin()) / (box.yMax() - box.yMin()));
						const float a = g.a() * layerColor.a * coverage.at(row, col).a;
						slughorn::Color& dst = expected.at(row, col);
						const slughorn::Color src{g.r() * layerColor.r * a, g.g() * layerColor.g * a, g.b() * layerColor.b * a, a};

						dst = {src.r + dst.r * (1 - a), src.g + dst.g * (1 - a), src.b + dst.b * (1 - a), src.a + dst.a * (1 - a)};
					}
				}
			}

			osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(frame));
			const int worst = worstChannelDifference(*image, expected);

			const auto lit = std::count_if(expected.pixels.begin(), expected.pixels.end(), [](const slughorn::Color& c) { return c.a > 0.5f; });
			// The gradient shows: the reddest and the greenest covered pixels are far apart.
			float redMost = 0, greenMost = 0;

			for(const slughorn::Color& c : expected.pixels) {
				if(c.a > 0.9f) {
					redMost = std::max(redMost, c.r - c.g);
					greenMost = std::max(greenMost, c.g - c.r);
				}
			}

			std::printf("[ gradient ] %s %s: worst channel difference %d/255\n", pathName(path), mode == Text::OVERALL ? "OVERALL" : "PER_CHARACTER", worst);
			EXPECT_GT(lit, 300);
			EXPECT_GT(redMost, 0.3f);
			EXPECT_GT(greenMost, 0.3f);
			// Measured 0 on llvmpipe, both paths and modes.
			EXPECT_LE(worst, 1) << pathName(path) << " mode " << mode;
		}
	}
}

} // namespace
