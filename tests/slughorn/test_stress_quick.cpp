// A quick subset of every stress family on the CPU renderer (the full runs carry the "stress"
// label: tests/stress/), each within bounds 15 % above the figures measured when they were set.

#include <gtest/gtest.h>

#include "../stress/stress_check.hpp"

using namespace slughorn::stress;

#if SLUGHORN_HAS_FREETYPE
TEST(StressQuick, DejaVuAscii) {
	checkCpu("glyphs (quick)", subset(glyphFamily(), 61, 5), {0.00245, 0.0136});
}
#endif

TEST(StressQuick, CanvasShapes) {
	checkCpu("canvas shapes (quick)", subset(canvasFamily(), 7, 3), {0.00215, 0.0115});
}

TEST(StressQuick, DegenerateCurves) {
	checkCpu("degenerate (quick)", subset(degenerateFamily(), 5, 1), {0.00127, 0.0102});
}

TEST(StressQuick, AlignmentAndTopology) {
	checkCpu("alignment (quick)", subset(alignmentFamily(), 5, 2), {0.00566, 0.0225});
}

// The same subsets in the exact-area mode (bounds 15 % above the figures measured): float
// rounding on the shapes it integrates; the degenerate and alignment cases whose windings
// overlap get the rays (and their errors).
TEST(StressQuick, ExactArea) {
#if SLUGHORN_HAS_FREETYPE
	checkCpu("glyphs (quick)", subset(glyphFamily(), 61, 5), {4.1e-8, 1.85e-7}, slughorn::render::Quality::Exact);
#endif
	checkCpu("canvas shapes (quick)", subset(canvasFamily(), 7, 3), {5.5e-8, 2.5e-7}, slughorn::render::Quality::Exact);
	checkCpu("degenerate (quick)", subset(degenerateFamily(), 5, 1), {2.2e-4, 4.3e-3}, slughorn::render::Quality::Exact);
	checkCpu("alignment (quick)", subset(alignmentFamily(), 5, 2), {4.75e-3, 1.91e-2}, slughorn::render::Quality::Exact);
}
