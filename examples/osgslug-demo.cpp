// The main demo: a headless osgSlug scene, a Canvas card (gradient fills, round-joined strokes,
// a star) with DejaVu text placed by Canvas::text, rendered through EGL into a PNG.
//
//   osgslug-demo [out.png] [--gl3] [--size N] [--window] [--cpu ref.png]

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <osg/Geode>
#include <osgSlug/GL3ShapeDrawable.hpp>
#include <osgSlug/SSBOShapeDrawable.hpp>
#include <slughorn/canvas.hpp>
#include <slughorn/freetype.hpp>

#include "headless_view.hpp"

namespace {

using namespace slughorn::literals;
using slughorn::slug_t;

constexpr slug_t CARD_W = 1000_cv;
constexpr slug_t CARD_H = 250_cv;

// A five-pointed star of outer radius r around (cx, cy).
void starPath(slughorn::canvas::Canvas& canvas, slug_t cx, slug_t cy, slug_t r) {
	canvas.beginPath();

	for(int i = 0; i < 10; i++) {
		const double angle = std::numbers::pi / 2 + i * std::numbers::pi / 5;
		const double radius = i % 2 == 0 ? r : r * 0.45;
		const slug_t x = slughorn::cv(cx + radius * std::cos(angle));
		const slug_t y = slughorn::cv(cy + radius * std::sin(angle));

		if(i == 0) canvas.moveTo(x, y);
		else canvas.lineTo(x, y);
	}

	canvas.closePath();
}

} // namespace

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/demo.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-demo [out.png] [--gl3] [--size N] [--window] [--cpu ref.png]", defaults);

	if(!args) return 2;

	const bool gl3 = args->has("--gl3");

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas(512);
		const std::string font = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

		// Glyphs first: Canvas::text needs their advances.
		slughorn::freetype::loadAsciiFont(font, *atlas);

		const slughorn::FontMetrics metrics = slughorn::freetype::loadFontMetrics(font);
		slughorn::canvas::Canvas canvas(*atlas);
		const slughorn::Color ink{0.95f, 0.96f, 1.0f, 1.0f};

		// The card: a rounded rectangle with a diagonal gradient and a round-joined border.
		canvas.roundedRect(0, 0, CARD_W, CARD_H, 36_cv);
		canvas.fillGradient(canvas.createLinearGradient(0, 0, CARD_W, CARD_H,
			{{0.0f, {0.10f, 0.16f, 0.34f, 1}}, {1.0f, {0.36f, 0.10f, 0.38f, 1}}}));
		canvas.roundedRect(0, 0, CARD_W, CARD_H, 36_cv);
		canvas.setLineJoin(slughorn::canvas::LineJoin::Round);
		canvas.stroke(6_cv, {0.95f, 0.75f, 0.35f, 1});

		// Stars with a radial fill inside sweep-gradient rings.
		for(const slug_t cx : {125_cv, CARD_W - 125_cv}) {
			starPath(canvas, cx, CARD_H * 0.5f, 70_cv);
			canvas.fillGradient(canvas.createRadialGradient(cx, CARD_H * 0.5f, 0, 70_cv,
				{{0.0f, {1.0f, 0.96f, 0.5f, 1}}, {0.6f, {1.0f, 0.5f, 0.1f, 1}}, {1.0f, {0.8f, 0.1f, 0.3f, 1}}}));
			canvas.beginPath();
			canvas.circle(cx, CARD_H * 0.5f, 90_cv);
			canvas.strokeGradient(8_cv, canvas.createSweepGradient(cx, CARD_H * 0.5f, 0.0, 2 * std::numbers::pi,
				{{0.0f, {0.3f, 0.8f, 1.0f, 1}}, {0.5f, {1.0f, 0.4f, 0.8f, 1}}, {1.0f, {0.3f, 0.8f, 1.0f, 1}}}));
		}

		canvas.text("slughorn + osgSlug", 52_cv, CARD_W * 0.5f, CARD_H * 0.5f, ink, metrics,
			slughorn::canvas::TextAnchorY::CapCenter, slughorn::canvas::TextAlignX::Center);

		const slughorn::CompositeShape card = canvas.finalize(slughorn::Key("card"));

		atlas->build();
		atlas->packTextures();

		osg::ref_ptr<osgSlug::ShapeDrawable> drawable;

		if(gl3) drawable = new osgSlug::GL3ShapeDrawable(atlas.get(), card);
		else drawable = new osgSlug::SSBOShapeDrawable(atlas.get(), card);

		drawable->compile();
		drawable->getOrCreateStateSet()->merge(*atlas->createDefaultStateSet());

		osg::ref_ptr<osg::Geode> geode = new osg::Geode;

		geode->addDrawable(drawable.get());

		example::ViewOptions view;

		view.width = args->size;
		view.height = args->size * 3 / 10;
		example::present(geode.get(), view, *args);

		if(!args->cpuOut.empty()) example::writeCpuPNG(geode.get(), view, {{atlas.get(), &card}}, args->cpuOut);
		std::printf("%s path, %zu layers, %zu gradients\n", gl3 ? "GL3" : "SSBO", card.layers.size(), atlas->gradients().size());
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-demo: %s\n", e.what());
		return 1;
	}

	return 0;
}
