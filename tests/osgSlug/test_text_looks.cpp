// osgSlug::Text's looks from osgText: backdrops (drop shadows, the outline). Pixels against the CPU
// composite renderer on both drawable paths; the outline against the exact offset of the glyphs'
// curves.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>

#include <osg/Camera>
#include <osg/Notify>
#include <osgUtil/IntersectionVisitor>
#include <osgSlug/Text.hpp>
#include <osgText/Text>
#include <slughorn/composite_render.hpp>
#include <slughorn/exact_coverage.hpp>
#include <slughorn/path.hpp>
#include <slughorn/utf8.hpp>

#include "gl_harness.hpp"
#include "sans_font.hpp"

namespace {

using namespace osgSlug::test;
using osgSlug::Text;

osg::ref_ptr<Text> makeText(Path path, osgSlug::Font* font, const std::string& words, float height) {
	osg::ref_ptr<Text> text = new Text(font);

	text->setDrawPath(path == Path::SSBO ? osgSlug::ShapeDrawable::SSBO : osgSlug::ShapeDrawable::GL3);
	text->setCharacterSize(height);
	text->setColor({1, 0.8f, 0.2f, 1});
	text->setText(words);

	return text;
}

std::size_t lit(const slughorn::render::ColorGrid& grid) {
	return std::size_t(std::count_if(grid.pixels.begin(), grid.pixels.end(), [](const slughorn::Color& c) { return c.a > 0.5f; }));
}

TEST(TextBackdrop, EnumValuesAndDefaultsAreOsgText) {
	static_assert(int(Text::DROP_SHADOW_BOTTOM_RIGHT) == int(osgText::Text::DROP_SHADOW_BOTTOM_RIGHT));
	static_assert(int(Text::DROP_SHADOW_TOP_LEFT) == int(osgText::Text::DROP_SHADOW_TOP_LEFT));
	static_assert(int(Text::OUTLINE) == int(osgText::Text::OUTLINE));
	static_assert(int(Text::NONE) == int(osgText::Text::NONE));

	osg::ref_ptr<Text> ours = new Text;
	osg::ref_ptr<osgText::Text> theirs = new osgText::Text;

	EXPECT_EQ(int(ours->getBackdropType()), int(theirs->getBackdropType()));
	EXPECT_EQ(ours->getBackdropHorizontalOffset(), theirs->getBackdropHorizontalOffset());
	EXPECT_EQ(ours->getBackdropVerticalOffset(), theirs->getBackdropVerticalOffset());
	EXPECT_EQ(ours->getBackdropColor(), theirs->getBackdropColor());

	ours->setBackdropOffset(0.1f, 0.2f);
	EXPECT_EQ(ours->getBackdropHorizontalOffset(), 0.1f);
	EXPECT_EQ(ours->getBackdropVerticalOffset(), 0.2f);
	ours->setBackdropOffset();
	EXPECT_EQ(ours->getBackdropHorizontalOffset(), 0.07f);
	EXPECT_EQ(ours->getBackdropVerticalOffset(), 0.07f);

	try {
		ours->setBackdropOffset(std::nanf(""), 0);
		ADD_FAILURE() << "NaN accepted";
	} catch(const std::invalid_argument& e) {
		EXPECT_STREQ(e.what(), "osgSlug::Text::setBackdropOffset: (nan, 0.000000) is not finite");
	}
}

// Every drop shadow: each glyph layer again, under all glyphs, in the backdrop color, shifted by
// the offsets times the character size in the type's direction; drawn as the CPU renders it.
TEST(TextBackdrop, DropShadowsAreTheGlyphsShiftedUnderThem) {
	constexpr float SIZE = 24;
	const osg::Vec4 backdrop(0.1f, 0.3f, 0.9f, 0.8f);
	// Pixel centers off the glyphs' horizontal edges (see test_text_placement.cpp).
	const slughorn::GridFrame frame{-6.13, 30.37, 1, 112, 44};
	// Right and up per type, as osgText 3.6 shifts them.
	const int directions[8][2] = {{1, -1}, {1, 0}, {1, 1}, {0, -1}, {0, 1}, {-1, -1}, {-1, 0}, {-1, 1}};

	for(Path path : {Path::SSBO, Path::GL3}) {
		for(int type = Text::DROP_SHADOW_BOTTOM_RIGHT; type <= Text::DROP_SHADOW_TOP_LEFT; type++) {
			osg::ref_ptr<Text> text = makeText(path, sharedSans(), "Wg y", SIZE);
			const std::vector<slughorn::Layer> glyphs = text->getComposite().layers;

			text->setBackdropOffset(0.1f, 0.15f);
			text->setBackdropColor(backdrop);
			text->setBackdropType(Text::BackdropType(type));
			EXPECT_EQ(text->getBackdropType(), Text::BackdropType(type));

			const auto& layers = text->getComposite().layers;

			ASSERT_EQ(layers.size(), 2 * glyphs.size());

			for(std::size_t i = 0; i < glyphs.size(); i++) {
				const slughorn::Layer& shadow = layers[i];

				EXPECT_EQ(layers[glyphs.size() + i], glyphs[i]) << "glyph " << i;
				EXPECT_EQ(shadow.key, glyphs[i].key);
				EXPECT_EQ(shadow.color, (slughorn::Color{0.1f, 0.3f, 0.9f, 0.8f}));
				EXPECT_FLOAT_EQ(shadow.transform.x, slughorn::cv(double(glyphs[i].transform.x) + directions[type][0] * 0.1 * SIZE)) << "type " << type;
				EXPECT_FLOAT_EQ(shadow.transform.y, slughorn::cv(double(glyphs[i].transform.y) + directions[type][1] * double(0.15f) * SIZE)) << "type " << type;
			}

			const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*sharedSans()->getAtlas(), text->getComposite(), frame);
			osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(frame));

			ASSERT_GT(lit(expected), 300u);
			EXPECT_LE(worstChannelDifference(*image, expected), 3) << pathName(path) << " type " << type;
		}
	}
}

// --- The outline against exact geometry -----------------------------------------------------

double distanceSquared(double ax, double ay, double bx, double by) {
	return (ax - bx) * (ax - bx) + (ay - by) * (ay - by);
}

// The distance from (x, y) to a quadratic: the best of 16 samples, refined by Newton's method on
// the squared distance (one minimum near the best sample).
double distanceToCurve(const slughorn::Curve& c, double x, double y) {
	const auto point = [&c](double t, double& px, double& py) {
		const double u = 1 - t;

		px = u * u * c.x1 + 2 * u * t * c.x2 + t * t * c.x3;
		py = u * u * c.y1 + 2 * u * t * c.y2 + t * t * c.y3;
	};
	double best = std::numeric_limits<double>::max();
	double bestT = 0;

	for(int i = 0; i <= 16; i++) {
		double px, py;

		point(i / 16.0, px, py);

		if(distanceSquared(px, py, x, y) < best) {
			best = distanceSquared(px, py, x, y);
			bestT = i / 16.0;
		}
	}

	// B(t) = a t^2 + b t + p1; f(t) = |B - q|^2 / 2, f' = (B - q).B', f'' = B'.B' + (B - q).B''.
	const double ax = c.x1 - 2.0 * c.x2 + c.x3, ay = c.y1 - 2.0 * c.y2 + c.y3;
	const double bx = 2.0 * (c.x2 - c.x1), by = 2.0 * (c.y2 - c.y1);
	double t = bestT;

	for(int i = 0; i < 12; i++) {
		double px, py;

		point(t, px, py);

		const double dx = 2 * ax * t + bx, dy = 2 * ay * t + by;
		const double f1 = (px - x) * dx + (py - y) * dy;
		const double f2 = dx * dx + dy * dy + (px - x) * 2 * ax + (py - y) * 2 * ay;

		if(!(f2 > 0)) break;

		t = std::clamp(t - f1 / f2, 0.0, 1.0);
	}

	double px, py;

	point(t, px, py);

	return std::sqrt(std::min(best, distanceSquared(px, py, x, y)));
}

// The distance from (x, y) to the curves and the direction from the nearest point to (x, y).
struct Nearest {
	double distance;
	double nx;
	double ny;
};

Nearest nearest(const slughorn::Curves& curves, double x, double y) {
	Nearest n{std::numeric_limits<double>::max(), 0, 0};
	const slughorn::Curve* closest = nullptr;

	for(const slughorn::Curve& c : curves) {
		// No nearer than the control points' box (the curve lies in their hull).
		const double left = std::min({c.x1, c.x2, c.x3}), right = std::max({c.x1, c.x2, c.x3});
		const double bottom = std::min({c.y1, c.y2, c.y3}), top = std::max({c.y1, c.y2, c.y3});
		const double gx = std::max({left - x, 0.0, x - right}), gy = std::max({bottom - y, 0.0, y - top});

		if(std::hypot(gx, gy) >= n.distance) continue;

		const double d = distanceToCurve(c, x, y);

		if(d < n.distance) {
			n.distance = d;
			closest = &c;
		}
	}

	// The direction away from the curve: the gradient of the distance, by central differences.
	if(closest) {
		constexpr double H = 1e-7;

		n.nx = distanceToCurve(*closest, x + H, y) - distanceToCurve(*closest, x - H, y);
		n.ny = distanceToCurve(*closest, x, y + H) - distanceToCurve(*closest, x, y - H);

		const double length = std::hypot(n.nx, n.ny);

		n.nx /= length;
		n.ny /= length;
	}

	return n;
}

// The area of the unit pixel [-1/2, 1/2]^2 where n . u < s (n a unit vector).
double halfPlaneArea(double nx, double ny, double s) {
	std::vector<std::array<double, 2>> polygon = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
	std::vector<std::array<double, 2>> clipped;

	for(std::size_t i = 0; i < polygon.size(); i++) {
		const auto& a = polygon[i];
		const auto& b = polygon[(i + 1) % polygon.size()];
		const double da = nx * a[0] + ny * a[1] - s;
		const double db = nx * b[0] + ny * b[1] - s;

		if(da < 0) clipped.push_back(a);
		if((da < 0) != (db < 0)) clipped.push_back({a[0] + (b[0] - a[0]) * da / (da - db), a[1] + (b[1] - a[1]) * da / (da - db)});
	}

	double area = 0;

	for(std::size_t i = 0; i < clipped.size(); i++) {
		const auto& a = clipped[i];
		const auto& b = clipped[(i + 1) % clipped.size()];

		area += a[0] * b[1] - b[0] * a[1];
	}

	return std::abs(area) * 0.5;
}

// The offset s (pixels) of a straight edge with normal n whose inner side covers `coverage`.
double edgeOffset(double nx, double ny, double coverage) {
	double low = -1;
	double high = 1;

	for(int i = 0; i < 60; i++) {
		const double mid = 0.5 * (low + high);

		(halfPlaneArea(nx, ny, mid) < coverage ? low : high) = mid;
	}

	return 0.5 * (low + high);
}

// At 1000 px/em, the exact coverage of each glyph's outline shape against the exact offset of its
// curves: pixels farther than a pixel from the offset curve are fully in (nearer the glyph than
// the distance, or inside it) or fully out, and at every pixel the edge crosses, the edge that
// the coverage implies (a straight edge across the pixel along the distance's gradient) lies
// within 1/1024 em of the true offset distance from the glyph's curves.
TEST(TextBackdrop, OutlineIsTheExactOffsetOfTheCurvesAt1000PixelsPerEm) {
	constexpr double PPEM = 1000;
	constexpr float OFFSET = 0.07f;
	const double distance = double(OFFSET);
	osg::ref_ptr<osgSlug::Font> font = packedSans();
	const osgSlug::Atlas& atlas = *font->getAtlas();
	double worstEdge = 0;
	std::size_t edgePixels = 0;

	for(const char glyph : {'g', 'M', 'O', '&'}) {
		const slughorn::Key glyphKey(uint32_t{uint8_t(glyph)});
		const slughorn::Key key = osgSlug::Font::outlineKey(glyphKey, OFFSET);

		ASSERT_EQ(font->loadOutlines({glyphKey}, OFFSET), 1u);

		const slughorn::Shape* outline = atlas.getShape(key);
		const slughorn::Curves& curves = atlas.getShape(glyphKey)->curves;

		ASSERT_NE(outline, nullptr);
		EXPECT_EQ(key.name().rfind("outline:0.07:", 0), 0u) << key.str();

		// Two pixels beyond the outline's box.
		const slughorn::GridFrame frame{double(outline->bearingX) - 2 / PPEM, double(outline->bearingY) + 2 / PPEM, PPEM,
			uint32_t(std::ceil(double(outline->width) * PPEM)) + 4, uint32_t(std::ceil(double(outline->height) * PPEM)) + 4};
		const std::vector<double> coverage = slughorn::exact::coverage(outline->curves, frame);
		double worst = 0;
		int wrongInside = 0;
		int wrongOutside = 0;

		for(uint32_t row = 0; row < frame.height; row++) {
			for(uint32_t col = 0; col < frame.width; col++) {
				const double x = frame.left + (col + 0.5) / PPEM;
				const double y = frame.top - (row + 0.5) / PPEM;
				const double c = coverage[std::size_t(row) * frame.width + col];

				if(slughorn::exact::windingNumber(curves, x, y) != 0) {
					wrongInside += c < 1 - 1e-9;
					continue;
				}

				const Nearest n = nearest(curves, x, y);
				// Pixels from the center to where the offset curve should be, along the gradient.
				const double expected = (distance - n.distance) * PPEM;

				if(expected > 1) wrongInside += c < 1 - 1e-9;
				else if(expected < -1) wrongOutside += c > 1e-9;
				else if(c > 1e-9 && c < 1 - 1e-9) {
					worst = std::max(worst, std::abs(edgeOffset(n.nx, n.ny, c) - expected) / PPEM);
					edgePixels++;
				}
			}
		}

		std::printf("    '%c': %u x %u px, %zu outline curves, edge within %.3g em of the offset (%.3f px)\n", glyph, frame.width, frame.height,
			outline->curves.size(), worst, worst * PPEM);
		EXPECT_EQ(wrongInside, 0) << glyph;
		EXPECT_EQ(wrongOutside, 0) << glyph;
		EXPECT_LE(worst, 1.0 / 1024) << glyph;
		worstEdge = std::max(worstEdge, worst);
	}

	EXPECT_GT(edgePixels, 10000u);
	std::printf("    worst edge %.3g em over %zu edge pixels (bound %.3g em)\n", worstEdge, edgePixels, 1.0 / 1024);
}

// OUTLINE draws the outline shapes under all glyphs in the backdrop color, as the CPU renders them.
TEST(TextBackdrop, OutlineDrawsAsTheCpuRenderer) {
	const slughorn::GridFrame frame{-6.13, 36.37, 1, 168, 52};

	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<Text> text = makeText(path, sharedSans(), "Out line", 32);
		const std::vector<slughorn::Layer> glyphs = text->getComposite().layers;

		text->setBackdropColor({0.1f, 0.2f, 0.6f, 1});
		text->setBackdropOffset(0.08f, 0.5f);
		text->setBackdropType(Text::OUTLINE);

		const auto& layers = text->getComposite().layers;

		ASSERT_EQ(layers.size(), 2 * glyphs.size());

		for(std::size_t i = 0; i < glyphs.size(); i++) {
			EXPECT_EQ(layers[i].key, osgSlug::Font::outlineKey(glyphs[i].key, 0.08f));
			EXPECT_EQ(layers[i].transform, glyphs[i].transform);
			EXPECT_EQ(layers[glyphs.size() + i], glyphs[i]);
		}

		const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*sharedSans()->getAtlas(), text->getComposite(), frame);
		osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(frame));
		const std::size_t outlinePixels = std::size_t(std::count_if(expected.pixels.begin(), expected.pixels.end(),
			[](const slughorn::Color& c) { return c.a > 0.99f && c.b > 0.55f && c.r < 0.15f; }));

		EXPECT_GT(outlinePixels, 300u);
		EXPECT_LE(worstChannelDifference(*image, expected), 3) << pathName(path);
	}
}

// Outlines load on demand into a packed atlas, once per glyph and width for every Text, under
// keys apart from the glyphs'.
TEST(TextBackdrop, OutlinesLoadOnDemandAndAreShared) {
	osg::ref_ptr<osgSlug::Font> font = packedSans();
	osgSlug::Atlas& atlas = *font->getAtlas();
	const std::size_t glyphs = atlas.shapes().size();
	osg::ref_ptr<Text> a = makeText(Path::SSBO, font.get(), "abca", 20);

	a->setBackdropType(Text::OUTLINE);
	// a, b, c: packed at once, for the next frame.
	EXPECT_EQ(atlas.shapes().size(), glyphs + 3);
	EXPECT_EQ(atlas.builtShapeCount(), glyphs + 3);

	osg::ref_ptr<Text> b = makeText(Path::GL3, font.get(), "cab", 40);

	b->setBackdropType(Text::OUTLINE);
	EXPECT_EQ(atlas.shapes().size(), glyphs + 3);

	b->setBackdropOffset(0.05f);
	EXPECT_EQ(atlas.shapes().size(), glyphs + 6);
	EXPECT_NE(osgSlug::Font::outlineKey('a', 0.05f), osgSlug::Font::outlineKey('a', 0.07f));
	EXPECT_EQ(osgSlug::Font::outlineKey('a', 0.05f).str(), "outline:0.05:U+0061");

	try {
		font->loadOutlines({'a'}, 0);
		ADD_FAILURE() << "distance 0 accepted";
	} catch(const std::invalid_argument& e) {
		EXPECT_STREQ(e.what(), "osgSlug::Font::loadOutlines: the distance 0.000000 must be finite and > 0");
	}
}

// --- Draw modes ---------------------------------------------------------------------------------

TEST(TextDrawMode, EnumValuesAndDefaultsAreOsgText) {
	static_assert(int(Text::TEXT) == int(osgText::TextBase::TEXT));
	static_assert(int(Text::BOUNDINGBOX) == int(osgText::TextBase::BOUNDINGBOX));
	static_assert(int(Text::FILLEDBOUNDINGBOX) == int(osgText::TextBase::FILLEDBOUNDINGBOX));
	static_assert(int(Text::ALIGNMENT) == int(osgText::TextBase::ALIGNMENT));

	osg::ref_ptr<Text> ours = new Text;
	osg::ref_ptr<osgText::Text> theirs = new osgText::Text;

	EXPECT_EQ(ours->getDrawMode(), theirs->getDrawMode());
	EXPECT_EQ(ours->getBoundingBoxMargin(), theirs->getBoundingBoxMargin());
	EXPECT_EQ(ours->getBoundingBoxColor(), theirs->getBoundingBoxColor());

	try {
		ours->setBoundingBoxMargin(INFINITY);
		ADD_FAILURE() << "infinity accepted";
	} catch(const std::invalid_argument& e) {
		EXPECT_STREQ(e.what(), "osgSlug::Text::setBoundingBoxMargin: inf is not finite");
	}
}

// The box of a layer's shape (no expand), in local units.
slughorn::Quad quadOf(const Text& text, const slughorn::Layer& layer) {
	return text.getAtlas()->getShape(layer.key)->computeQuad(layer.transform, layer.scale, 0);
}

// Each draw mode bit and their union: the filled box is the text box grown by the margin (and by
// the shadow on its side), the frame's lines are centered on its edges, the cross lies at the
// alignment point, all under the glyphs and drawn as the CPU renders them.
TEST(TextDrawMode, BoxFrameAndCrossDrawAsTheCpuRenderer) {
	constexpr float SIZE = 24;
	constexpr float MARGIN = 3;
	const slughorn::GridFrame frame{-52.13, 24.37, 1, 104, 48};
	const osg::Vec4 boxColor(0.2f, 0.6f, 0.3f, 0.7f);
	const unsigned int modes[] = {Text::FILLEDBOUNDINGBOX, Text::BOUNDINGBOX, Text::ALIGNMENT, Text::TEXT | Text::BOUNDINGBOX | Text::FILLEDBOUNDINGBOX | Text::ALIGNMENT};

	for(Path path : {Path::SSBO, Path::GL3}) {
		for(const unsigned int mode : modes) {
			for(const bool shadow : {false, true}) {
				osg::ref_ptr<Text> text = makeText(path, sharedSans(), "Box gy", SIZE);
				const std::string what = std::string(pathName(path)) + " mode " + std::to_string(mode) + (shadow ? " with a shadow" : "");

				text->setAlignment(Text::CENTER_CENTER);
				text->setBoundingBoxMargin(MARGIN);
				text->setBoundingBoxColor(boxColor);
				text->setBackdropOffset(0.1f, 0.2f);
				text->setBackdropType(shadow ? Text::DROP_SHADOW_BOTTOM_RIGHT : Text::NONE);

				const std::size_t textLayers = text->getComposite().layers.size();
				const osg::BoundingBox box = text->getTextBoundingBox();

				text->setDrawMode(mode);
				EXPECT_EQ(text->getDrawMode(), mode);

				const auto& layers = text->getComposite().layers;
				const std::size_t decorations = std::size_t(std::popcount(mode & ~unsigned(Text::TEXT)));

				ASSERT_EQ(layers.size(), decorations + (mode & Text::TEXT ? textLayers : 0)) << what;

				std::size_t i = 0;

				// Shadows reach 0.1 * 24 right and 0.2 * 24 down.
				const double right = shadow ? 2.4 : 0;
				const double down = shadow ? 4.8 : 0;

				if(mode & Text::FILLEDBOUNDINGBOX) {
					const slughorn::Quad q = quadOf(*text, layers[i]);

					EXPECT_NEAR(q.x0, box.xMin() - MARGIN, 1e-4) << what;
					EXPECT_NEAR(q.x1, box.xMax() + MARGIN + right, 1e-4) << what;
					EXPECT_NEAR(q.y0, box.yMin() - MARGIN - down, 1e-4) << what;
					EXPECT_NEAR(q.y1, box.yMax() + MARGIN, 1e-4) << what;
					EXPECT_EQ(layers[i].color, (slughorn::Color{0.2f, 0.6f, 0.3f, 0.7f}));
					i++;
				}

				if(mode & Text::BOUNDINGBOX) {
					const slughorn::Quad q = quadOf(*text, layers[i]);
					const double half = 0.5 * SIZE / 32;

					EXPECT_NEAR(q.x0, box.xMin() - MARGIN - half, 1e-4) << what;
					EXPECT_NEAR(q.x1, box.xMax() + MARGIN + right + half, 1e-4) << what;
					EXPECT_NEAR(q.y0, box.yMin() - MARGIN - down - half, 1e-4) << what;
					EXPECT_NEAR(q.y1, box.yMax() + MARGIN + half, 1e-4) << what;
					EXPECT_EQ(layers[i].color, (slughorn::Color{1, 1, 1, 1}));
					i++;
				}

				if(mode & Text::ALIGNMENT) {
					const slughorn::Quad q = quadOf(*text, layers[i]);

					EXPECT_NEAR(q.x0, -SIZE / 2, 1e-4) << what;
					EXPECT_NEAR(q.x1, SIZE / 2, 1e-4) << what;
					EXPECT_NEAR(q.y0, -SIZE / 2, 1e-4) << what;
					EXPECT_NEAR(q.y1, SIZE / 2, 1e-4) << what;
					i++;
				}

				const slughorn::render::ColorGrid expected = slughorn::render::renderComposite(*sharedSans()->getAtlas(), text->getComposite(), frame);
				osg::ref_ptr<osg::Image> image = render(geodeOf(text.get()).get(), View::ortho(frame));

				ASSERT_GT(std::count_if(expected.pixels.begin(), expected.pixels.end(), [](const slughorn::Color& c) { return c.a > 0.1f; }), 40) << what;
				EXPECT_LE(worstChannelDifference(*image, expected), 3) << what;
			}
		}
	}
}

// --- Input ------------------------------------------------------------------------------------

// What setText warns while `call` runs (setText never throws: it runs in update callbacks).
std::string warningsOf(const std::function<void()>& call) {
	osg::ref_ptr<NoticeLog> log = new NoticeLog;
	osg::ref_ptr<osg::NotifyHandler> previous = osg::getNotifyHandler();

	osg::setNotifyHandler(log.get());
	EXPECT_NO_THROW(call());
	osg::setNotifyHandler(previous.get());

	return log->text();
}

// osgText's input forms all become UTF-8 text; values that are no scalar value draw U+FFFD and
// are named.
TEST(TextInput, OsgTextEncodingsWideCharactersAndStrings) {
	osg::ref_ptr<Text> text = new Text(sharedSans());
	const std::string fffd = "\xEF\xBF\xBD";

	// Latin-1 bytes as osgText's ASCII takes them, UTF-16 little-endian, UTF-32 big-endian.
	EXPECT_EQ(warningsOf([&] { text->setText(std::string("\xE9t\xE9"), osgText::String::ENCODING_ASCII); }), "");
	EXPECT_EQ(text->getText(), "\xC3\xA9t\xC3\xA9");
	text->setText(std::string("A\0\xE9\0", 4), osgText::String::ENCODING_UTF16_LE);
	EXPECT_EQ(text->getText(), "A\xC3\xA9");
	text->setText(std::string("\0\0\0W\0\0\x26\x03", 8), osgText::String::ENCODING_UTF32_BE);
	EXPECT_EQ(text->getText(), "W\xE2\x98\x83");
	// UTF-8 through the encoding repairs as setText(utf8) does.
	EXPECT_NE(warningsOf([&] { text->setText(std::string("a\xC3z"), osgText::String::ENCODING_UTF8); }).find("malformed UTF-8 at byte 1 replaced by U+FFFD"), std::string::npos);
	EXPECT_EQ(text->getText(), "a" + fffd + "z");

	// A UTF-32 surrogate, which osgText's decoder passes on (it leaves out values past U+10FFFF).
	const std::string invalid = warningsOf([&] { text->setText(std::string("\0\0\0b" "\0\0\xD8\0", 8), osgText::String::ENCODING_UTF32_BE); });

	EXPECT_EQ(text->getText(), "b" + fffd);
	EXPECT_EQ(invalid, "osgSlug::Text::setText: no Unicode scalar value at index 1 replaced by U+FFFD\n");

	text->setText(L"W\u00e9!");
	EXPECT_EQ(text->getText(), "W\xC3\xA9!");
	ASSERT_EQ(text->getComposite().layers.size(), 3u);
	EXPECT_EQ(text->getComposite().layers[1].key, slughorn::Key(0xE9u));
	text->setText(static_cast<const wchar_t*>(nullptr));
	EXPECT_EQ(text->getText(), "");

	osgText::String codepoints;

	for(const unsigned int c : {0x41u, 0xD800u, 0x110000u, 0x42u}) codepoints.push_back(c);

	EXPECT_EQ(warningsOf([&] { text->setText(codepoints); }), "osgSlug::Text::setText: no Unicode scalar value at index 1 (and 1 more values) replaced by U+FFFD\n");
	EXPECT_EQ(text->getText(), "A" + fffd + fffd + "B");
	// U+FFFD is drawn: the font has it (sharedFont loads glyphs on demand).
	EXPECT_EQ(text->getComposite().layers.size(), 4u);
}

// --- Picking ----------------------------------------------------------------------------------

// What pick() answers when the ray hits nothing.
constexpr std::size_t NO_HIT = std::numeric_limits<std::size_t>::max() - 1;

// What a real LineSegmentIntersector says of a ray through local point (x, y) of the text's plane.
std::size_t pick(Text& text, double x, double y) {
	osg::Matrix placement;

	text.computeMatrix(placement);

	const osg::Vec3d point = osg::Vec3d(x, y, 0) * placement;
	const osg::Vec3d normal = osg::Matrix::transform3x3(osg::Vec3d(0, 0, 1), placement);
	osg::ref_ptr<osgUtil::LineSegmentIntersector> picker = new osgUtil::LineSegmentIntersector(point + normal * 10.0, point - normal * 10.0);
	osgUtil::IntersectionVisitor visitor(picker.get());
	osg::ref_ptr<osg::Geode> geode = geodeOf(&text);

	geode->accept(visitor);

	return picker->containsIntersections() ? text.getCharacterIndex(picker->getFirstIntersection()) : NO_HIT;
}

// A glyph layer's ink center (local units).
osg::Vec2d inkCenter(const Text& text, const slughorn::Layer& layer) {
	const slughorn::Quad q = quadOf(text, layer);

	return {0.5 * (double(q.x0) + double(q.x1)), 0.5 * (double(q.y0) + double(q.y1))};
}

// A hit on a glyph answers the byte index of its cluster's first character: a ligature's first,
// a space's (which draws nothing), a color glyph's for each of its layers, and each glyph of a
// mixed-direction line its own, through a placement.
TEST(TextPicking, IntersectorHitsAnswerTheClusterOfTheGlyph) {
	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<Text> text = makeText(path, sharedSans(), "fi x", 20);

		text->setPosition({10, 20, 30});
		text->setAxisAlignment(Text::XZ_PLANE);
		text->setAlignment(Text::CENTER_CENTER);
		text->setBackdropType(Text::OUTLINE);
		text->setDrawMode(Text::TEXT | Text::FILLEDBOUNDINGBOX);

		// Box, two outlines, then the glyphs "fi" (the ligature) and "x".
		const auto& layers = text->getComposite().layers;

		ASSERT_EQ(layers.size(), 5u);
		ASSERT_EQ(layers[3].key, slughorn::Key(0xFB01u));

		const double ligatureEnd = double(layers[3].transform.x) + double(sharedSans()->getAtlas()->getShape(layers[3].key)->advance) * 20;
		const double y = inkCenter(*text, layers[4]).y();

		EXPECT_EQ(pick(*text, inkCenter(*text, layers[3]).x(), y), 0u) << pathName(path);
		EXPECT_EQ(pick(*text, 0.5 * (ligatureEnd + double(layers[4].transform.x)), y), 2u) << pathName(path) << " the space";
		EXPECT_EQ(pick(*text, inkCenter(*text, layers[4]).x(), y), 3u) << pathName(path);
		// Below the line's slot, and left of the text: nothing.
		EXPECT_EQ(pick(*text, inkCenter(*text, layers[4]).x(), y - 30), NO_HIT);
		EXPECT_EQ(pick(*text, double(text->getTextBoundingBox().xMin()) - 1, y), NO_HIT);
	}

	// Mixed directions: each glyph of "abc <alef bet gimel> 123 def", wherever bidi puts it.
	const std::string mixed = "abc \xD7\x90\xD7\x91\xD7\x92 123 def";
	osg::ref_ptr<Text> text = makeText(Path::SSBO, sharedSans(), mixed, 20);
	std::size_t checked = 0;

	for(const slughorn::Layer& layer : text->getComposite().layers) {
		const std::string utf8 = slughorn::encodeUtf8({layer.key.codepoint()}).text;
		const osg::Vec2d center = inkCenter(*text, layer);

		EXPECT_EQ(pick(*text, center.x(), center.y()), mixed.find(utf8)) << layer.key.str();
		checked++;
	}

	EXPECT_EQ(checked, 12u);
}

// SCREEN-aligned texts, in object size and in SCREEN_COORDS, picked in window coordinates below
// a perspective camera from two distances (the Text a child of the camera: OSG 3.6.5's
// IntersectionVisitor visits a Geode's drawables only through their bound and primitives,
// without the camera): a ray through where that camera shows a glyph (the
// text faces it, so the glyph lies at the position's window point plus its local offset times
// the pixels per local unit there: 1 for SCREEN_COORDS) answers that glyph, a ray three
// character heights above it nothing.
TEST(TextPicking, ScreenAlignedTextsPickWhereEachCameraDrawsThem) {
	constexpr double WIDTH = 200, HEIGHT = 150, SIZE = 20;
	const osg::Vec3d position(10, 20, 30);

	for(Text::CharacterSizeMode mode : {Text::SCREEN_COORDS, Text::OBJECT_COORDS}) {
		osg::ref_ptr<Text> text = makeText(Path::SSBO, sharedSans(), "abc def", float(SIZE));

		text->setPosition(position);
		text->setAxisAlignment(Text::SCREEN);
		text->setCharacterSizeMode(mode);

		// 'd' (byte 4): the fourth drawn layer.
		const osg::Vec2d d = inkCenter(*text, text->getComposite().layers[3]);

		for(double distance : {150.0, 600.0}) {
			osg::ref_ptr<osg::Camera> camera = new osg::Camera;
			const osg::Vec3d eye = position + osg::Vec3d(0.3, -0.8, 0.52) * distance;

			camera->setViewport(0, 0, int(WIDTH), int(HEIGHT));
			camera->setViewMatrixAsLookAt(eye, position + osg::Vec3d(2, 0, 1), osg::Vec3d(0, 0, 1));
			camera->setProjectionMatrixAsPerspective(40, WIDTH / HEIGHT, 1, 5000);
			camera->addChild(text.get());

			const osg::Matrixd& projection = camera->getProjectionMatrix();
			const osg::Vec3d inEye = position * camera->getViewMatrix();
			const osg::Vec3d ndc = position * camera->getViewMatrix() * projection;
			const double pixelsPerUnit = mode == Text::SCREEN_COORDS ? 1.0 : projection(1, 1) * 0.5 * HEIGHT / -inEye.z();
			const double wx = (ndc.x() + 1) * 0.5 * WIDTH + d.x() * pixelsPerUnit;
			const double wy = (ndc.y() + 1) * 0.5 * HEIGHT + d.y() * pixelsPerUnit;
			const auto pickAt = [&](double x, double y) {
				osg::ref_ptr<osgUtil::LineSegmentIntersector> picker = new osgUtil::LineSegmentIntersector(osgUtil::Intersector::WINDOW, x, y);
				osgUtil::IntersectionVisitor visitor(picker.get());

				camera->accept(visitor);

				return picker->containsIntersections() ? text->getCharacterIndex(picker->getFirstIntersection()) : NO_HIT;
			};

			ASSERT_GT(wx, 0);
			ASSERT_LT(wx, WIDTH);
			EXPECT_EQ(pickAt(wx, wy), 4u) << "mode " << mode << " at " << distance;
			EXPECT_EQ(pickAt(wx, wy + 3 * SIZE * pixelsPerUnit), NO_HIT) << "mode " << mode << " at " << distance;
		}
	}
}

// A color glyph of several layers is one cell: every layer answers its index.
TEST(TextPicking, ColorGlyphLayersAnswerOneIndex) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
	osg::ref_ptr<osgSlug::Font> emoji = new osgSlug::Font(SLUGHORN_DATA_DIR "/SlughornTestCOLRv0.ttf", atlas.get());

	ASSERT_EQ(emoji->loadColor({0xE000, 0xE001}), 2u);
	atlas->build();
	atlas->packTextures();

	osg::ref_ptr<Text> text = makeText(Path::SSBO, emoji.get(), "\xEE\x80\x80\xEE\x80\x81", 32);
	const auto& layers = text->getComposite().layers;

	// U+E000: square + disc (byte 0); U+E001: square, bar, disc (byte 3).
	ASSERT_EQ(layers.size(), 5u);

	for(std::size_t i = 0; i < layers.size(); i++) {
		const osg::Vec2d center = inkCenter(*text, layers[i]);

		EXPECT_EQ(pick(*text, center.x(), center.y()), i < 2 ? 0u : 3u) << "layer " << i;
	}
}

} // namespace
