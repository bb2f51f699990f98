// The user guide's clock (14.6): three shapes in one CompositeShape (face, baked tick ring, hand),
// the face and ticks with centered origins and the hand with its pivot at the center, so every
// quad anchors at the same point; effect 8 (spin) turns the hand in the vertex shader, with no
// CPU work per frame.
//
//   osgslug-clock [out.png] [--size N] [--window] [--frames N]   (frames are 0.25 s apart)

#include <cstdio>
#include <numbers>

#include <osgSlug/ShapeDrawable.hpp>
#include <slughorn/canvas.hpp>

#include "headless_view.hpp"

namespace {

using namespace slughorn::literals;
using Origin = slughorn::Origin;

constexpr slughorn::slug_t CX = 0.5_cv;
constexpr slughorn::slug_t CY = 0.5_cv;
// The hand's angular speed in radians per second (clockwise: a quarter turn a second).
constexpr slughorn::slug_t HAND_SPEED = slughorn::slug_t(-std::numbers::pi / 2);

} // namespace

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/clock.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-clock [out.png] [--size N] [--window] [--frames N]", defaults);

	if(!args) return 2;

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas;
		slughorn::canvas::Canvas canvas(*atlas);

		// The face.
		canvas.beginPath().circle(CX, CY, 0.45_cv).fill({0.93f, 0.92f, 0.86f, 1}, 1_cv, "clock_face", Origin(Origin::Type::Centered));

		// Pattern 7: twelve ticks stroked under a rotated CTM, all committed as one shape.
		canvas.beginPath();

		for(int i = 0; i < 12; i++) {
			canvas.save().translate(CX, CY).rotate(i * 2 * std::numbers::pi / 12).moveTo(0, i % 3 == 0 ? 0.3_cv : 0.34_cv).lineTo(0, 0.4_cv);
			canvas.strokePath(i % 3 == 0 ? 0.03_cv : 0.015_cv);
			canvas.restore();
		}

		canvas.fill({0.15f, 0.16f, 0.2f, 1}, 1_cv, "clock_ticks", Origin(Origin::Type::Centered));

		// Pattern 8: the hand authored from the center up, its pivot stored as the layer's origin.
		canvas.setLineCap(slughorn::canvas::LineCap::Round);
		canvas.beginPath().moveTo(CX, CY).lineTo(CX, CY + 0.32_cv);

		slughorn::Layer hand = canvas.stroke(0.03_cv, {0.85f, 0.2f, 0.15f, 1}, 1_cv, "clock_hand", Origin(CX, CY));
		slughorn::CompositeShape clock = canvas.finalize("clock");

		// Effect 8 spins a layer about its origin at effectParam radians per second.
		clock.layer(hand.key).effectId = osgSlug::ShapeDrawable::EFFECT_SPIN;
		clock.layer(hand.key).effectParam = HAND_SPEED;

		const osg::ref_ptr<osg::Node> scene = example::compositeScene(*atlas, clock);

		example::ViewOptions view;

		view.width = view.height = args->size;
		example::present(scene.get(), view, *args);
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-clock: %s\n", e.what());

		return 1;
	}

	return 0;
}
