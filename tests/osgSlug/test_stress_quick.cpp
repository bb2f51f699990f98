// A quick subset of the stress families through the GPU shader (full runs: tests/stress/gl/),
// each within bounds 15 % above the figures measured when they were set.

#include <gtest/gtest.h>

#include "../stress/gl/stress_gl_check.hpp"

using namespace slughorn::stress;

#if SLUGHORN_HAS_FREETYPE
TEST(StressQuickGpu, DejaVuAscii) {
	checkGpu("glyphs (quick)", subset(glyphFamily(), 97, 11), GpuPath::SSBO, {0.00276, 0.0143});
}
#endif

TEST(StressQuickGpu, CanvasAndDegenerate) {
	checkGpu("canvas shapes (quick)", subset(canvasFamily(), 11, 4), GpuPath::GL3, {0.00255, 0.0128});
	checkGpu("degenerate (quick)", subset(degenerateFamily(), 9, 2), GpuPath::SSBO, {0.00147, 0.0107});
}

TEST(StressQuickGpu, AlignmentAndTopology) {
	checkGpu("alignment (quick)", subset(alignmentFamily(), 7, 3), GpuPath::GL3, {0.00349, 0.0179});
}

TEST(StressQuickGpu, SteepPerspective) {
	const PerspectiveErrors e = perspectiveErrors("perspective (quick)", subset(canvasFamily(), 1000, 2 * 20 + 5), 85.0, GpuPath::SSBO, 8);

	EXPECT_EQ(e.exact.streaks, 0u) << e.streaking;
	slughorn::test::expectWithin(e.exact, {0.00143, 0.0112}, "perspective (quick)");
}

// The same subsets in the exact-area mode, within bounds 15 % above the figures measured: the
// 8-bit channel's rounding on the shapes it integrates, and the rays' errors on the degenerate
// and alignment cases whose windings overlap. (Against the CPU renderer the far-translated cases
// differ by up to 0.08: there the drawn positions, 1e4 em from the origin, carry float's 1e-3 em.)
TEST(StressQuickGpu, ExactArea) {
	using slughorn::render::Quality;
#if SLUGHORN_HAS_FREETYPE
	checkGpu("glyphs (quick)", subset(glyphFamily(), 97, 11), GpuPath::SSBO, {4.8e-4, 3.05e-3}, Quality::Exact);
#endif
	checkGpu("canvas shapes (quick)", subset(canvasFamily(), 11, 4), GpuPath::GL3, {7.8e-4, 5.4e-3}, Quality::Exact);
	checkGpu("degenerate (quick)", subset(degenerateFamily(), 9, 2), GpuPath::SSBO, {1.9e-4, 3.07e-3}, Quality::Exact);
	checkGpu("alignment (quick)", subset(alignmentFamily(), 7, 3), GpuPath::GL3, {3.08e-3, 1.63e-2}, Quality::Exact);

	const PerspectiveErrors e = perspectiveErrors("perspective (quick)", subset(canvasFamily(), 1000, 2 * 20 + 5), 85.0, GpuPath::SSBO, 8, Quality::Exact);

	EXPECT_EQ(e.exact.streaks, 0u) << e.streaking;
	slughorn::test::expectWithin(e.exact, {1.56e-3, 1.14e-2}, "perspective (quick), exact");
}
