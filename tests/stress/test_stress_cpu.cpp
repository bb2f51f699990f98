// The stress families on the CPU renderer (label "stress"; ./build.sh stress).

#include <gtest/gtest.h>

#include "stress_check.hpp"

using namespace slughorn::stress;

#if SLUGHORN_HAS_FREETYPE
TEST(StressCpu, DejaVuAsciiScaledAndTranslated) {
	checkCpu("glyphs", glyphFamily());
}
#endif

TEST(StressCpu, CanvasShapesScaledAndTranslated) {
	checkCpu("canvas shapes", canvasFamily());
}

TEST(StressCpu, DegenerateCurves) {
	checkCpu("degenerate", degenerateFamily());
}

TEST(StressCpu, AlignmentAndTopology) {
	checkCpu("alignment", alignmentFamily());
}
