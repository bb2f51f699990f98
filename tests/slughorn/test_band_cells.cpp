// The cell table on grids whose columns span several 64-bit mask words: a curve's crossed cells
// are set as one rectangle, word by word (CellClassifier), and the decoder's check of the table
// must accept the result.

#include <gtest/gtest.h>

#include "slughorn/atlas.hpp"
#include "slughorn/render.hpp"
#include "test_shapes.hpp"

namespace {

using namespace slughorn;

// Two squares of the same orientation (winding 2 in the inner one) cut into 8 x 150 bands: the
// inner square's edges at y = 0.3 and 0.7 lie in rows 45 and 105, on both sides of the first
// word's last row (63).
TEST(BandCells, ConstantCellsAcrossMaskWords) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;

	info.curves = test::joined(test::rectangle(0, 0, 1, 1), test::rectangle(0.3, 0.3, 0.7, 0.7));
	info.numBandsX = 8;
	info.numBandsY = 150;
	atlas.addShape("sq", info);
	atlas.build();

	ASSERT_TRUE(atlas.getShape("sq")->bandCells);

	// decode() checks every constant cell against the band lists: a cell left out of a curve's
	// rectangle would be refused here.
	const render::Sampler sampler = render::decode(atlas, "sq");

	// Column 4 (x 0.5 .. 0.625) meets only horizontal edges. Windows of 1/4096 stay inside one
	// cell: constant cells in the first word (row 22), the second (rows 75 and 99) and the third
	// (row 135) need no curve; rows 45 and 105 hold the inner square's edges.
	for(const float y : {0.15f, 0.503f, 0.663f, 0.903f}) EXPECT_EQ(sampler.renderSampleBanded(0.56f, y, 4096).iters, 0u) << y;
	for(const float y : {0.3f, 0.7f}) EXPECT_GT(sampler.renderSampleBanded(0.56f, y + 0.001f, 4096).iters, 0u) << y;
}

} // namespace
