// The automatic band count (FORMAT.md, "Band counts") against a brute-force count: for every
// candidate n, every curve's bands counted from the documented membership rule, the cost
// minimized as documented. The estimator that Atlas::build() uses must choose the same n on every
// shape, including shapes whose curve ends lie on band boundaries plus or minus the overlap,
// where its estimates are uncertain. (The golden build hashes in test_build_output.cpp guard
// refactoring; this guards the rule.)

#include <gtest/gtest.h>

#include <random>

#include <slughorn/atlas.hpp>

#include "test_shapes.hpp"

using namespace slughorn;

namespace {

// FORMAT.md: a curve belongs to a band when its exact extent overlaps the band's range grown by
// 1/1024 local unit on each side; the automatic count is the n in 1..32 minimizing mean list
// length + 0.02 n (the first such n on ties); lines along the bands' direction are in no list.
constexpr double OVERLAP = 1.0 / 1024;
constexpr uint32_t MAX_AUTO_BANDS = 32;
constexpr double PENALTY = 0.02;

struct Range {
	double lo;
	double hi;
};

// The automatic count of one axis (0: x, bands cut along x; 1: y) of a shape's local curves.
uint32_t bruteForceCount(const Curves& local, int axis) {
	const CurveExtent all = exactExtent(local);
	const Range span = axis == 0 ? Range{all.minX, all.maxX} : Range{all.minY, all.maxY};
	std::vector<Range> ranges;

	for(const Curve& c : local) {
		const bool along = axis == 0 ? c.x1 == c.x2 && c.x2 == c.x3 : c.y1 == c.y2 && c.y2 == c.y3;
		const CurveExtent e = exactExtent(c);

		if(!along) ranges.push_back(axis == 0 ? Range{e.minX, e.maxX} : Range{e.minY, e.maxY});
	}

	if(ranges.empty() || !(span.hi > span.lo)) return 1;

	uint32_t best = 0;
	double bestCost = 0;

	for(uint32_t n = 1; n <= MAX_AUTO_BANDS; n++) {
		const auto boundary = [&](uint32_t k) { return span.lo + (span.hi - span.lo) * double(k) / double(n); };
		std::size_t entries = 0;

		for(const Range& r : ranges)
			for(uint32_t j = 0; j < n; j++) entries += !(boundary(j + 1) + OVERLAP < r.lo) && !(r.hi < boundary(j) - OVERLAP);

		const double cost = double(entries) / double(n) + PENALTY * double(n);

		if(best == 0 || cost < bestCost) {
			best = n;
			bestCost = cost;
		}
	}

	return best;
}

// A polygon with `sides` vertices at band boundaries k / n of the unit square, each nudged by
// the overlap (or not), with straight and bent edges: the counts where estimates are uncertain.
Curves boundaryPolygon(std::mt19937& rng, int sides) {
	std::uniform_int_distribution<uint32_t> bands(1, MAX_AUTO_BANDS);
	std::uniform_int_distribution<int> nudge(-1, 1);
	std::bernoulli_distribution bent(0.5);
	const auto coordinate = [&] {
		const uint32_t n = bands(rng);
		const double at = double(std::uniform_int_distribution<uint32_t>(0, n)(rng)) / double(n) + nudge(rng) * OVERLAP;

		return std::clamp(at, 0.0, 1.0);
	};
	std::vector<double> points;

	for(int i = 0; i < sides; i++) {
		points.push_back(coordinate());
		points.push_back(coordinate());
	}

	// The unit square's corners pin the extent (local units equal em units).
	points.insert(points.end(), {0.0, 0.0, 1.0, 1.0});

	Curves curves = test::polygon(points);

	for(Curve& c : curves)
		if(bent(rng)) c.y2 = cv(std::clamp(double(c.y2) + 0.25 * (double(c.x3) - double(c.x1)), 0.0, 1.0));

	return curves;
}

} // namespace

TEST(BandCount, AutomaticCountIsTheBruteForceMinimumOnRandomShapes) {
	std::mt19937 rng(1901);
	std::uniform_real_distribution<double> squash(0.002, 1.0);
	Atlas atlas(1024);
	std::vector<Curves> shapes;

	for(int i = 0; i < 400; i++) {
		Curves curves;

		switch(i % 4) {
			case 0: curves = test::randomContour(rng, 0.5, 0.5, 0.5, 3 + i % 40); break;
			case 1: curves = boundaryPolygon(rng, 3 + i % 17); break;
			case 2: curves = test::joined(test::rectangle(0, 0, 1, 1), test::circle(0.5, 0.5, 0.1 + 0.001 * i, 4 + i % 13)); break;
			default: curves = test::joined(test::randomContour(rng, 0.3, 0.3, 0.3, 5 + i % 9), test::randomContour(rng, 0.8, 0.7, 0.2, 4)); break;
		}

		// Thin shapes too: one side of the local extent far below 1.
		if(i % 5 == 4) {
			const double s = squash(rng);

			for(Curve& c : curves) {
				c.y1 = cv(double(c.y1) * s);
				c.y2 = cv(double(c.y2) * s);
				c.y3 = cv(double(c.y3) * s);
			}
		}

		Atlas::ShapeInfo info;

		info.curves = curves;
		atlas.addShape("s" + std::to_string(i), info);
		shapes.push_back(curves);
	}

	atlas.build();

	std::size_t differentCounts = 0;

	for(std::size_t i = 0; i < shapes.size(); i++) {
		const Shape& shape = atlas.shapes()[i];
		Curves local;

		shape.toLocal(local);
		ASSERT_FALSE(shape.bandIndirectX || shape.bandIndirectY) << i;
		EXPECT_EQ(shape.bandMaxX + 1, bruteForceCount(local, 0)) << "shape " << i << ", x";
		EXPECT_EQ(shape.bandMaxY + 1, bruteForceCount(local, 1)) << "shape " << i << ", y";
		differentCounts += shape.bandMaxX != shape.bandMaxY ? 1 : 0;
	}

	// The shapes exercise the choice: many counts, not one answer for all.
	EXPECT_GT(differentCounts, 50u);
}
