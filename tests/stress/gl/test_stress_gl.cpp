// The stress families through the GPU shader on both drawables (label "stress"), each within
// bounds 15 % above the figures measured when they were set.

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

	checkGpu("glyphs", glyphs, GpuPath::SSBO, {0.00254, 0.0138});
	checkGpu("glyphs", glyphs, GpuPath::GL3, {0.00254, 0.0138});
}
#endif

TEST(StressGpu, CanvasShapesScaledAndTranslated) {
	checkGpu("canvas shapes", canvasFamily(), GpuPath::SSBO, {0.00251, 0.0123});
	checkGpu("canvas shapes", canvasFamily(), GpuPath::GL3, {0.00251, 0.0123});
}

TEST(StressGpu, DegenerateCurves) {
	checkGpu("degenerate", degenerateFamily(), GpuPath::SSBO, {0.00136, 0.0105});
	checkGpu("degenerate", degenerateFamily(), GpuPath::GL3, {0.00136, 0.0105});
}

TEST(StressGpu, AlignmentAndTopology) {
	checkGpu("alignment", alignmentFamily(), GpuPath::SSBO, {0.00584, 0.0242});
	checkGpu("alignment", alignmentFamily(), GpuPath::GL3, {0.00584, 0.0242});
}

// Up to 80 degrees: no streaks against the supersampled footprint coverage, mean and RMS error
// within bounds, and on average close to the CPU renderer (which filters with one isotropic
// scale per pixel where the GPU uses one per axis, so the two part as the footprint stretches:
// measured 0.00104, 0.00190, 0.00332 and 0.00393 mean at 45, 60, 75 and 80 degrees). Past that
// a footprint is over 5 times longer than wide, more than the two axis-aligned ray filters
// follow: with up to 8
// footprint pieces (osgSlug::setFootprintPieces) 80 and 85 degrees have no streaks and stay
// within bounds; 85 degrees without pieces is reported (1 pixel just over 0.5).
TEST(StressGpu, SteepPerspective) {
	const Family shapes = perspectiveShapes();

	// Bounds per tilt: against the footprint coverage, and the mean difference from the CPU
	// renderer; then with footprint pieces, against the footprint coverage.
	struct Tilt {
		double degrees;
		slughorn::test::ErrorBounds exact;
		double fromCpu;
	};
	const Tilt whole[] = {{45.0, {0.00167, 0.0106}, 0.0012}, {60.0, {0.0018, 0.0123}, 0.0021}, {75.0, {0.00213, 0.0161}, 0.0036}, {80.0, {0.0024, 0.0181}, 0.0042}};
	const std::pair<double, slughorn::test::ErrorBounds> pieces[] = {{80.0, {0.00124, 0.0089}}, {85.0, {0.00146, 0.0116}}};

	for(GpuPath path : {GpuPath::SSBO, GpuPath::GL3}) {
		for(const Tilt& tilt : whole) {
			const PerspectiveErrors e = perspectiveErrors("perspective", shapes, tilt.degrees, path);

			EXPECT_EQ(e.exact.streaks, 0u) << e.streaking;
			slughorn::test::expectWithin(e.exact, tilt.exact, "perspective " + std::to_string(int(tilt.degrees)));
			EXPECT_LE(e.cpu.meanAbs, tilt.fromCpu) << "perspective " << tilt.degrees << " against the CPU renderer";
		}

		for(const auto& [tilt, bounds] : pieces) {
			const PerspectiveErrors e = perspectiveErrors("perspective", shapes, tilt, path, 8);

			EXPECT_EQ(e.exact.streaks, 0u) << e.streaking;
			slughorn::test::expectWithin(e.exact, bounds, "perspective " + std::to_string(int(tilt)) + ", pieces");
		}

		perspectiveErrors("perspective (reported only)", shapes, 85.0, path);
	}
}

// Every family in the exact-area mode on both paths, and steep views with footprint pieces:
// no streaks, within bounds 15 % above the figures measured (the 8-bit channel's rounding and
// the far-translated cases' float positions on the shapes it integrates, the rays' errors on the
// degenerate and alignment cases whose windings overlap; under perspective each piece's box is
// the shape-axis square of its size, not its footprint's exact parallelogram).
TEST(StressGpu, ExactArea) {
	using slughorn::render::Quality;
	struct Tilt {
		double degrees;
		int pieces;
		slughorn::test::ErrorBounds bounds;
	};

	for(GpuPath path : {GpuPath::SSBO, GpuPath::GL3}) {
#if SLUGHORN_HAS_FREETYPE
		checkGpu("glyphs", glyphFamily(), path, {4.5e-4, 3.55e-3}, Quality::Exact);
#endif
		checkGpu("canvas shapes", canvasFamily(), path, {5.2e-4, 3.4e-3}, Quality::Exact);
		checkGpu("degenerate", degenerateFamily(), path, {3.0e-4, 4.27e-3}, Quality::Exact);
		checkGpu("alignment", alignmentFamily(), path, {4.39e-3, 2.11e-2}, Quality::Exact);

		for(const Tilt& tilt : {Tilt{45.0, 1, {1.2e-3, 6.9e-3}}, Tilt{80.0, 8, {1.15e-3, 8.1e-3}}, Tilt{85.0, 8, {1.39e-3, 1.01e-2}}}) {
			const PerspectiveErrors e = perspectiveErrors("perspective", perspectiveShapes(), tilt.degrees, path, tilt.pieces, Quality::Exact);

			EXPECT_EQ(e.exact.streaks, 0u) << e.streaking;
			slughorn::test::expectWithin(e.exact, tilt.bounds, "perspective " + std::to_string(int(tilt.degrees)) + ", exact");
		}
	}
}
