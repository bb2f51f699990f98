#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <tuple>

#include <slughorn/exact_coverage.hpp>
#include <slughorn/render.hpp>
#include <slughorn/slughorn.hpp>

#include "coverage_check.hpp"
#include "test_shapes.hpp"

using namespace slughorn;
using namespace slughorn::literals;

namespace {

using test::compare;
using test::ErrorBounds;
using test::ErrorStats;
using test::expectWithin;
using test::report;

// A frame of `pixels` x `pixels` covering the curves' extent with a 2-pixel margin.
GridFrame frameAround(const Curves& curves, uint32_t pixels) {
	const CurveExtent e = exactExtent(curves);
	const double size = std::max(e.maxX - e.minX, e.maxY - e.minY);
	const double ppem = (pixels - 4) / size;

	return {e.minX - 2 / ppem, e.maxY + 2 / ppem, ppem, pixels, pixels};
}

// Builds a one-shape atlas with the curves stored as authored (no shift) and decodes it.
render::Sampler sampler(const Curves& curves, FillRule rule = FillRule::NonZero, Atlas::ShapeInfo info = {}) {
	static std::vector<std::unique_ptr<Atlas>> keep;

	info.curves = curves;
	info.autoMetrics = false;
	info.fillRule = rule;
	keep.push_back(std::make_unique<Atlas>(256));
	keep.back()->addShape("s", info);
	keep.back()->build();

	return render::decode(*keep.back(), "s");
}

// The banded render of `curves` against exact coverage.
ErrorStats compareWithExact(const Curves& curves, const GridFrame& frame, FillRule rule = FillRule::NonZero) {
	return compare(sampler(curves, rule).renderFrame(frame), exact::coverage(curves, frame, rule));
}

// The same, reported as `name` and expected within `bounds`.
void checkAgainstExact(const std::string& name, const Curves& curves, const GridFrame& frame, const ErrorBounds& bounds,
	FillRule rule = FillRule::NonZero) {
	const ErrorStats stats = compareWithExact(curves, frame, rule);

	report(name.c_str(), stats);
	expectWithin(stats, bounds, name);
}

} // namespace

TEST(Render, GridUsesTheRightPixelsPerEm) {
	// A 2 x 1 em rectangle in a 64 x 64 grid: 32 pixels per em, centered vertically.
	const render::Sampler s = sampler(test::rectangle(0, 0, 2, 1));
	const GridFrame frame = s.fitFrame(64, 64);

	EXPECT_DOUBLE_EQ(frame.pixelsPerEm, 32);
	EXPECT_DOUBLE_EQ(frame.left, 0);
	EXPECT_DOUBLE_EQ(frame.top, 1.5);

	const render::Grid g = s.renderGrid(64, 64);

	EXPECT_EQ(g.at(15, 10), 0);  // above
	EXPECT_EQ(g.at(16, 10), 1);  // first row inside
	EXPECT_EQ(g.at(47, 63), 1);
	EXPECT_EQ(g.at(48, 10), 0);
}

TEST(Render, RectanglesMatchExactCoverage) {
	// Fractional edges: every edge pixel is partially covered.
	const Curves r = test::rectangle(0.13, 0.21, 0.77, 0.58);
	const GridFrame frame{0, 1, 37.3, 40, 40};

	checkAgainstExact("rectangle", r, frame, {0.00025, 0.0052});
}

TEST(Render, RotatedRectangleAndTriangleMatchExactCoverage) {
	const double c = std::cos(0.4);
	const double s = std::sin(0.4);
	const auto rot = [&](double x, double y) { return std::pair{0.5 + c * x - s * y, 0.5 + s * x + c * y}; };
	const auto [ax, ay] = rot(-0.3, -0.1);
	const auto [bx, by] = rot(0.3, -0.1);
	const auto [cx, cy] = rot(0.3, 0.1);
	const auto [dx, dy] = rot(-0.3, 0.1);

	checkAgainstExact("rotated rectangle", test::polygon({ax, ay, bx, by, cx, cy, dx, dy}), {0, 1, 50, 50, 50}, {0.0011, 0.0075});
	checkAgainstExact("triangle", test::polygon({0.1, 0.1, 0.9, 0.2, 0.4, 0.95}), {0, 1, 61.7, 62, 62}, {0.0015, 0.0092});
}

TEST(Render, CirclesAndRingsMatchExactCoverage) {
	const Curves disc = test::circle(0.5, 0.5, 0.4, 16);
	const Curves ring = test::joined(test::circle(0.5, 0.5, 0.45, 16), test::circle(0.5, 0.5, 0.3, 16, true));

	// Pixels per em, and the bounds of the disc and of the ring there.
	const struct {
		double ppem;
		ErrorBounds disc;
		ErrorBounds ring;
	} sizes[] = {{8, {0.0152, 0.0399}, {0.029, 0.0443}}, {24, {0.0047, 0.0171}, {0.0042, 0.0116}},
		{64, {0.0011, 0.0071}, {0.0025, 0.0116}}, {200, {0.00032, 0.0041}, {0.00072, 0.0061}}};

	for(const auto& size : sizes) {
		const auto n = uint32_t(std::ceil(size.ppem));

		checkAgainstExact("circle at " + std::to_string(n) + " px", disc, {0, 1, size.ppem, n, n}, size.disc);
		checkAgainstExact("ring at " + std::to_string(n) + " px", ring, {0, 1, size.ppem, n, n}, size.ring);
	}
}

TEST(Render, RandomPolygonsMatchExactCoverage) {
	std::mt19937 rng(77);
	std::uniform_real_distribution<double> u(0.05, 0.95);
	ErrorStats total;

	for(int i = 0; i < 40; i++) {
		// Convex-ish star polygons of straight edges.
		Curves curves = test::randomContour(rng, 0.5, 0.5, 0.45, 5 + i % 9);

		for(Curve& c : curves) {
			c.x2 = cv(0.5 * (double(c.x1) + double(c.x3)));
			c.y2 = cv(0.5 * (double(c.y1) + double(c.y3)));
		}

		test::accumulate(total, compareWithExact(curves, {0, 1, 48, 48, 48}));
	}

	report("random polygons", total);
	expectWithin(total, {0.0015, 0.0098}, "random polygons");
}

TEST(Render, OverlapsUnderBothFillRules) {
	const Curves overlap = test::joined(test::rectangle(0.1, 0.1, 0.6, 0.6), test::rectangle(0.4, 0.4, 0.9, 0.9));
	const GridFrame frame{0, 1, 40, 40, 40};

	// Straight edges on both rules: errors at the level of float rounding.
	checkAgainstExact("overlap nonzero", overlap, frame, {5e-8, 2.5e-7}, FillRule::NonZero);
	checkAgainstExact("overlap even-odd", overlap, frame, {6e-8, 2.5e-7}, FillRule::EvenOdd);

	// Only shapes with windings beyond 0 and one common +-1 keep crossings inside the pixel.
	EXPECT_TRUE(sampler(overlap).shape().windingOverlaps);
	EXPECT_TRUE(sampler(test::joined(test::rectangle(0, 0, 1, 1), test::rectangle(0.3, 0.3, 0.7, 0.7)), FillRule::EvenOdd).shape().windingOverlaps);
	EXPECT_FALSE(sampler(test::joined(test::circle(0.5, 0.5, 0.4), test::circle(0.5, 0.5, 0.2, 8, true))).shape().windingOverlaps);
	EXPECT_FALSE(sampler(test::joined(test::rectangle(0, 0, 0.4, 1), test::rectangle(0.6, 0, 1, 1))).shape().windingOverlaps);

	// The overlap region itself: covered under nonzero, empty under even-odd.
	EXPECT_EQ(sampler(overlap).renderSample(0.5_cv, 0.5_cv).fill, 1);
	EXPECT_EQ(sampler(overlap, FillRule::EvenOdd).renderSample(0.5_cv, 0.5_cv).fill, 0);
}

// The banded path must give what evaluating every curve gives, on hundreds of random shapes
// (self-intersecting soups included), band placements and scales.
TEST(Render, BandedEqualsAllCurves) {
	std::mt19937 rng(2024);
	std::size_t samples = 0;
	uint64_t bandedIters = 0;
	uint64_t allIters = 0;

	for(int i = 0; i < 300; i++) {
		Curves curves;

		for(int c = 0; c <= i % 3; c++) curves = test::joined(curves, test::randomContour(rng, 0.3 * c, 0.1 * c, 1, 3 + (i + c) % 25));

		Atlas::ShapeInfo info;

		// Up to 196 bands: grids of more than 64 rows take several mask words per column.
		if(i % 4 == 1) info.numBandsX = info.numBandsY = 1 + uint32_t(i % 40) * (i % 3 == 0 ? 5 : 1);
		if(i % 4 == 2) info.splitsX = {Atlas::SPLIT_05, Atlas::SPLIT_11, Atlas::SPLIT_12, Atlas::SPLIT_27};

		const render::Sampler s = sampler(curves, i % 7 == 3 ? FillRule::EvenOdd : FillRule::NonZero, info);
		const GridFrame frame = frameAround(curves, 24 + uint32_t(i % 5) * 8);

		for(uint32_t row = 0; row < frame.height; row++) {
			for(uint32_t col = 0; col < frame.width; col++) {
				const slug_t x = cv(frame.left + (col + 0.5) / frame.pixelsPerEm);
				const slug_t y = cv(frame.top - (row + 0.5) / frame.pixelsPerEm);
				const slug_t ppem = cv(frame.pixelsPerEm);
				const render::Sample a = s.renderSample(x, y, ppem);
				const render::Sample b = s.renderSampleBanded(x, y, ppem);

				ASSERT_NEAR(a.fill, b.fill, 2e-5) << "shape " << i << " at " << x << ", " << y;
				ASSERT_NEAR(a.xcov, b.xcov, 2e-5);
				ASSERT_NEAR(a.ycov, b.ycov, 2e-5);
				ASSERT_NEAR(a.xwgt, b.xwgt, 2e-5);
				ASSERT_NEAR(a.ywgt, b.ywgt, 2e-5);
				samples++;
				bandedIters += b.iters;
				allIters += a.iters;
			}
		}
	}

	std::cout << "[banded] " << samples << " samples, curves evaluated per pixel: banded "
		<< double(bandedIters) / double(samples) << ", all " << double(allIters) / double(samples) << "\n";
	EXPECT_LT(bandedIters * 3, allIters);
}

// A cell of the band grid that no curve reaches has one coverage, stored at build time: a sample
// whose filter window stays inside it evaluates no curve and returns exactly what evaluating every
// curve returns, under both fill rules.
TEST(Render, ConstantCellsNeedNoCurves) {
	// Two squares of the same orientation: winding 2 in the inner one.
	const Curves nested = test::joined(test::rectangle(0, 0, 1, 1), test::rectangle(0.3, 0.3, 0.7, 0.7));
	Atlas::ShapeInfo info;

	info.numBandsX = info.numBandsY = 8;

	for(const FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
		const render::Sampler s = sampler(nested, rule, info);
		const slug_t inner = rule == FillRule::NonZero ? 1.0f : 0.0f;

		ASSERT_TRUE(s.shape().bandCells);

		// (x, y, coverage) at 64 pixels per em: cells are 8 pixels wide, the window 1 pixel. (The
		// outer cells hold the outer edges, so samples outside the shape are not among them.)
		for(const auto& [x, y, fill] : {std::tuple{0.43_cv, 0.44_cv, inner}, std::tuple{0.56_cv, 0.6_cv, inner}, std::tuple{0.19_cv, 0.56_cv, 1.0_cv},
				std::tuple{0.19_cv, 0.19_cv, 1.0_cv}}) {
			const render::Sample banded = s.renderSampleBanded(x, y, 64);

			EXPECT_EQ(banded.iters, 0u) << x << ", " << y;
			EXPECT_EQ(banded.fill, fill) << x << ", " << y;
			EXPECT_EQ(s.renderSample(x, y, 64).fill, fill) << x << ", " << y;
		}

		// Half a pixel from a cell side the window leaves the cell: the curves are evaluated.
		EXPECT_GT(s.renderSampleBanded(0.5_cv + 0.5_cv / 128, 0.44_cv, 64).iters, 0u);
		// At 4 pixels per em a pixel is wider than a cell.
		EXPECT_GT(s.renderSampleBanded(0.43_cv, 0.44_cv, 4).iters, 0u);
	}

	// A lone triangle in one band: its only cell is crossed, so no table is stored.
	EXPECT_FALSE(sampler(test::polygon({0, 0, 1, 0, 0.5, 1})).shape().bandCells);
}

// Authoring scale and position never reach the coverage math: the same shape scaled from 1e-5
// to 1e5 renders the same pixels, and moved 1e4 em away (where float authoring rounds its
// points to 1/1024 em) still matches its exact coverage with no streaks.
TEST(Render, ScaleAndTranslationInvariance) {
	const Curves base = test::joined(test::circle(0.5, 0.5, 0.4, 12), test::rectangle(0.3, 0.3, 0.7, 0.45));
	const render::Sampler unit = sampler(base);
	const GridFrame unitFrame{0, 1, 40, 40, 40};
	const render::Grid reference = unit.renderFrame(unitFrame);

	for(double scale : {1e-5, 1e-3, 1.0, 317.0, 1e5}) {
		for(double offset : {0.0, 1e4}) {
			Curves moved;

			for(const Curve& c : base) {
				const auto f = [&](slug_t v) { return cv(double(v) * scale + offset * scale); };

				moved.push_back({f(c.x1), f(c.y1), f(c.x2), f(c.y2), f(c.x3), f(c.y3)});
			}

			const GridFrame frame{offset * scale, (offset + 1) * scale, 40 / scale, 40, 40};
			const render::Grid g = sampler(moved).renderFrame(frame);
			double maxDiff = 0;

			for(std::size_t p = 0; p < g.pixels.size(); p++) maxDiff = std::max(maxDiff, double(std::fabs(g.pixels[p] - reference.pixels[p])));

			if(offset == 0) {
				EXPECT_LT(maxDiff, 1e-3) << "scale " << scale;
			}
			checkAgainstExact("scaled x" + std::to_string(scale) + " +" + std::to_string(offset), moved, frame, {0.0027, 0.0125});
		}
	}
}

TEST(Render, DecodeValidatesTextures) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;

	info.curves = test::rectangle(0, 0, 1, 1);
	atlas.addShape("sq", info);

	EXPECT_THROW(render::decode(atlas, "sq"), std::logic_error); // not built
	atlas.build();
	EXPECT_THROW(render::decode(atlas, "none"), std::out_of_range);

	Shape shape = *atlas.getShape("sq");
	Atlas::TextureData curves = atlas.getCurveTextureData();
	Atlas::TextureData bands = atlas.getBandTextureData();

	const auto expectError = [&](const Shape& s, const Atlas::TextureData& c, const Atlas::TextureData& b, const std::string& what) {
		try {
			render::decode(s, c, b);
			ADD_FAILURE() << "no error for " << what;
		} catch(const std::runtime_error& e) {
			EXPECT_NE(std::string(e.what()).find("shape 'sq': " + what), std::string::npos) << e.what();
		}
	};

	Atlas::TextureData truncated = bands;

	truncated.bytes.resize(truncated.bytes.size() - 8);
	expectError(shape, curves, truncated, "the band texture holds");

	Shape moved = shape;

	moved.bandTexY = 99;
	expectError(moved, curves, bands, "band_tex_y: is 99: the band block is outside the band texture (height 1)");

	// A header whose list points past the texture.
	Atlas::TextureData lying = bands;
	const std::size_t headerChannel = (std::size_t(shape.bandTexY) * 64 + shape.bandTexX) * 4 + 1;
	const uint16_t farOffset = 0xFFFF;

	std::memcpy(lying.bytes.data() + headerChannel * 2, &farOffset, 2);
	expectError(shape, curves, lying, "band header 0 lists 2 curves at block texel 65535, past the band texture or the block limit");

	Atlas::TextureData wrongFormat = curves;

	wrongFormat.format = Atlas::TextureFormat::RGBA8;
	expectError(shape, wrongFormat, bands, "the curve texture has the wrong format");

	// A cell-table entry in the state 2, which means nothing: cells 8..15 of a framed square with
	// 8 x 8 direct bands (the table follows 8 header texels).
	Atlas framed(64);

	info.curves = test::joined(test::rectangle(0, 0, 1, 1), test::rectangle(0.3, 0.3, 0.7, 0.7));
	info.numBandsX = info.numBandsY = 8;
	framed.addShape("sq", info);
	framed.build();

	const Shape& cells = *framed.getShape("sq");
	Atlas::TextureData badCell = framed.getBandTextureData();
	const uint16_t state2 = 0x0080; // cell 11: 0b10

	ASSERT_TRUE(cells.bandCells);
	std::memcpy(badCell.bytes.data() + ((std::size_t(cells.bandTexY) * 64 + cells.bandTexX + 8) * 4 + 1) * 2, &state2, 2);
	expectError(cells, framed.getCurveTextureData(), badCell, "band_cells: cell 11 of the cell table holds the unknown state 2");

	// The states are checked 32 at a time: cell 45 is in the table's second texel.
	const uint16_t state2At45 = 0x0800; // cell 45: 0b10 at bits 10..11 of channel 5

	badCell = framed.getBandTextureData();
	std::memcpy(badCell.bytes.data() + ((std::size_t(cells.bandTexY) * 64 + cells.bandTexX + 9) * 4 + 1) * 2, &state2At45, 2);
	expectError(cells, framed.getCurveTextureData(), badCell, "band_cells: cell 45 of the cell table holds the unknown state 2");

	// 8 x 5 bands: 40 cells, five channels (one past the last whole texel) after 7 header texels;
	// cell 39 is the last of the fifth channel.
	Atlas uneven(64);

	info.numBandsY = 5;
	uneven.addShape("sq", info);
	uneven.build();

	const Shape& unevenCells = *uneven.getShape("sq");
	Atlas::TextureData badLast = uneven.getBandTextureData();
	const uint16_t state2At39 = 0x8000;

	ASSERT_TRUE(unevenCells.bandCells);
	ASSERT_EQ(unevenCells.bandMaxY, 4u);
	std::memcpy(badLast.bytes.data() + (std::size_t(unevenCells.bandTexY) * 64 + unevenCells.bandTexX + 8) * 4 * 2, &state2At39, 2);
	expectError(unevenCells, uneven.getCurveTextureData(), badLast, "band_cells: cell 39 of the cell table holds the unknown state 2");

	// The block of the 8 x 8 shape moved to the end of the band texture, there with empty band
	// headers: at 4 texels from its end the headers run past it (header 8 at block texel 4), at 9
	// its cell table does (the second of its two texels).
	for(const auto& [left, what] : {std::pair{4u, "band data at block texel 4 is past the band texture or the block limit (4 texels"},
			std::pair{9u, "band data at block texel 9 is past the band texture or the block limit (9 texels"}}) {
		Shape atEnd = cells;
		Atlas::TextureData emptyHeaders = framed.getBandTextureData();

		atEnd.bandTexX = 64 - left;
		atEnd.bandTexY = emptyHeaders.height - 1;
		std::fill_n(emptyHeaders.bytes.end() - std::ptrdiff_t(left) * 8, left * 8, uint8_t(0));
		expectError(atEnd, framed.getCurveTextureData(), emptyHeaders, what);
	}
}

// The decoder checks a stored cell table against the band lists, lines along an axis included:
// two nested squares of the same orientation (8 x 8 direct bands): the outer bottom edge alone
// crosses cell (3, 0), and the cells inside the inner square are constant (winding 2: full).
TEST(Render, DecodeChecksTheCellTableAgainstTheBandLists) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;

	info.curves = test::joined(test::rectangle(0, 0, 1, 1), test::rectangle(0.3, 0.3, 0.7, 0.7));
	info.numBandsX = info.numBandsY = 8;
	atlas.addShape("sq", info);
	atlas.build();

	const Shape& shape = *atlas.getShape("sq");
	// Cell c = bandX * 8 + bandY, 8 cells per channel; the table follows 8 header texels.
	const std::size_t table = (std::size_t(shape.bandTexY) * 64 + shape.bandTexX + 8) * 4;
	const auto withCells = [&](std::initializer_list<uint32_t> cells, uint16_t value) {
		Atlas::TextureData bands = atlas.getBandTextureData();

		for(const uint32_t cell : cells) {
			uint16_t channel;

			std::memcpy(&channel, bands.bytes.data() + (table + cell / 8) * 2, 2);
			channel = static_cast<uint16_t>((channel & ~(3u << (2 * (cell % 8)))) | uint32_t(value) << (2 * (cell % 8)));
			std::memcpy(bands.bytes.data() + (table + cell / 8) * 2, &channel, 2);
		}

		return bands;
	};
	const auto error = [&](const Atlas::TextureData& bands) {
		try {
			render::decode(shape, atlas.getCurveTextureData(), bands);
		} catch(const std::runtime_error& e) {
			return std::string(e.what());
		}

		return std::string("no error");
	};

	ASSERT_TRUE(shape.bandCells);
	EXPECT_EQ(render::decode(atlas, "sq").renderSampleBanded(0.45f, 0.45f, 64).iters, 0u);
	EXPECT_EQ(error(withCells({3 * 8 + 0}, 3)),
		"render::decode: shape 'sq': band_cells: cell 24 (band x 3, band y 0) is stored as constant, but a curve of its bands' lists reaches it");
	// The inner square's constant cells are (3, 3), (3, 4), (4, 3) and (4, 4): one of them changed
	// differs from its neighbours, all four from the winding number at the first one's center.
	EXPECT_EQ(error(withCells({3 * 8 + 3}, 1)),
		"render::decode: shape 'sq': band_cells: cell 27 is stored as constant coverage 0, but its neighbour cell 28, which no curve separates from it, as coverage 1");
	EXPECT_EQ(error(withCells({3 * 8 + 3, 3 * 8 + 4, 4 * 8 + 3, 4 * 8 + 4}, 1)),
		"render::decode: shape 'sq': band_cells: cell 27 is stored as constant coverage 0, but the winding number at its center gives coverage 1");
}
