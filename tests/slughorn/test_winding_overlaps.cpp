// Shape::windingOverlaps (the build's overlap test, and !exact::hasSimpleWinding): hand-made
// cases each shortcut must still detect, then random contours and every DejaVu glyph as the atlas
// build stores it against the winding numbers sampled over a grid (exact::windingNumber): a
// sampled winding other than 0 and one common +-1 proves an overlap the test must report.

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <string>

#include "slughorn/atlas.hpp"
#include "slughorn/exact_coverage.hpp"
#include "slughorn/freetype.hpp"
#include "slughorn/shape.hpp"
#include "test_shapes.hpp"

namespace {

using namespace slughorn;
using namespace slughorn::test;

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

// A rectangle traversed clockwise.
Curves clockwiseRectangle(double x0, double y0, double x1, double y1) {
	return polygon({x0, y0, x0, y1, x1, y1, x1, y0});
}

void expectOverlaps(const Curves& curves, bool overlaps) {
	EXPECT_EQ(windingOverlaps(curves), overlaps);
	EXPECT_EQ(!exact::hasSimpleWinding(curves), overlaps);
}

// Whether the winding numbers at a steps x steps grid of points over the curves' extent leave 0
// and one common +-1 (a proof of overlap, which can miss small regions and curves that only meet).
bool sampledWindingsOverlap(const Curves& curves, int steps) {
	const CurveExtent e = exactExtent(curves);
	int sign = 0;

	for(int i = 0; i < steps; i++) {
		for(int j = 0; j < steps; j++) {
			// Irrational-ish offsets keep the points off the polygons' vertices and edges.
			const double x = e.minX + (e.maxX - e.minX) * (i + 0.5137) / steps;
			const double y = e.minY + (e.maxY - e.minY) * (j + 0.4721) / steps;
			const int w = exact::windingNumber(curves, x, y);

			if(w == 0) continue;
			if(w != 1 && w != -1) return true;
			if(sign == 0) sign = w;
			if(w != sign) return true;
		}
	}

	return false;
}

TEST(WindingOverlaps, NoCurvesDoNotOverlap) {
	EXPECT_FALSE(windingOverlaps({}));
}

// One simple contour: no other contour to check windings against.
TEST(WindingOverlaps, OneSimpleContourDoesNotOverlap) {
	expectOverlaps(rectangle(0, 0, 1, 1), false);
	expectOverlaps(circle(0.5, 0.5, 0.5), false);
}

// One contour whose curves cross: the shortcut for a single contour must not hide it.
TEST(WindingOverlaps, SelfCrossingContourOverlaps) {
	expectOverlaps(polygon({0, 0, 1, 1, 1, 0, 0, 1}), true);
}

TEST(WindingOverlaps, TwoCrossingContoursOverlap) {
	expectOverlaps(joined(rectangle(0, 0, 0.6, 0.6), rectangle(0.4, 0.4, 1, 1)), true);
}

// Nested contours: a hole (opposite windings) is simple, the same winding twice is not, though
// no curves meet.
TEST(WindingOverlaps, NestedContoursOverlapOnlyWithTheSameWinding) {
	expectOverlaps(joined(rectangle(0, 0, 1, 1), clockwiseRectangle(0.25, 0.25, 0.75, 0.75)), false);
	expectOverlaps(joined(rectangle(0, 0, 1, 1), rectangle(0.25, 0.25, 0.75, 0.75)), true);
}

// Contours whose boxes are disjoint never meet, but their windings must still share one sign.
TEST(WindingOverlaps, DisjointContoursOverlapOnlyWithOppositeWindings) {
	expectOverlaps(joined(rectangle(0, 0, 0.4, 0.4), rectangle(0.6, 0.6, 1, 1)), false);
	expectOverlaps(joined(rectangle(0, 0, 0.4, 0.4), clockwiseRectangle(0.6, 0.6, 1, 1)), true);
}

// A ring whose hole runs 1e-5 of the extent inside its rim: no curves meet, so it is simple.
// Boxes alone do not part the close arcs (their pieces' boxes overlap down to pieces as short
// as the gap, past the pair tests' budget, which counts as meeting); the chord bands do.
TEST(WindingOverlaps, CloseParallelArcsDoNotMeet) {
	expectOverlaps(joined(circle(0.5, 0.5, 0.5), circle(0.5, 0.5, 0.49999, 16, true)), false);
	expectOverlaps(joined(circle(0.5, 0.5, 0.5), circle(0.5, 0.5, 0.49999, 16, false)), true);
}

// Contours that touch at a corner meet (within the tolerance), whatever their windings.
TEST(WindingOverlaps, TouchingContoursOverlap) {
	expectOverlaps(joined(rectangle(0, 0, 0.5, 0.5), rectangle(0.5, 0.5, 1, 1)), true);
}

// An open contour (its last end is not its first start) has no joint closing it: its last curve
// ends on its first one's side, which meets it.
TEST(WindingOverlaps, OpenContourMeetsWhereItDoesNotClose) {
	Curves open = rectangle(0, 0, 1, 1);

	open.back().x3 = 0.01f;
	expectOverlaps(open, true);
}

// Undefined windings take the path that is right for any shape.
TEST(WindingOverlaps, NonFiniteCurvesCountAsOverlapping) {
	Curves curves = rectangle(0, 0, 1, 1);

	curves[1].x2 = std::numeric_limits<slug_t>::infinity();
	expectOverlaps(curves, true);
}

TEST(WindingOverlaps, RandomContoursReportEverySampledOverlap) {
	std::mt19937 rng(13);
	std::uniform_real_distribution<double> centre(0.2, 0.8);
	std::uniform_int_distribution<int> points(3, 9);
	std::uniform_int_distribution<int> contours(1, 4);
	int overlapping = 0;
	int reportedOnly = 0;
	int simple = 0;

	for(int shape = 0; shape < 400; shape++) {
		Curves curves;

		for(int c = contours(rng); c > 0; c--) curves = joined(curves, randomContour(rng, centre(rng), centre(rng), 0.2, points(rng)));

		const bool sampled = sampledWindingsOverlap(curves, 48);
		const bool reported = windingOverlaps(curves);

		if(sampled) {
			EXPECT_TRUE(reported) << "shape " << shape;
		}

		overlapping += sampled;
		reportedOnly += reported && !sampled;
		simple += !reported;
	}

	// Both answers occur, so the comparison decides something; the test reports more than
	// sampling proves (curves that meet, regions between the samples), not everything.
	EXPECT_GT(overlapping, 40);
	EXPECT_GT(simple, 40);
	EXPECT_LT(reportedOnly, 200);
}

// Every glyph of the charmap as build() stores it (one test object reused shape after shape).
TEST(WindingOverlaps, EveryDejaVuGlyphReportsItsSampledOverlaps) {
	Atlas atlas;

	freetype::loadAllFontGlyphs(FONT, atlas);
	atlas.build();

	Curves local;
	std::size_t overlapping = 0;
	std::size_t proven = 0;

	for(const Shape& shape : atlas.shapes()) {
		shape.toLocal(local);

		const bool sampled = !local.empty() && sampledWindingsOverlap(local, 16);

		if(sampled) {
			EXPECT_TRUE(shape.windingOverlaps) << shape.key.str();
		}

		overlapping += shape.windingOverlaps;
		proven += sampled;
	}

	// Some glyphs overlap (U+00C7's cedilla crosses its C), most do not.
	EXPECT_GT(proven, 0u);
	EXPECT_GE(overlapping, proven);
	EXPECT_LT(overlapping, atlas.shapes().size() / 4);
	EXPECT_TRUE(atlas.getShape(Key(0xC7u))->windingOverlaps);
	EXPECT_FALSE(atlas.getShape(Key('o'))->windingOverlaps);
}

} // namespace
