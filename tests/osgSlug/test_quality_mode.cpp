// osgSlug::setQualityMode(stateSet, QualityMode::Exact) on both drawable paths: the GPU's exact
// area against the CPU renderer's (render::Quality::Exact) and against exact coverage, with text
// mode's darkening on top, under rotation and perspective, and the mode's define.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <osgSlug/Atlas.hpp>
#include <slughorn/exact_coverage.hpp>

#include "../slughorn/coverage_check.hpp"
#include "gl_harness.hpp"

namespace {

using namespace osgSlug::test;
using slughorn::render::Quality;
using slughorn::slug_t;

osg::ref_ptr<osgSlug::ShapeDrawable> exactDrawable(Path path, const slughorn::CompositeShape& composite) {
	osg::ref_ptr<osgSlug::ShapeDrawable> drawable = makeDrawable(path, asciiFontAtlas(), composite);

	osgSlug::setQualityMode(drawable->getOrCreateStateSet(), osgSlug::QualityMode::Exact);

	return drawable;
}

struct GlyphCase {
	uint32_t codepoint;
	double pixelsPerEm;
	// Mean error against exact coverage, about 20 % above the figure measured (both paths draw
	// the same pixels): what is left is the 8-bit channel's rounding (max 0.5/255).
	double meanBound;
};

// Each glyph at its size through both paths: within 2/255 of the CPU renderer's exact area at
// every pixel, and against exact coverage within the channel's rounding, where the rays' mean
// error is several times larger.
TEST(QualityMode, ExactGlyphsMatchTheCpuRendererAndExactCoverage) {
	for(const GlyphCase& c : {GlyphCase{'W', 16, 0.00042}, GlyphCase{'g', 24, 0.00025}, GlyphCase{'@', 48, 0.0002}, GlyphCase{'&', 120, 0.000062}}) {
		const slughorn::render::Sampler sampler = slughorn::render::decode(*asciiFontAtlas(), slughorn::Key(c.codepoint));
		const slughorn::Shape& shape = sampler.shape();
		const auto size = uint32_t(std::ceil((std::max(shape.width, shape.height) + 0.2) * c.pixelsPerEm));
		const slughorn::GridFrame frame{shape.bearingX - 0.1 - 0.37 / c.pixelsPerEm, shape.bearingY + 0.1 + 0.21 / c.pixelsPerEm, c.pixelsPerEm, size, size};
		const std::vector<double> exact = slughorn::exact::coverage(shape.curves, frame, shape.fillRule);

		for(Path path : {Path::SSBO, Path::GL3}) {
			const std::string name = std::string(pathName(path)) + " '" + char(c.codepoint) + "' at " + std::to_string(int(c.pixelsPerEm)) + " px/em";
			osg::ref_ptr<osg::Image> image = render(geodeOf(exactDrawable(path, singleLayer(slughorn::Key(c.codepoint))).get()).get(), View::ortho(frame));
			osg::ref_ptr<osg::Image> rays = render(geodeOf(makeDrawable(path, asciiFontAtlas(), singleLayer(slughorn::Key(c.codepoint))).get()).get(), View::ortho(frame));
			const Difference d = compare(*image, sampler.renderFrame(frame, true, Quality::Exact));
			const slughorn::test::ErrorStats error = slughorn::test::compare(alphaGrid(*image, size, size), exact, slughorn::test::STREAK_8BIT);
			const slughorn::test::ErrorStats raysError = slughorn::test::compare(alphaGrid(*rays, size, size), exact, slughorn::test::STREAK_8BIT);

			std::printf("    exact %s: against the CPU %s (%d lit pixels)\n", name.c_str(), d.summary().c_str(), d.litPixels);
			slughorn::test::report(("exact " + name).c_str(), error);
			slughorn::test::report(("rays  " + name).c_str(), raysError);
			EXPECT_GT(d.litPixels, 40) << name;
			EXPECT_LE(d.max, 2) << name << ": " << d.summary();
			EXPECT_EQ(error.streaks, 0u) << name;
			EXPECT_LT(error.meanAbs, c.meanBound) << name;
			EXPECT_LT(error.max, 2.5 / 255) << name;
			EXPECT_LT(error.meanAbs * 3, raysError.meanAbs) << name;
		}
	}
}

// Text mode over the exact area: stem darkening and gamma applied to it (c + c (1 - c) / 2, then
// c^gamma), against the same applied to exact coverage.
TEST(QualityMode, TextModeDarkensTheExactArea) {
	const slughorn::Shape& shape = *asciiFontAtlas()->getShape(slughorn::Key('a'));
	const slughorn::GridFrame frame{-0.05, 0.65, 24, 20, 20};
	const float gamma = 0.8f;
	std::vector<double> darkened;

	for(const double c : slughorn::exact::coverage(shape.curves, frame, shape.fillRule)) darkened.push_back(std::pow(c + c * (1 - c) * 0.5, double(gamma)));

	for(Path path : {Path::SSBO, Path::GL3}) {
		osg::ref_ptr<osgSlug::ShapeDrawable> drawable = exactDrawable(path, singleLayer(slughorn::Key('a')));

		osgSlug::setTextMode(drawable->getOrCreateStateSet(), true, true, gamma);

		osg::ref_ptr<osg::Image> image = render(geodeOf(drawable.get()).get(), View::ortho(frame));
		const slughorn::test::ErrorStats stats = slughorn::test::compare(alphaGrid(*image, frame.width, frame.height), darkened, slughorn::test::STREAK_8BIT);
		const std::string name = std::string("exact text mode, darkened, ") + pathName(path);

		slughorn::test::report(name.c_str(), stats);
		// The text mode's four samples measured 0.0019 mean here (test_drawables' TextMode).
		slughorn::test::expectWithin(stats, {0.00027, 0.00063}, name);
	}
}

// Rotated, and in perspective with footprint pieces on: against the CPU renderer's exact area at
// the same object-space points with the local pixel scale (the GPU's per-axis scale differs
// slightly from the CPU's single one under perspective).
TEST(QualityMode, ExactUnderRotationAndPerspective) {
	const slughorn::render::Sampler sampler = slughorn::render::decode(*asciiFontAtlas(), slughorn::Key('R'));
	const double scale = 40.0;
	const slughorn::Transform at{-15.0f, -20.0f, 0.0f};

	for(const bool perspective : {false, true}) {
		for(Path path : {Path::SSBO, Path::GL3}) {
			osg::ref_ptr<osgSlug::ShapeDrawable> drawable = exactDrawable(path, singleLayer(slughorn::Key('R'), slug_t(scale), at));
			View view;

			view.width = view.height = 64;
			view.view = osg::Matrixd::rotate(osg::DegreesToRadians(30.0), osg::Vec3d(0, 0, 1));

			if(perspective) {
				osgSlug::setFootprintPieces(drawable->getOrCreateStateSet(), 4);
				view.view = view.view * osg::Matrixd::rotate(osg::DegreesToRadians(-35.0), osg::Vec3d(1, 0, 0)) * osg::Matrixd::translate(0, 0, -80);
				view.projection = osg::Matrixd::perspective(45.0, 1.0, 1.0, 500.0);
			}

			else view.projection = osg::Matrixd::ortho(-32.0, 32.0, -32.0, 32.0, -1.0, 1.0);

			osg::ref_ptr<osg::Image> image = render(geodeOf(drawable.get()).get(), view);
			const Difference d = compare(*image, cpuCoverage(sampler, view, {at.x, at.y}, scale, Quality::Exact));
			const std::string name = std::string(pathName(path)) + (perspective ? " perspective" : " rotated 30 degrees");

			std::printf("    exact %s: %s (%d lit pixels)\n", name.c_str(), d.summary().c_str(), d.litPixels);
			EXPECT_GT(d.litPixels, 300) << name;
			EXPECT_LE(d.max, perspective ? 16 : 2) << name << ": " << d.summary();
			EXPECT_LE(d.mean, perspective ? 0.11 : 0.05) << name << ": " << d.summary();
		}
	}
}

// The mode is the OSGSLUG_EXACT define, only while set; the getter reads it back.
TEST(QualityMode, SetsAndRemovesItsDefine) {
	osg::ref_ptr<osg::StateSet> stateSet = new osg::StateSet;

	EXPECT_EQ(osgSlug::getQualityMode(stateSet.get()), osgSlug::QualityMode::Rays);

	osgSlug::setQualityMode(stateSet.get(), osgSlug::QualityMode::Exact);
	EXPECT_NE(stateSet->getDefinePair("OSGSLUG_EXACT"), nullptr);
	EXPECT_EQ(osgSlug::getQualityMode(stateSet.get()), osgSlug::QualityMode::Exact);

	osgSlug::setQualityMode(stateSet.get(), osgSlug::QualityMode::Rays);
	EXPECT_EQ(stateSet->getDefinePair("OSGSLUG_EXACT"), nullptr);
	EXPECT_EQ(osgSlug::getQualityMode(stateSet.get()), osgSlug::QualityMode::Rays);
}

} // namespace
