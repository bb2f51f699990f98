// The Canvas patterns of the user guide in one card: a stroke with every cap and join, the three
// gradient kinds (a reflected linear, a focal radial, a sweep), a stroked gradient ring, a filled
// glyph outline, and text set along a path.
//
//   osgslug-canvas [out.png] [--size N] [--window] [--cpu ref.png]

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <slughorn/canvas.hpp>
#include <slughorn/freetype.hpp>

#include "headless_view.hpp"

namespace {

using namespace slughorn::literals;
using slughorn::canvas::LineCap;
using slughorn::canvas::LineJoin;
using slughorn::slug_t;

const slughorn::Color INK{0.93f, 0.94f, 0.97f, 1};
const slughorn::Color ORANGE{0.98f, 0.62f, 0.22f, 1};

// A zigzag centerline starting at (x, y): three sharp corners for the join, two ends for the cap.
void zigzag(slughorn::canvas::Canvas& canvas, slug_t x, slug_t y) {
	canvas.beginPath().moveTo(x, y).lineTo(x + 40_cv, y + 60_cv).lineTo(x + 80_cv, y).lineTo(x + 120_cv, y + 60_cv);
}

} // namespace

int main(int argc, char** argv) {
	example::DemoArgs defaults;

	defaults.out = "out/canvas.png";

	const auto args = example::parseArgs(argc, argv, "osgslug-canvas [out.png] [--size N] [--window] [--cpu ref.png]", defaults);

	if(!args) return 2;

	try {
		osg::ref_ptr<osgSlug::Atlas> atlas = new osgSlug::Atlas;
		const std::string font = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

		slughorn::freetype::loadAsciiFont(font, *atlas);

		const slughorn::FontMetrics metrics = slughorn::freetype::loadFontMetrics(font);
		slughorn::canvas::Canvas canvas(*atlas);

		canvas.beginPath().roundedRect(0, 0, 600_cv, 420_cv, 24_cv).fill({0.16f, 0.18f, 0.24f, 1});

		// Top row: the same zigzag with each cap (butt, square, round) and join (miter, bevel, round).
		const LineCap caps[] = {LineCap::Butt, LineCap::Square, LineCap::Round};
		const LineJoin joins[] = {LineJoin::Miter, LineJoin::Bevel, LineJoin::Round};
		const char* names[] = {"butt / miter", "square / bevel", "round / round"};

		for(int i = 0; i < 3; i++) {
			const slug_t x = slughorn::cv(40 + 190 * i);

			canvas.setLineCap(caps[i]).setLineJoin(joins[i]);
			zigzag(canvas, x, 300_cv);
			canvas.stroke(16_cv, ORANGE);
			canvas.text(names[i], 16_cv, x + 60_cv, 270_cv, INK, metrics, slughorn::canvas::TextAnchorY::CapCenter, slughorn::canvas::TextAlignX::Center);
		}

		// Middle row: a linear fill reflected past its ends, a radial one lit from a focus off its
		// center, a sweep, and a ring stroked with a sweep gradient.
		const std::vector<slughorn::GradientStop> stops = {{0.0f, {0.25f, 0.75f, 1.0f, 1}}, {0.5f, {0.95f, 0.35f, 0.75f, 1}}, {1.0f, {1.0f, 0.85f, 0.3f, 1}}};

		canvas.beginPath().roundedRect(40_cv, 140_cv, 120_cv, 90_cv, 12_cv)
			.fillGradient(canvas.createLinearGradient(40_cv, 140_cv, 80_cv, 170_cv, stops, slughorn::GradientInfo::Spread::Reflect));
		canvas.beginPath().circle(290_cv, 185_cv, 48_cv).fillGradient(canvas.createRadialGradient(274_cv, 201_cv, 4_cv, 290_cv, 185_cv, 48_cv, stops));
		canvas.beginPath().circle(470_cv, 185_cv, 36_cv).fillGradient(canvas.createSweepGradient(470_cv, 185_cv, 0.0, 2 * std::numbers::pi, stops));
		canvas.beginPath().circle(470_cv, 185_cv, 50_cv).strokeGradient(8_cv, canvas.createSweepGradient(470_cv, 185_cv, 0.0, 2 * std::numbers::pi, stops));

		// Bottom row: text whose glyphs sit (upright) along a wave, spaced by their advances.
		slughorn::canvas::Path wave;

		wave.moveTo(40_cv, 60_cv).quadTo(170_cv, 130_cv, 300_cv, 60_cv).quadTo(430_cv, -10_cv, 560_cv, 60_cv);

		const std::string phrase = "text along a path, sampled by arc length";
		const slug_t size = 22_cv;
		double along = 0;

		for(const char c : phrase) {
			const slughorn::canvas::PathSample at = wave.sample(along / wave.arcLength());
			const slughorn::Shape* glyph = atlas->getShape(slughorn::Key(uint32_t(c)));

			canvas.text(std::string(1, c), size, at.x, at.y, INK, metrics);
			along += (glyph ? glyph->advance : slughorn::canvas::MISSING_GLYPH_ADVANCE) * size;
		}

		const slughorn::CompositeShape card = canvas.finalize("card");

		const osg::ref_ptr<osg::Node> scene = example::compositeScene(*atlas, card);

		example::ViewOptions view;

		view.width = args->size;
		view.height = args->size * 7 / 10;
		example::present(scene.get(), view, *args);

		if(!args->cpuOut.empty()) example::writeCpuPNG(scene.get(), view, {{atlas.get(), &card}}, args->cpuOut);
		std::printf("%zu layers, %zu gradients\n", card.layers.size(), atlas->gradients().size());
	} catch(const std::exception& e) {
		std::fprintf(stderr, "osgslug-canvas: %s\n", e.what());

		return 1;
	}

	return 0;
}
