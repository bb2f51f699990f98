// The stress families through the GPU shader on both drawables (label "stress").

#include <gtest/gtest.h>

#include <algorithm>

#include "stress_gl_check.hpp"

using namespace slughorn::stress;

namespace {

// Glyphs with counters, diagonals and thin joins, and two Canvas shapes, at unit scale, seen at
// steep angles.
Family perspectiveShapes() {
	const std::vector<std::string> names = {"glyph U+0052 x1.000000", "glyph U+0067 x1.000000", "glyph U+0040 x1.000000", "glyph U+0057 x1.000000",
		"glyph U+0069 x1.000000", "ring x1.000000", "stroked rounded rect x1.000000"};
	Family all = canvasFamily();
	Family shapes;
#if SLUGHORN_HAS_FREETYPE
	const Family glyphs = glyphFamily();

	all.insert(all.end(), glyphs.begin(), glyphs.end());
#endif

	for(const StressCase& c : all) {
		if(std::find(names.begin(), names.end(), c.name) != names.end()) shapes.push_back(c);
	}

	return shapes;
}

} // namespace

#if SLUGHORN_HAS_FREETYPE
TEST(StressGpu, DejaVuAsciiScaledAndTranslated) {
	const Family glyphs = glyphFamily();

	checkGpu("glyphs", glyphs, GpuPath::SSBO, {1, 1});
	checkGpu("glyphs", glyphs, GpuPath::GL3, {1, 1});
}
#endif

TEST(StressGpu, CanvasShapesScaledAndTranslated) {
	checkGpu("canvas shapes", canvasFamily(), GpuPath::SSBO, {1, 1});
	checkGpu("canvas shapes", canvasFamily(), GpuPath::GL3, {1, 1});
}

TEST(StressGpu, DegenerateCurves) {
	checkGpu("degenerate", degenerateFamily(), GpuPath::SSBO, {1, 1});
	checkGpu("degenerate", degenerateFamily(), GpuPath::GL3, {1, 1});
}

TEST(StressGpu, AlignmentAndTopology) {
	checkGpu("alignment", alignmentFamily(), GpuPath::SSBO, {1, 1});
	checkGpu("alignment", alignmentFamily(), GpuPath::GL3, {1, 1});
}

// Up to 80 degrees: no streaks against the supersampled footprint coverage, on average within
// 1/255 of it, and on average within 1/255 of the CPU renderer (which filters with one isotropic
// scale per pixel where the GPU uses one per axis). Past that a footprint is over 5 times longer
// than wide, more than the two axis-aligned ray filters follow: with up to 8 footprint pieces
// (osgSlug::setFootprintPieces) 80 and 85 degrees have no streaks and stay within 1/255 of the
// footprint coverage on average; 85 degrees without pieces is reported (1 pixel just over 0.5).
TEST(StressGpu, SteepPerspective) {
	const Family shapes = perspectiveShapes();

	for(GpuPath path : {GpuPath::SSBO, GpuPath::GL3}) {
		for(double tilt : {45.0, 60.0, 75.0, 80.0}) {
			const PerspectiveErrors e = perspectiveErrors("perspective", shapes, tilt, path);

			EXPECT_EQ(e.exact.streaks, 0u) << e.streaking;
			EXPECT_LE(e.exact.meanAbs, 1.0 / 255);
			EXPECT_LE(e.cpu.meanAbs, 1.0 / 255);
		}

		for(double tilt : {80.0, 85.0}) {
			const PerspectiveErrors e = perspectiveErrors("perspective", shapes, tilt, path, 8);

			EXPECT_EQ(e.exact.streaks, 0u) << e.streaking;
			EXPECT_LE(e.exact.meanAbs, 1.0 / 255);
		}

		perspectiveErrors("perspective (reported only)", shapes, 85.0, path);
	}
}
