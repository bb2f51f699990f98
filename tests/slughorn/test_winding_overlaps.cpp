// Shape::windingOverlaps (the build's overlap test) against its definition,
// !exact::hasSimpleWinding: on hand-made cases each shortcut must still detect, on random
// contours, and on every DejaVu glyph as the atlas build stores it.

#include <gtest/gtest.h>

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

// Contours that touch at a corner meet (within the tolerance), whatever their windings.
TEST(WindingOverlaps, TouchingContoursOverlap) {
	expectOverlaps(joined(rectangle(0, 0, 0.5, 0.5), rectangle(0.5, 0.5, 1, 1)), true);
}

// An open contour (its last end is not its first start) has no joint closing it.
TEST(WindingOverlaps, OpenContourAgreesWithTheDefinition) {
	Curves open = rectangle(0, 0, 1, 1);

	open.back().x3 = 0.01f;
	EXPECT_EQ(windingOverlaps(open), !exact::hasSimpleWinding(open));
}

TEST(WindingOverlaps, RandomContoursAgreeWithTheDefinition) {
	std::mt19937 rng(13);
	std::uniform_real_distribution<double> centre(0.2, 0.8);
	std::uniform_int_distribution<int> points(3, 9);
	std::uniform_int_distribution<int> contours(1, 4);
	int overlapping = 0;

	for(int shape = 0; shape < 400; shape++) {
		Curves curves;

		for(int c = contours(rng); c > 0; c--) curves = joined(curves, randomContour(rng, centre(rng), centre(rng), 0.2, points(rng)));

		const bool expected = !exact::hasSimpleWinding(curves);

		EXPECT_EQ(windingOverlaps(curves), expected) << "shape " << shape;
		overlapping += expected;
	}

	// Both answers occur, so the comparison decides something.
	EXPECT_GT(overlapping, 40);
	EXPECT_LT(overlapping, 360);
}

// Every glyph of the charmap as build() stores it (one test object reused shape after shape).
TEST(WindingOverlaps, EveryDejaVuGlyphAgreesWithTheDefinition) {
	Atlas atlas;

	freetype::loadAllFontGlyphs(FONT, atlas);
	atlas.build();

	Curves local;
	std::size_t overlapping = 0;

	for(const Shape& shape : atlas.shapes()) {
		shape.toLocal(local);

		const bool expected = !local.empty() && !exact::hasSimpleWinding(local);

		EXPECT_EQ(shape.windingOverlaps, expected) << shape.key.str();
		overlapping += expected;
	}

	EXPECT_GT(overlapping, 0u);
}

} // namespace
