#pragma once

// A small built atlas that uses every serialized feature: codepoint and named keys, an empty
// shape, explicit splits (an indirect axis), even-odd fill, shifted origins, composites whose
// layers set every field, and gradients of each type. Shared by the serialization tests and
// the fuzz seed corpus (tests/fuzz/corpus/features.slug[b] are this atlas, written).

#include <numbers>

#include <slughorn/atlas.hpp>

#include "test_shapes.hpp"

namespace slughorn::test {

inline Atlas featureAtlas() {
	using namespace slughorn::literals;

	Atlas atlas(64);
	Atlas::ShapeInfo square;

	square.curves = rectangle(0.1, 0.0, 0.7, 0.6);
	square.autoMetrics = false;
	square.bearingX = 0.1_cv;
	square.bearingY = 0.6_cv;
	square.width = 0.6_cv;
	square.height = 0.6_cv;
	square.advance = 0.8_cv;
	atlas.addShape('A', square);

	Atlas::ShapeInfo ring;

	ring.curves = joined(circle(0.5, 0.5, 0.4, 12), circle(0.5, 0.5, 0.2, 8, true));
	ring.splitsX = {Atlas::SPLIT_05, Atlas::SPLIT_16, Atlas::SPLIT_17};
	ring.numBandsY = 3;
	ring.origin = Origin(Origin::Type::Centered);
	ring.advance = 1;
	atlas.addShape("ring", ring);

	Atlas::ShapeInfo star;

	star.curves = polygon({0.5, 1.0, 0.2, 0.0, 1.0, 0.65, 0.0, 0.65, 0.8, 0.0});
	star.fillRule = FillRule::EvenOdd;
	star.origin = Origin(0.25_cv, -0.5_cv);
	atlas.addShape(0x2605u, star);

	Atlas::ShapeInfo space;

	space.advance = 0.3_cv;
	atlas.addShape(' ', space);

	GradientInfo linear;

	linear.type = GradientInfo::Type::Linear;
	linear.transform = buildLinearGradientMatrix(0, 0, 1, 0.5_cv);
	linear.stops = {{0, {1, 0, 0, 1}}, {0.5_cv, {0, 1, 0, 0.5_cv}}, {1, {0, 0, 1, 1}}};

	GradientInfo radial;

	radial.type = GradientInfo::Type::Radial;
	radial.transform = buildRadialGradientMatrix(0.5_cv, 0.5_cv, 0.4_cv);
	radial.innerRadius = 0.25_cv;
	radial.stops = {{0, {1, 1, 0, 1}}, {1, {0, 0, 0, 0}}};

	GradientInfo sweep;

	sweep.type = GradientInfo::Type::Sweep;
	sweep.transform = buildSweepGradientMatrix(0.5_cv, 0.5_cv, 0.3_cv, cv(std::numbers::pi));
	sweep.stops = {{0, {0, 0, 0, 1}}, {0.5_cv, {1, 1, 1, 1}}, {0.5_cv, {0.2_cv, 0.4_cv, 0.6_cv, 1}}, {1, {1, 0, 1, 1}}};

	const uint32_t linearId = atlas.addGradient(linear);
	const uint32_t radialId = atlas.addGradient(radial);

	atlas.addGradient(sweep);

	CompositeShape badge;

	badge.advance = 1.25_cv;
	badge.layers.push_back(Layer{.key = "ring", .color = {0.1_cv, 0.2_cv, 0.3_cv, 0.9_cv}, .transform = {0.5_cv, 0.5_cv, -0.1_cv},
		.scale = 1.5_cv, .effectId = 3, .gradientId = radialId, .expand = 0.02_cv, .visible = true, .effectParam = 0.75_cv});
	badge.layers.push_back(Layer{.key = 'A', .color = {1, 1, 1, 1}, .transform = {0.2_cv, 0.1_cv, 0}, .scale = 0.5_cv,
		.gradientId = linearId});
	badge.layers.push_back(Layer{.key = "motion-path", .visible = false});
	atlas.addComposite("badge", badge);
	atlas.addComposite(0xE000u, CompositeShape{{Layer{.key = 0x2605u, .color = {1, 0.5_cv, 0, 1}}}, 1});

	atlas.build();

	return atlas;
}

// featureAtlas() with format 3's gradient fields: a reflected copy of its linear gradient and a
// repeating two-circle copy of its radial one, drawn by a composite (tests/fuzz/corpus/
// gradient-modes.slug[b] are this atlas, written).
inline Atlas gradientModesAtlas() {
	using namespace slughorn::literals;

	Atlas atlas = featureAtlas();
	GradientInfo reflected = atlas.gradients().at(0);
	GradientInfo focal = atlas.gradients().at(1);

	reflected.spread = GradientInfo::Spread::Reflect;
	focal.focalX = 0.375_cv;
	focal.focalY = -0.25_cv;
	focal.spread = GradientInfo::Spread::Repeat;

	const uint32_t reflectedId = atlas.addGradient(reflected);
	const uint32_t focalId = atlas.addGradient(focal);

	atlas.addComposite("modes", CompositeShape{{Layer{.key = 'A', .gradientId = reflectedId}, Layer{.key = "ring", .gradientId = focalId}}, 1});
	atlas.build();

	return atlas;
}

} // namespace slughorn::test
