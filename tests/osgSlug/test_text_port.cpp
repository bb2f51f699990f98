// The port from osgText (examples/osgslug-text-port.cpp): a plain-word paragraph laid out by
// osgText (glyph textures at 256 px/em) and by osgSlug::Text with the same setters breaks into the
// same lines with every glyph origin within 2% of the character height of osgText's, and what
// osgSlug draws of it is within a measured mean error of the glyphs' exact coverage on both
// drawable paths.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <osgSlug/Text.hpp>
#include <osgText/Text>
#include <slughorn/exact_coverage.hpp>

#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;

const std::string SANS = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
const std::string PARAGRAPH = "Sharp text from curves keeps every glyph crisp at any size and any distance from the camera";
constexpr float SIZE = 32;
constexpr float WIDTH = 420;

// A glyph's character and origin (object units, the text's local plane).
struct Origin {
	uint32_t character;
	osg::Vec2d at;
};

// The same setters on either class.
template <class TextClass>
void setUp(TextClass& text) {
	text.setFont(SANS);
	text.setCharacterSize(SIZE);
	text.setMaximumWidth(WIDTH);
	text.setAlignment(TextClass::LEFT_BASE_LINE);
	text.setText(PARAGRAPH);
}

// Lines top to bottom (by baseline), each left to right: the drawn glyphs (no spaces).
using Lines = std::map<double, std::vector<Origin>, std::greater<double>>;

Lines linesOf(std::vector<Origin> glyphs) {
	Lines lines;

	for(const Origin& g : glyphs) {
		// Baselines of one line agree to far below a line's pitch.
		const double baseline = std::round(g.at.y() / (0.5 * SIZE)) * (0.5 * SIZE);

		lines[baseline].push_back(g);
	}

	for(auto& [baseline, line] : lines) std::sort(line.begin(), line.end(), [](const Origin& a, const Origin& b) { return a.at.x() < b.at.x(); });

	return lines;
}

// osgText's glyph origins from its public API: each glyph's quad (coords lt, lb, rb, rt, by the
// indices of its GlyphQuads' triangles) is its ink box, bearing and size times the character
// height, grown by the same texel margin on opposite sides, so its center less half the size
// and the bearing is the origin.
std::vector<Origin> osgTextOrigins(const osgText::Text& text) {
	std::vector<Origin> origins;
	const osg::Vec3Array& coords = *text.getCoords();

	for(const auto& [texture, quads] : text.getTextureGlyphQuadMap()) {
		const osg::DrawElements& triangles = *quads._primitives;

		for(std::size_t i = 0; i < quads._glyphs.size(); i++) {
			const osgText::Glyph& glyph = *quads._glyphs[i];

			if(glyph.getGlyphCode() == ' ') continue;

			const osg::Vec3& lt = coords[triangles.index(unsigned(6 * i))];
			const osg::Vec3& rb = coords[triangles.index(unsigned(6 * i + 2))];
			const osg::Vec2d center(0.5 * (double(lt.x()) + double(rb.x())), 0.5 * (double(lt.y()) + double(rb.y())));
			const osg::Vec2d half(0.5 * double(glyph.getWidth()), 0.5 * double(glyph.getHeight()));
			const osg::Vec2 bearing = glyph.getHorizontalBearing();

			origins.push_back({glyph.getGlyphCode(), center - (half + osg::Vec2d(bearing.x(), bearing.y())) * double(SIZE)});
		}
	}

	return origins;
}

std::vector<Origin> osgSlugOrigins(const osgSlug::Text& text) {
	std::vector<Origin> origins;

	for(const slughorn::Layer& layer : text.getComposite().layers) origins.push_back({layer.key.codepoint(), {layer.transform.x, layer.transform.y}});

	return origins;
}

std::string charactersOf(const std::vector<Origin>& line) {
	std::string s;

	for(const Origin& g : line) s += char(g.character);

	return s;
}

TEST(TextPort, SameLineBreaksAndGlyphOriginsAsOsgText) {
	osg::ref_ptr<osgText::Text> theirs = new osgText::Text;
	osg::ref_ptr<osgSlug::Text> ours = new osgSlug::Text;

	theirs->setFontResolution(256, 256);
	setUp(*theirs);
	setUp(*ours);

	const Lines expected = linesOf(osgTextOrigins(*theirs));
	const Lines got = linesOf(osgSlugOrigins(*ours));

	ASSERT_GE(expected.size(), 3u);
	ASSERT_EQ(got.size(), expected.size());
	EXPECT_EQ(ours->getLineCount(), theirs->getLineCount());

	// osgText's coords precede its alignment, which moves the text box's left (its quads', texel
	// margins included) to the origin: x is compared from each layout's first glyph.
	const double theirLeft = expected.begin()->second.front().at.x();
	const double ourLeft = got.begin()->second.front().at.x();
	double worst = 0;

	for(auto e = expected.begin(), g = got.begin(); e != expected.end(); ++e, ++g) {
		ASSERT_EQ(charactersOf(g->second), charactersOf(e->second)) << "line at " << e->first;

		for(std::size_t i = 0; i < e->second.size(); i++) {
			const osg::Vec2d ours(g->second[i].at.x() - ourLeft, g->second[i].at.y());
			const osg::Vec2d theirs(e->second[i].at.x() - theirLeft, e->second[i].at.y());

			worst = std::max(worst, (ours - theirs).length());
		}
	}

	std::printf("[ port     ] worst glyph origin offset from osgText's: %.4f of the character height\n", worst / SIZE);
	EXPECT_LT(worst, 0.02 * SIZE);
}

// The paragraph drawn at 1 px per unit, against the exact coverage of its glyphs' curves placed
// as the layers place them.
TEST(TextPort, OsgSlugImageIsNearExactCoverage) {
	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<osgSlug::Text> text = new osgSlug::Text;

		setUp(*text);
		text->setDrawPath(path == Path::SSBO ? osgSlug::ShapeDrawable::SSBO : osgSlug::ShapeDrawable::GL3);

		const osg::BoundingBox& box = text->getTextBoundingBox();
		// Pixel centers off the glyphs' horizontal edges (see test_text_placement.cpp).
		const slughorn::GridFrame frame{std::floor(box.xMin()) - 4.13, std::ceil(box.yMax()) + 4.37, 1, uint32_t(box.xMax() - box.xMin() + 8), uint32_t(box.yMax() - box.yMin() + 8)};
		const slughorn::Atlas& atlas = *text->getAtlas();
		slughorn::Curves curves;

		for(const slughorn::Layer& layer : text->getComposite().layers) {
			const double s = layer.scale;
			const double x = layer.transform.x, y = layer.transform.y;

			for(const slughorn::Curve& c : atlas.getShape(layer.key)->curves)
				curves.push_back({slughorn::cv(x + c.x1 * s), slughorn::cv(y + c.y1 * s), slughorn::cv(x + c.x2 * s), slughorn::cv(y + c.y2 * s), slughorn::cv(x + c.x3 * s),
					slughorn::cv(y + c.y3 * s)});
		}

		const std::vector<double> exact = slughorn::exact::coverage(curves, frame);
		osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(frame));
		const slughorn::render::Grid drawn = alphaGrid(*image, frame.width, frame.height);
		double sum = 0;

		for(std::size_t i = 0; i < exact.size(); i++) sum += std::abs(double(drawn.pixels[i]) - exact[i]);

		const double mae = sum / double(exact.size());

		std::printf("[ port     ] %s: MAE against exact coverage %.6f over %zu pixels\n", pathName(path), mae, exact.size());
		EXPECT_GT(*std::max_element(exact.begin(), exact.end()), 0.99);
		// Measured 0.002991 on both paths (llvmpipe).
		EXPECT_LT(mae, 0.0031) << pathName(path);
	}
}

} // namespace
