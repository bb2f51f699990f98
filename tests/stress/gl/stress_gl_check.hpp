#pragma once

// The stress families through the GPU shader (osgSlug's drawables, headless on EGL: llvmpipe
// here), compared with exact coverage and with the CPU renderer; and steep perspective views,
// compared with a supersampled exact winding test of each pixel's footprint.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <osg/Geode>
#include <osgSlug/Atlas.hpp>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>

#include "../../osgSlug/gl_harness.hpp"
#include "../stress_check.hpp"

namespace slughorn::stress {

enum class GpuPath { SSBO, GL3 };

inline const char* pathName(GpuPath path) {
	return path == GpuPath::SSBO ? "SSBO" : "GL3";
}

// A scene of one drawable of `path` drawing `composite` in `quality`.
inline osg::ref_ptr<osg::Geode> sceneOf(GpuPath path, osgSlug::Atlas* atlas, const CompositeShape& composite, render::Quality quality = render::Quality::Rays) {
	osg::ref_ptr<osgSlug::ShapeDrawable> drawable;

	if(path == GpuPath::SSBO) drawable = new osgSlug::SSBOShapeDrawable(atlas, composite);
	else drawable = new osgSlug::GL3ShapeDrawable(atlas, composite);

	drawable->compile();
	drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());
	osgSlug::setQualityMode(drawable->getOrCreateStateSet(), quality == render::Quality::Exact ? osgSlug::QualityMode::Exact : osgSlug::QualityMode::Rays);

	osg::ref_ptr<osg::Geode> geode = new osg::Geode;

	geode->addDrawable(drawable.get());

	return geode;
}

// Renders every case of the family with the GPU path in `quality` and checks that no case streaks against
// exact coverage (beyond the 8-bit channel's rounding), that the totals against exact coverage
// are within `bounds` and that it agrees with the CPU renderer on average within one 8-bit
// step; prints both totals. (A pixel whose center is exactly a vertex may differ between the two
// by 0.5 where the GPU's interpolated sample position is an ulp off the CPU's: both answers are
// within 0.25 of exact.)
inline void checkGpu(const std::string& name, const Family& family, GpuPath path, const test::ErrorBounds& bounds, render::Quality quality = render::Quality::Rays) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(1024);

	addCases(*atlas, family);
	atlas->build();
	atlas->packTextures();

	std::vector<render::Grid> gpu;

	for(std::size_t i = 0; i < family.size(); i++) {
		const osg::ref_ptr<osg::Image> image =
			osgSlug::test::render(sceneOf(path, atlas.get(), osgSlug::ShapeDrawable::compositeFor(*atlas, "case" + std::to_string(i)), quality).get(),
				osgSlug::test::View::ortho(family[i].frame));

		gpu.push_back(osgSlug::test::alphaGrid(*image, family[i].frame.width, family[i].frame.height));
	}

	const FamilyErrors exact = compareFamily(family, gpu, exactCoverage(family), test::STREAK_8BIT);
	const FamilyErrors cpu = compareFamily(family, gpu, asReference(cpuCoverage(*atlas, family, quality)), test::STREAK_8BIT);
	const std::string label = std::string("GPU ") + pathName(path) + " " + name + (quality == render::Quality::Exact ? " exact" : "");

	test::report(label.c_str(), exact.total);
	test::report((label + " vs CPU").c_str(), cpu.total);
	EXPECT_EQ(exact.total.streaks, 0u) << describe(exact);
	test::expectWithin(exact.total, bounds, label);
	EXPECT_LE(cpu.total.meanAbs, 1.0 / 255) << describe(cpu);
}

// Pixel coverage of a shape (em-space curves, drawn at `scale` from `origin` on z = 0) seen
// through `view`: the fraction of samples x samples points of each pixel whose unprojected
// position is inside under `rule` (exact winding numbers).
inline std::vector<double> projectedCoverage(const Curves& curves, FillRule rule, const osgSlug::test::View& view, osg::Vec2d origin,
	double scale, int samples) {
	std::vector<double> coverage(std::size_t(view.width) * std::size_t(view.height), 0.0);

	for(int row = 0; row < view.height; row++) {
		for(int col = 0; col < view.width; col++) {
			int inside = 0;

			for(int sy = 0; sy < samples; sy++) {
				for(int sx = 0; sx < samples; sx++) {
					const double wx = col + (sx + 0.5) / samples;
					const double wy = view.height - row - (sy + 0.5) / samples;
					const osg::Vec3d p = osgSlug::test::unprojectWindow(view, wx, wy);
					const int winding = exact::windingNumber(curves, (p.x() - origin.x()) / scale, (p.y() - origin.y()) / scale);

					inside += rule == FillRule::EvenOdd ? (winding & 1) : (winding != 0);
				}
			}

			coverage[std::size_t(row) * std::size_t(view.width) + std::size_t(col)] = double(inside) / double(samples * samples);
		}
	}

	return coverage;
}

struct PerspectiveErrors {
	test::ErrorStats exact; // against the supersampled footprint coverage
	test::ErrorStats cpu;   // against the CPU renderer (one isotropic scale per pixel)
	std::string streaking;  // the cases that streak against exact coverage
};

// Shapes on a plane tilted away from the camera by `tilt` degrees (and turned about the view
// axis), through a perspective camera, with footprints cut into up to `maxPieces` pieces
// (osgSlug::setFootprintPieces; 1 = off), in `quality`: GPU against the supersampled footprint
// coverage and against the CPU renderer at the unprojected pixel centers; prints both totals.
inline PerspectiveErrors perspectiveErrors(const std::string& name, const Family& shapes, double tilt, GpuPath path, int maxPieces = 1,
	render::Quality quality = render::Quality::Rays) {
	osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(1024);

	addCases(*atlas, shapes);
	atlas->build();
	atlas->packTextures();

	PerspectiveErrors errors;
	constexpr double scale = 40.0; // object units per em

	for(std::size_t i = 0; i < shapes.size(); i++) {
		const Key key = "case" + std::to_string(i);
		const CurveExtent e = exactExtent(shapes[i].curves);
		const osg::Vec2d origin(-0.5 * (e.minX + e.maxX) * scale, -0.5 * (e.minY + e.maxY) * scale);

		osgSlug::test::View view;

		view.width = view.height = int(FRAME_PIXELS) * 2;
		view.view = osg::Matrixd::rotate(osg::DegreesToRadians(17.0 + 11.0 * double(i)), osg::Vec3d(0, 0, 1)) *
			osg::Matrixd::rotate(osg::DegreesToRadians(-tilt), osg::Vec3d(1, 0, 0)) * osg::Matrixd::translate(0, 0, -60);
		view.projection = osg::Matrixd::perspective(45.0, 1.0, 1.0, 500.0);

		CompositeShape composite = osgSlug::ShapeDrawable::compositeFor(*atlas, key);

		composite.layers[0].scale = slug_t(scale);
		composite.layers[0].transform = {slug_t(origin.x()), slug_t(origin.y()), 0};

		const osg::ref_ptr<osg::Geode> scene = sceneOf(path, atlas.get(), composite, quality);

		osgSlug::setFootprintPieces(scene->getOrCreateStateSet(), maxPieces);

		const osg::ref_ptr<osg::Image> image = osgSlug::test::render(scene.get(), view);
		const render::Grid gpu = osgSlug::test::alphaGrid(*image, uint32_t(view.width), uint32_t(view.height));
		const render::Sampler sampler = render::decode(*atlas, key);
		const render::Grid cpu = osgSlug::test::cpuCoverage(sampler, view, origin, scale, quality);
		const std::vector<double> reference = projectedCoverage(shapes[i].curves, shapes[i].rule, view, origin, scale, 8);
		const test::ErrorStats againstExact = test::compare(gpu, reference, test::STREAK_8BIT);
		const test::ErrorStats againstCpu = test::compare(gpu, std::vector<double>(cpu.pixels.begin(), cpu.pixels.end()), test::STREAK_8BIT);

		test::accumulate(errors.exact, againstExact);
		test::accumulate(errors.cpu, againstCpu);

		if(againstExact.streaks > 0) {
			errors.streaking += "\n  " + shapes[i].name + ": " + std::to_string(againstExact.streaks) + " streaks, max " + std::to_string(againstExact.max);
		}
	}

	const std::string label = std::string("GPU ") + pathName(path) + " " + name + " tilted " + std::to_string(int(tilt)) + " deg" +
		(maxPieces > 1 ? ", up to " + std::to_string(maxPieces) + " pieces" : "") + (quality == render::Quality::Exact ? ", exact" : "");

	test::report(label.c_str(), errors.exact);
	test::report((label + " vs CPU").c_str(), errors.cpu);

	return errors;
}

} // namespace slughorn::stress
