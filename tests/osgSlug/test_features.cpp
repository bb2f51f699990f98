#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include <osgSlug/GL3ShapeDrawable.hpp>
#include <slughorn/composite_render.hpp>
#include <slughorn/gradient.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <osgUtil/IntersectionVisitor>
#include <osgUtil/LineSegmentIntersector>

#include "../slughorn/test_shapes.hpp"
#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;
using slughorn::slug_t;

constexpr int SIZE = 64;
constexpr double PPEM = 32; // the views below show [-0.5, 1.5]^2 em in 64 x 64 pixels

// An atlas of a unit square ("square", em [0, 1]^2) and a disc ("disc"), plus gradients:
// 1 linear along x, 2 radial about the center with an inner radius, 3 a full sweep, 4 to 7
// spreads and two-circle radials (below).
osgSlug::Atlas* shapeAtlas() {
	static osg::ref_ptr<osgSlug::Atlas> atlas = [] {
		osg::ref_ptr<osgSlug::Atlas> a = new osgSlug::Atlas(256);
		slughorn::Atlas::ShapeInfo square;
		slughorn::Atlas::ShapeInfo disc;

		square.curves = slughorn::test::rectangle(0, 0, 1, 1);
		disc.curves = slughorn::test::circle(0.5, 0.5, 0.5, 16);
		a->addShape(slughorn::Key("square"), square);
		a->addShape(slughorn::Key("disc"), disc);

		const std::vector<slughorn::GradientStop> stops = {{0.0f, {1, 0, 0, 1}}, {0.5f, {0, 1, 0, 0.5f}}, {1.0f, {0, 0, 1, 1}}};

		a->addGradient({slughorn::GradientInfo::Type::Linear, stops, slughorn::buildLinearGradientMatrix(0, 0, 1, 0), 0});
		a->addGradient({slughorn::GradientInfo::Type::Radial, stops, slughorn::buildRadialGradientMatrix(0.5f, 0.5f, 0.5f), 0.2f});
		a->addGradient({slughorn::GradientInfo::Type::Sweep, stops, slughorn::buildSweepGradientMatrix(0.5f, 0.5f, 0.3f, slug_t(2 * std::numbers::pi)), 0});
		// 4, 5: linear reflect and repeat over a quarter of the square; 6: a two-circle radial,
		// focus inside, repeating; 7: one whose focus lies outside (a cone; padded).
		a->addGradient({slughorn::GradientInfo::Type::Linear, stops, slughorn::buildLinearGradientMatrix(0.1f, 0.2f, 0.35f, 0.3f), 0, 0, 0,
			slughorn::GradientInfo::Spread::Reflect});
		a->addGradient({slughorn::GradientInfo::Type::Linear, stops, slughorn::buildLinearGradientMatrix(0.1f, 0.2f, 0.35f, 0.3f), 0, 0, 0,
			slughorn::GradientInfo::Spread::Repeat});
		a->addGradient({slughorn::GradientInfo::Type::Radial, stops, slughorn::buildRadialGradientMatrix(0.5f, 0.5f, 0.3f), 0.1f, 0.4f, -0.3f,
			slughorn::GradientInfo::Spread::Repeat});
		a->addGradient({slughorn::GradientInfo::Type::AffineRadial, stops,
			slughorn::buildRadialGradientMatrix(0.4f, 0.5f, 0.25f) * slughorn::Matrix{1, 0.2f, 0, 1, 0, 0}, 0, 1.2f, 0.9f});
		a->build();
		a->packTextures();

		return a;
	}();

	return atlas.get();
}

const slughorn::GridFrame FRAME{-0.5, 1.5, PPEM, SIZE, SIZE};

slughorn::Layer layerOf(const char* key, slughorn::Color color, slug_t x = 0, slug_t y = 0, uint32_t gradient = 0) {
	slughorn::Layer layer;

	layer.key = slughorn::Key(key);
	layer.color = color;
	layer.transform = {x, y, 0};
	layer.gradientId = gradient;

	return layer;
}

osg::ref_ptr<osg::Image> draw(osg::Drawable* drawable, const View& view = View::ortho(FRAME)) {
	return render(geodeOf(drawable).get(), view);
}

// The em-space center of pixel (row from the top, col) of FRAME.
osg::Vec2d pixelCenter(int row, int col) {
	return {FRAME.left + (col + 0.5) / PPEM, FRAME.top - (row + 0.5) / PPEM};
}

// Premultiplied color of a gradient at an em point, straight from the stops (double precision).
osg::Vec4d gradientColor(const slughorn::GradientInfo& g, osg::Vec2d p) {
	const slughorn::Matrix& m = g.transform;
	const double qx = m.xx * p.x() + m.xy * p.y() + m.x0;
	const double qy = m.yx * p.x() + m.yy * p.y() + m.y0;
	double t = qx;

	if(g.type == slughorn::GradientInfo::Type::Radial) t = (std::hypot(qx, qy) - g.innerRadius) / (1.0 - g.innerRadius);

	if(g.type == slughorn::GradientInfo::Type::Sweep) {
		double angle = std::atan2(qy, qx);

		if(angle < 0) angle += 2 * std::numbers::pi;

		t = angle * std::sqrt(std::abs(double(m.xx) * m.yy - double(m.xy) * m.yx)) / (2 * std::numbers::pi);
	}

	t = std::clamp(t, 0.0, 1.0);

	std::size_t i = 0;

	while(i + 2 < g.stops.size() && t > g.stops[i + 1].t) i++;

	const slughorn::GradientStop& a = g.stops[i];
	const slughorn::GradientStop& b = g.stops[i + 1];
	const double f = std::clamp((t - a.t) / (double(b.t) - a.t), 0.0, 1.0);
	const auto premultiplied = [](const slughorn::Color& c) { return osg::Vec4d(c.r * c.a, c.g * c.a, c.b * c.a, c.a); };

	return premultiplied(a.color) * (1.0 - f) + premultiplied(b.color) * f;
}

class Features: public testing::TestWithParam<Path> {};

// Inside the square every gradient matches its definition within 3/255 (the ramp is RGBA8).
TEST_P(Features, GradientsOfEachTypeMatchTheirDefinition) {
	osgSlug::Atlas* atlas = shapeAtlas();

	for(uint32_t id = 1; id <= 3; id++) {
		slughorn::CompositeShape c;

		c.layers.push_back(layerOf("square", {1, 1, 1, 1}, 0, 0, id));

		osg::ref_ptr<osg::Image> image = draw(makeDrawable(GetParam(), atlas, c).get());
		const slughorn::GradientInfo& g = atlas->gradients()[id - 1];
		int worst = 0;
		int checked = 0;

		for(int row = 0; row < SIZE; row++) {
			for(int col = 0; col < SIZE; col++) {
				const osg::Vec2d p = pixelCenter(row, col);

				// Interior pixels only, and off the sweep's seam (its start ray, at 0.3 rad).
				if(p.x() < 1.0 / PPEM || p.x() > 1 - 1.0 / PPEM || p.y() < 1.0 / PPEM || p.y() > 1 - 1.0 / PPEM) continue;

				if(id == 3) {
					const double angle = std::atan2(p.y() - 0.5, p.x() - 0.5) - 0.3;

					if(std::abs(std::sin(angle)) * std::hypot(p.x() - 0.5, p.y() - 0.5) < 2.0 / PPEM && std::cos(angle) > 0) continue;
				}

				const osg::Vec4d want = gradientColor(g, p);

				for(unsigned ch = 0; ch < 4; ch++) worst = std::max(worst, std::abs(int(std::lround(want[ch] * 255)) - int(image->data(unsigned(col), unsigned(SIZE - 1 - row))[ch])));

				checked++;
			}
		}

		std::printf("    %s gradient %u: max %d/255 over %d pixels\n", pathName(GetParam()), id, worst, checked);
		EXPECT_GT(checked, 700);
		EXPECT_LE(worst, 3) << "gradient " << id;
	}
}

// Spreads and two-circle radials: every interior pixel within 2/255 (measured 1) of the ramp at the CPU's
// spread t (slughorn::render::sampleGradient), transparent where no circle passes; pixels
// within a pixel of a repeat's restart or a cone's edge are left out (float and double may put
// them on either side). The variant compiles the spread and focal code only for these layers.
TEST_P(Features, SpreadsAndFocalRadialsMatchTheCpu) {
	osgSlug::Atlas* atlas = shapeAtlas();

	for(uint32_t id = 4; id <= 7; id++) {
		slughorn::CompositeShape c;

		c.layers.push_back(layerOf("square", {1, 1, 1, 1}, 0, 0, id));

		osg::ref_ptr<osg::Drawable> drawable = makeDrawable(GetParam(), atlas, c);
		osg::ref_ptr<osg::Image> image = draw(drawable.get());
		const slughorn::GradientInfo& g = atlas->gradients()[id - 1];
		const bool repeats = g.spread == slughorn::GradientInfo::Spread::Repeat;
		const osg::StateSet* stateSet = drawable->getStateSet();
		int worst = 0, checked = 0, unpainted = 0;

		ASSERT_TRUE(stateSet);
		EXPECT_EQ(stateSet->getDefinePair("OSGSLUG_SPREAD") != nullptr, g.spread != slughorn::GradientInfo::Spread::Pad) << id;
		EXPECT_EQ(stateSet->getDefinePair("OSGSLUG_FOCAL") != nullptr, g.focalX != 0 || g.focalY != 0) << id;

		for(int row = 0; row < SIZE; row++) {
			for(int col = 0; col < SIZE; col++) {
				const osg::Vec2d p = pixelCenter(row, col);

				if(p.x() < 1.0 / PPEM || p.x() > 1 - 1.0 / PPEM || p.y() < 1.0 / PPEM || p.y() > 1 - 1.0 / PPEM) continue;

				const double t = slughorn::render::gradientParameter(g, p.x(), p.y());
				bool edge = false;

				for(const osg::Vec2d& d : {osg::Vec2d(1, 0), osg::Vec2d(-1, 0), osg::Vec2d(0, 1), osg::Vec2d(0, -1)}) {
					const osg::Vec2d q = p + d * (1.0 / PPEM);
					const double u = slughorn::render::gradientParameter(g, q.x(), q.y());

					edge = edge || std::isnan(u) != std::isnan(t) || (repeats && std::floor(u) != std::floor(t));
				}

				if(edge) continue;

				const slughorn::Color want = slughorn::render::sampleGradient(*atlas, id, p.x(), p.y());
				const unsigned char* got = image->data(unsigned(col), unsigned(SIZE - 1 - row));

				const slug_t channels[] = {want.r, want.g, want.b, want.a};

				for(int ch = 0; ch < 4; ch++) worst = std::max(worst, std::abs(int(std::lround(channels[ch] * 255)) - int(got[ch])));

				checked++;
				unpainted += std::isnan(t);
			}
		}

		std::printf("    %s gradient %u: max %d/255 over %d pixels (%d unpainted)\n", pathName(GetParam()), id, worst, checked, unpainted);
		EXPECT_GT(checked, 500) << "gradient " << id;
		EXPECT_LE(worst, 2) << "gradient " << id;
		// The cone leaves part of the square unpainted; the others paint it all.
		EXPECT_EQ(unpainted > 100, id == 7) << "gradient " << id;
	}
}

// Two overlapping translucent layers composite as premultiplied "over", in layer order.
TEST_P(Features, TranslucentLayersCompositePremultiplied) {
	osgSlug::Atlas* atlas = shapeAtlas();
	slughorn::CompositeShape c;
	const slughorn::Color red{1, 0, 0, 0.5f};
	const slughorn::Color blue{0, 0.2f, 1, 0.6f};

	c.layers.push_back(layerOf("square", red, 0, 0));
	c.layers.push_back(layerOf("disc", blue, 0.3f, 0.3f));

	osg::ref_ptr<osg::Image> image = draw(makeDrawable(GetParam(), atlas, c).get());
	const slughorn::render::Sampler square = slughorn::render::decode(*atlas, slughorn::Key("square"));
	const slughorn::render::Sampler disc = slughorn::render::decode(*atlas, slughorn::Key("disc"));
	int worst = 0;

	for(int row = 0; row < SIZE; row++) {
		for(int col = 0; col < SIZE; col++) {
			const osg::Vec2d p = pixelCenter(row, col);
			const double a = square.renderSampleBanded(slughorn::cv(p.x()), slughorn::cv(p.y()), PPEM).fill;
			const double b = disc.renderSampleBanded(slughorn::cv(p.x() - 0.3), slughorn::cv(p.y() - 0.3), PPEM).fill;
			const osg::Vec4d src(blue.r * blue.a * b, blue.g * blue.a * b, blue.b * blue.a * b, blue.a * b);
			const osg::Vec4d dst(red.r * red.a * a, 0, 0, red.a * a);
			const osg::Vec4d want = src + dst * (1.0 - src.w());

			for(unsigned ch = 0; ch < 4; ch++) worst = std::max(worst, std::abs(int(std::lround(want[ch] * 255)) - int(image->data(unsigned(col), unsigned(SIZE - 1 - row))[ch])));
		}
	}

	EXPECT_LE(worst, 2);
}

// setLayerColor + dirtyLayers(i) changes exactly the pixels of layer i and, on the SSBO path,
// marks only layer i's range of the layer buffer for upload.
TEST_P(Features, SetLayerColorChangesOnlyThatLayer) {
	osgSlug::Atlas* atlas = shapeAtlas();
	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("square", {1, 1, 1, 1}, -0.4f, -0.4f));
	c.layers.push_back(layerOf("disc", {1, 1, 1, 1}, 0.6f, 0.6f));

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(GetParam(), atlas, c);
	osg::ref_ptr<osg::Image> before = draw(drawable.get());
	std::vector<unsigned> counts;

	if(auto* ssbo = dynamic_cast<osgSlug::SSBOShapeDrawable*>(drawable.get())) {
		for(const auto& data : ssbo->getLayerBuffer()) counts.push_back(data->getModifiedCount());
	}

	drawable->setLayerColor(1, {0, 1, 0, 1});
	drawable->dirtyLayers(1);

	if(auto* ssbo = dynamic_cast<osgSlug::SSBOShapeDrawable*>(drawable.get())) {
		EXPECT_EQ(ssbo->getLayerBuffer()[0]->getModifiedCount(), counts[0]);
		EXPECT_EQ(ssbo->getLayerBuffer()[1]->getModifiedCount(), counts[1] + 1);
	}

	osg::ref_ptr<osg::Image> after = draw(drawable.get());
	int changed = 0;

	for(int row = 0; row < SIZE; row++) {
		for(int col = 0; col < SIZE; col++) {
			const unsigned char* b = before->data(unsigned(col), unsigned(SIZE - 1 - row));
			const unsigned char* a = after->data(unsigned(col), unsigned(SIZE - 1 - row));
			const osg::Vec2d p = pixelCenter(row, col);
			// The disc layer covers [0.6, 1.6]^2 em; only there may red and blue go.
			const bool inDisc = p.x() > 0.6 - 1.0 / PPEM && p.y() > 0.6 - 1.0 / PPEM;

			if(!inDisc) EXPECT_TRUE(std::equal(b, b + 4, a)) << "pixel " << row << "," << col;
			else if(a[0] != b[0]) changed++;

			EXPECT_EQ(a[1], b[1]) << "green keeps its value where layers are opaque white or green";
		}
	}

	EXPECT_GT(changed, 100);
}

// The layer mask hides exactly the layers whose bits are clear, past 32 layers too.
TEST_P(Features, LayerMaskHidesExactlyTheMaskedLayers) {
	osgSlug::Atlas* atlas = shapeAtlas();
	slughorn::CompositeShape c;

	// 40 small squares in a row of 8 x 5 cells, each 0.2 em.
	for(int i = 0; i < 40; i++) {
		slughorn::Layer layer = layerOf("square", {1, 1, 1, 1}, slug_t(-0.5 + 0.25 * (i % 8)), slug_t(-0.5 + 0.25 * (i / 8)));

		layer.scale = 0.2f;
		c.layers.push_back(layer);
	}

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(GetParam(), atlas, c);
	// Show layers 2 and 35: bits 3 (word 0) and 36 (word 1, bit 4).
	osgSlug::setLayerMask(drawable->getOrCreateStateSet(), {1u << 3, 1u << 4});

	osg::ref_ptr<osg::Image> image = draw(drawable.get());

	for(int i = 0; i < 40; i++) {
		// The center of layer i's square.
		const double x = -0.5 + 0.25 * (i % 8) + 0.1;
		const double y = -0.5 + 0.25 * (i / 8) + 0.1;
		const int col = int((x - FRAME.left) * PPEM);
		const int row = int((FRAME.top - y) * PPEM);
		const bool shown = i == 2 || i == 35;

		EXPECT_EQ(image->data(unsigned(col), unsigned(SIZE - 1 - row))[3], shown ? 255 : 0) << "layer " << i;
	}

	osgSlug::setLayerMask(drawable->getOrCreateStateSet(), {});
	image = draw(drawable.get());

	EXPECT_EQ(image->data(unsigned(int((0.1 - FRAME.left) * PPEM)), unsigned(SIZE - 1 - int((FRAME.top + 0.4) * PPEM)))[3], 255) << "no mask shows every layer";
}

// The shader takes the constant-cell exit where the CPU renderer does: in the heat mode a pixel
// whose window stays inside a curve-free cell is heat(0), pure blue, and one whose window crosses
// a side of that cell is not (it evaluates the curves of its bands).
TEST_P(Features, ConstantCellsEvaluateNoCurvesOnTheGpu) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(256);
	slughorn::Atlas::ShapeInfo frame;

	// A square with a square hole [0.3, 0.7]^2; of 7 bands per axis only band 3, [3/7, 4/7] em
	// (pixels 13.7 to 18.3 from em 0), lies inside the hole.
	frame.curves = slughorn::test::joined(slughorn::test::rectangle(0, 0, 1, 1), slughorn::test::rectangle(0.3, 0.3, 0.7, 0.7));
	frame.fillRule = slughorn::FillRule::EvenOdd;
	frame.numBandsX = frame.numBandsY = 7;
	atlas->addShape(slughorn::Key("frame"), frame);
	atlas->build();
	atlas->packTextures();
	ASSERT_TRUE(atlas->getShape(slughorn::Key("frame"))->bandCells);

	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("frame", {1, 1, 1, 1}));

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(GetParam(), atlas.get(), c);

	drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());
	osgSlug::setDebugMode(drawable->getOrCreateStateSet(), 4);

	const osg::ref_ptr<osg::Image> image = draw(drawable.get());
	const auto rgb = [&](int row, int col) {
		const unsigned char* p = image->data(unsigned(col), unsigned(SIZE - 1 - row));

		return osg::Vec3i(p[0], p[1], p[2]);
	};

	// Em 0 is pixel 16 and row 48 (from the top). Row 32 and column 31 are 15.5 pixels from em 0,
	// column 29 is 13.5 pixels: its window [13, 14] crosses the cell's side.
	EXPECT_EQ(rgb(32, 31), osg::Vec3i(0, 0, 255)) << "constant cell: no curve evaluated";
	EXPECT_NE(rgb(32, 29), osg::Vec3i(0, 0, 255)) << "window across the cell's side: curves evaluated";
}

// Footprint pieces are opt-in and checked; a flat view's footprints are one piece each, so the
// picture is exactly the plain one (steep views: tests/stress/gl).
TEST_P(Features, FootprintPiecesLeaveFlatViewsAlone) {
	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("disc", {1, 1, 1, 1}));

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(GetParam(), shapeAtlas(), c);
	osg::StateSet* ss = drawable->getOrCreateStateSet();
	const osg::ref_ptr<osg::Image> plain = draw(drawable.get());

	osgSlug::setFootprintPieces(ss, 8);
	ASSERT_NE(ss->getDefinePair("OSGSLUG_FOOTPRINT"), nullptr);

	const osg::ref_ptr<osg::Image> pieces = draw(drawable.get());

	EXPECT_EQ(std::memcmp(plain->data(), pieces->data(), plain->getTotalSizeInBytes()), 0);

	osgSlug::setFootprintPieces(ss, 1);
	EXPECT_EQ(ss->getDefinePair("OSGSLUG_FOOTPRINT"), nullptr);
	EXPECT_EQ(ss->getUniform("osgSlug_maxPieces"), nullptr);

	for(int bad : {0, 17}) {
		try {
			osgSlug::setFootprintPieces(ss, bad);
			ADD_FAILURE() << bad << " pieces accepted";
		} catch(const std::invalid_argument& e) {
			EXPECT_EQ(std::string(e.what()), "osgSlug::setFootprintPieces: " + std::to_string(bad) + " pieces is not 1..16");
		}
	}
}

// Each debug mode draws what the user guide says, checked on a few pixels of one square.
TEST_P(Features, DebugModesDrawTheirDiagnostics) {
	osgSlug::Atlas* atlas = shapeAtlas();
	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("disc", {1, 1, 1, 1}));

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(GetParam(), atlas, c);
	osg::StateSet* ss = drawable->getOrCreateStateSet();
	// The disc's bounding-box corner: inside the quad, outside the disc.
	const int cornerCol = int((0.04 - FRAME.left) * PPEM);
	const int cornerRow = int((FRAME.top - 0.04) * PPEM);
	const int centerCol = int((0.5 - FRAME.left) * PPEM);
	const int centerRow = int((FRAME.top - 0.45) * PPEM);
	const auto pixel = [&](const osg::Image& image, int row, int col) { return image.data(unsigned(col), unsigned(SIZE - 1 - row)); };

	osgSlug::setDebugMode(ss, 6);
	osg::ref_ptr<osg::Image> image = draw(drawable.get());
	EXPECT_NEAR(pixel(*image, cornerRow, cornerCol)[3], 128, 1) << "mode 6: uncovered quad pixels are half white";
	EXPECT_EQ(pixel(*image, 1, 1)[3], 0) << "mode 6: nothing outside the quad";

	osgSlug::setDebugMode(ss, 4);
	image = draw(drawable.get());
	EXPECT_EQ(pixel(*image, centerRow, centerCol)[3], 255) << "mode 4: opaque heat color";
	EXPECT_GT(pixel(*image, centerRow, centerCol)[2] + pixel(*image, centerRow, centerCol)[1], pixel(*image, centerRow, centerCol)[0]) << "mode 4: a disc is cheap (not red)";

	osgSlug::setDebugMode(ss, 3);
	image = draw(drawable.get());
	// The quad's left edge (em x = -expand) is at column 16 (em 0 = (0 + 0.5) * 32).
	const int edgeCol = int((-0.005 - FRAME.left) * PPEM);
	EXPECT_EQ(pixel(*image, centerRow, edgeCol)[3], 255) << "mode 3: opaque border";
	EXPECT_EQ(pixel(*image, centerRow, centerCol)[0], 255) << "mode 3: the inside stays the plain fill";

	osgSlug::setDebugMode(ss, 1);
	image = draw(drawable.get());
	EXPECT_EQ(pixel(*image, cornerRow, cornerCol)[3], 255) << "mode 1: the whole quad is a checker cell";

	osgSlug::setDebugMode(ss, 0);
	image = draw(drawable.get());
	EXPECT_EQ(pixel(*image, cornerRow, cornerCol)[3], 0) << "mode 0: back to normal";
	EXPECT_THROW(osgSlug::setDebugMode(ss, 7), std::invalid_argument);
}

// An intersection visitor picks the layer under the ray.
TEST_P(Features, PickingFindsTheLayerUnderTheRay) {
	osgSlug::Atlas* atlas = shapeAtlas();
	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("square", {1, 1, 1, 1}, 0, 0));
	c.layers.push_back(layerOf("disc", {1, 1, 1, 1}, 3, 0));

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(GetParam(), atlas, c);
	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable.get());

	for(auto [x, layer] : {std::pair{0.5, std::size_t(0)}, std::pair{3.5, std::size_t(1)}}) {
		osg::ref_ptr<osgUtil::LineSegmentIntersector> picker = new osgUtil::LineSegmentIntersector(osg::Vec3d(x, 0.5, 10), osg::Vec3d(x, 0.5, -10));
		osgUtil::IntersectionVisitor visitor(picker.get());

		geode->accept(visitor);
		ASSERT_TRUE(picker->containsIntersections());
		EXPECT_EQ(drawable->layerOfPrimitive(picker->getFirstIntersection().primitiveIndex), layer);
	}

	osg::ref_ptr<osgUtil::LineSegmentIntersector> miss = new osgUtil::LineSegmentIntersector(osg::Vec3d(2, 0.5, 10), osg::Vec3d(2, 0.5, -10));
	osgUtil::IntersectionVisitor visitor(miss.get());

	geode->accept(visitor);
	EXPECT_FALSE(miss->containsIntersections());
}

// The bounding box holds every lit pixel, for plain layers and for a rotation effect.
TEST_P(Features, BoundingBoxContainsEveryLitPixel) {
	osgSlug::Atlas* atlas = shapeAtlas();
	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("square", {1, 1, 1, 1}, 0.2f, 0.1f));
	c.layers.back().scale = 0.5f;
	c.layers.push_back(layerOf("square", {1, 1, 1, 1}, 0.7f, 0.7f));
	c.layers.back().scale = 0.5f;
	c.layers.back().effectId = osgSlug::ShapeDrawable::EFFECT_ROTATE;
	c.layers.back().effectParam = 2.5f;

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(GetParam(), atlas, c);
	osg::ref_ptr<osg::Image> image = draw(drawable.get());
	const osg::BoundingBox box = drawable->getBoundingBox();
	int lit = 0;

	for(int row = 0; row < SIZE; row++) {
		for(int col = 0; col < SIZE; col++) {
			if(image->data(unsigned(col), unsigned(SIZE - 1 - row))[3] == 0) continue;

			const osg::Vec2d p = pixelCenter(row, col);

			lit++;
			// A lit pixel's center lies within half a pixel of the shapes it shows.
			EXPECT_TRUE(p.x() >= box.xMin() - 0.5 / PPEM && p.x() <= box.xMax() + 0.5 / PPEM && p.y() >= box.yMin() - 0.5 / PPEM && p.y() <= box.yMax() + 0.5 / PPEM)
				<< "pixel " << row << "," << col;
		}
	}

	EXPECT_GT(lit, 300);
}

// Rotation by an angle parameter equals drawing the layer in a view rotated the other way.
TEST_P(Features, RotateEffectEqualsARotatedView) {
	osgSlug::Atlas* atlas = shapeAtlas();
	const double angle = 0.7;
	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("square", {1, 1, 1, 1}, 0.5f, 0.5f));
	c.layers.back().scale = 0.6f;
	c.layers.back().effectId = osgSlug::ShapeDrawable::EFFECT_ROTATE;
	c.layers.back().effectParam = slug_t(angle);

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(GetParam(), atlas, c);
	osg::ref_ptr<osg::Image> image = draw(drawable.get());
	View rotated = View::ortho(FRAME);

	// Object-space rotation by `angle` about (0.5, 0.5), folded into the view.
	rotated.view = osg::Matrixd::translate(-0.5, -0.5, 0) * osg::Matrixd::rotate(angle, osg::Vec3d(0, 0, 1)) * osg::Matrixd::translate(0.5, 0.5, 0);

	const Difference d = compare(*image, cpuCoverage(slughorn::render::decode(*atlas, slughorn::Key("square")), rotated, {0.5, 0.5}, 0.6));

	EXPECT_GT(d.litPixels, 300);
	EXPECT_LE(d.max, 2) << d.summary();

	// Spinning at 0.35 rad/s for 2 s is the same angle.
	drawable->setLayerEffectId(0, osgSlug::ShapeDrawable::EFFECT_SPIN, 0.35f);
	drawable->dirtyLayers(0);

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable.get());

	osg::ref_ptr<osg::Image> spun = render(geode.get(), View::ortho(FRAME), 2.0);

	EXPECT_LE(compare(*spun, cpuCoverage(slughorn::render::decode(*atlas, slughorn::Key("square")), rotated, {0.5, 0.5}, 0.6)).max, 2);
}

// A copy (META_Object clone) draws the same and owns its layers: changing it leaves the original.
TEST_P(Features, CopiesOwnTheirLayers) {
	osgSlug::Atlas* atlas = shapeAtlas();
	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("disc", {1, 1, 1, 1}));

	osg::ref_ptr<osgSlug::ShapeDrawable> original = makeDrawable(GetParam(), atlas, c);
	osg::ref_ptr<osgSlug::ShapeDrawable> copy = static_cast<osgSlug::ShapeDrawable*>(original->clone(osg::CopyOp::SHALLOW_COPY));

	ASSERT_TRUE(copy->isCompiled());

	osg::ref_ptr<osg::Image> before = draw(original.get());
	osg::ref_ptr<osg::Image> copied = draw(copy.get());

	EXPECT_EQ(compare(*copied, slughorn::render::decode(*atlas, slughorn::Key("disc")).renderFrame(FRAME)).max, compare(*before, slughorn::render::decode(*atlas, slughorn::Key("disc")).renderFrame(FRAME)).max);

	copy->setLayerColor(0, {0, 0, 1, 1});
	copy->dirtyLayers(0);
	copied = draw(copy.get());

	osg::ref_ptr<osg::Image> after = draw(original.get());
	const int center = SIZE / 2;

	EXPECT_EQ(after->data(unsigned(center), unsigned(center))[0], 255) << "the original stays white";
	EXPECT_EQ(copied->data(unsigned(center), unsigned(center))[0], 0) << "the copy turned blue";
	EXPECT_EQ(copied->data(unsigned(center), unsigned(center))[2], 255);
}

// Hidden layers neither draw nor pick.
TEST_P(Features, HiddenLayersDoNotDrawOrPick) {
	osgSlug::Atlas* atlas = shapeAtlas();
	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("square", {1, 1, 1, 1}));

	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(GetParam(), atlas, c);

	drawable->setLayerVisible(0, false);
	drawable->dirtyLayers(0);

	osg::ref_ptr<osg::Image> image = draw(drawable.get());
	int lit = 0;

	for(int i = 0; i < SIZE * SIZE; i++) lit += image->data()[i * 4 + 3] != 0;

	EXPECT_EQ(lit, 0);

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable.get());

	osg::ref_ptr<osgUtil::LineSegmentIntersector> picker = new osgUtil::LineSegmentIntersector(osg::Vec3d(0.5, 0.5, 10), osg::Vec3d(0.5, 0.5, -10));
	osgUtil::IntersectionVisitor visitor(picker.get());

	geode->accept(visitor);
	EXPECT_FALSE(picker->containsIntersections());

	drawable->setLayerVisible(0, true);
	drawable->dirtyLayers(0);
	EXPECT_EQ(draw(drawable.get())->data(unsigned(SIZE / 2), unsigned(SIZE / 2))[3], 255);
}

INSTANTIATE_TEST_SUITE_P(Paths, Features, testing::Values(Path::SSBO, Path::GL3), [](const testing::TestParamInfo<Path>& info) { return std::string(pathName(info.param)); });

// Calls that need compile() say so; bad indices and atlases are errors, not silence.
TEST(ShapeDrawableErrors, MisuseGivesClearErrors) {
	osgSlug::Atlas* atlas = shapeAtlas();
	slughorn::CompositeShape c;

	c.layers.push_back(layerOf("square", {1, 1, 1, 1}));

	osg::ref_ptr<osgSlug::SSBOShapeDrawable> drawable = new osgSlug::SSBOShapeDrawable(atlas, c);

	try {
		drawable->setLayerColor(0, {1, 0, 0, 1});
		FAIL() << "setLayerColor before compile() must throw";
	} catch(const std::logic_error& e) {
		EXPECT_NE(std::string(e.what()).find("SSBOShapeDrawable::setLayerColor: call compile() first"), std::string::npos) << e.what();
	}

	drawable->compile();

	try {
		drawable->setLayerVisible(3, false);
		FAIL() << "a bad layer index must throw";
	} catch(const std::out_of_range& e) {
		EXPECT_NE(std::string(e.what()).find("layer 3 of 1"), std::string::npos) << e.what();
	}

	EXPECT_THROW(drawable->setLayerShape(0, slughorn::Key("nothing")), std::out_of_range);

	osg::ref_ptr<osgSlug::Atlas> unpacked = new osgSlug::Atlas(256);
	osg::ref_ptr<osgSlug::GL3ShapeDrawable> orphan = new osgSlug::GL3ShapeDrawable(unpacked.get(), c);

	try {
		orphan->compile();
		FAIL() << "compile() without a packed atlas must throw";
	} catch(const std::logic_error& e) {
		EXPECT_NE(std::string(e.what()).find("packTextures"), std::string::npos) << e.what();
	}

	EXPECT_THROW(unpacked->createDefaultStateSet(), std::logic_error);
	osg::ref_ptr<osg::State> state = new osg::State;

	EXPECT_THROW(unpacked->bindShapeBuffer(*state, 0), std::logic_error);
}

} // namespace
