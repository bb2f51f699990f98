// The stress families on the CPU renderer (label "stress"; ./build.sh stress), each within
// bounds 15 % above the figures measured when they were set.

#include <gtest/gtest.h>

#include "stress_check.hpp"

using namespace slughorn::stress;

#if SLUGHORN_HAS_FREETYPE
TEST(StressCpu, DejaVuAsciiScaledAndTranslated) {
	checkCpu("glyphs", glyphFamily(), {0.00226, 0.0133});
}
#endif

TEST(StressCpu, CanvasShapesScaledAndTranslated) {
	checkCpu("canvas shapes", canvasFamily(), {0.00223, 0.0118});
}

TEST(StressCpu, DegenerateCurves) {
	checkCpu("degenerate", degenerateFamily(), {0.00134, 0.0105});
}

TEST(StressCpu, AlignmentAndTopology) {
	checkCpu("alignment", alignmentFamily(), {0.00578, 0.0242});
}
