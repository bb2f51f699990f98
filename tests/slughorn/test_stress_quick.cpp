// A quick subset of every stress family on the CPU renderer (the full runs carry the "stress"
// label: tests/stress/).

#include <gtest/gtest.h>

#include "../stress/stress_check.hpp"

using namespace slughorn::stress;

#if SLUGHORN_HAS_FREETYPE
TEST(StressQuick, DejaVuAscii) {
	checkCpu("glyphs (quick)", subset(glyphFamily(), 61, 5));
}
#endif

TEST(StressQuick, CanvasShapes) {
	checkCpu("canvas shapes (quick)", subset(canvasFamily(), 7, 3));
}

TEST(StressQuick, DegenerateCurves) {
	checkCpu("degenerate (quick)", subset(degenerateFamily(), 5, 1));
}

TEST(StressQuick, AlignmentAndTopology) {
	checkCpu("alignment (quick)", subset(alignmentFamily(), 5, 2));
}
