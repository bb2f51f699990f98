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

// The exact-area mode over the same families: no streaks; on the shapes it integrates float
// rounding is left (mean 4e-8, worst 4e-6 at the extreme scales and translations), and the
// degenerate and alignment cases whose windings overlap get the rays (and their errors).
#if SLUGHORN_HAS_FREETYPE
TEST(StressCpu, DejaVuAsciiExact) {
	checkCpu("glyphs", glyphFamily(), {4.1e-8, 1.9e-7}, slughorn::render::Quality::Exact);
}
#endif

TEST(StressCpu, CanvasShapesExact) {
	checkCpu("canvas shapes", canvasFamily(), {5.2e-8, 2.35e-7}, slughorn::render::Quality::Exact);
}

TEST(StressCpu, DegenerateCurvesExact) {
	checkCpu("degenerate", degenerateFamily(), {2.46e-4, 4.26e-3}, slughorn::render::Quality::Exact);
}

TEST(StressCpu, AlignmentAndTopologyExact) {
	checkCpu("alignment", alignmentFamily(), {4.29e-3, 2.11e-2}, slughorn::render::Quality::Exact);
}
