// slughorn 1.x gradients imported (FORMAT.md, "slughorn 1.x import"): the fixtures in
// data/slughorn1/ were made and rendered by the 1.x library (data/slughorn1/README.md); each
// composite read here renders through render::renderComposite as 1.x rendered it, and what has
// no equivalent is left out with a warning that names its field.

#include <gtest/gtest.h>

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <slughorn/composite_render.hpp>
#include <slughorn/exact_coverage.hpp>
#include <slughorn/serial.hpp>

#include "atlas_equality.hpp"
#ifdef SLUGHORN_CLI_PATH
#include "run_cli.hpp"
#endif

using namespace slughorn;

namespace {

const std::string FIXTURE_JSON = SLUGHORN_DATA_DIR "/slughorn1/gradients.slug";
const std::string FIXTURE_BINARY = SLUGHORN_DATA_DIR "/slughorn1/gradients.slugb";

// The 1.x renders: 96 px per em over the composites' [0, 1] x [0, 1] em.
constexpr uint32_t PIXELS = 96;
const GridFrame FRAME{0, 1, PIXELS, PIXELS, PIXELS};
// Pixels on each side of a compared pixel that no layer's edge may reach.
constexpr int EDGE_MARGIN = 2;
// The largest difference allowed per premultiplied 8-bit channel.
constexpr int TOLERANCE = 2;

// A premultiplied RGBA8 image, row 0 at the top.
struct Rgba8 {
	uint32_t width = 0, height = 0;
	std::vector<uint8_t> bytes;

	int at(uint32_t row, uint32_t col, int channel) const { return bytes[(std::size_t(row) * width + col) * 4 + std::size_t(channel)]; }
};

Rgba8 readPng(const std::string& path) {
	const std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
		cairo_image_surface_create_from_png(path.c_str()), cairo_surface_destroy);

	if(cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) throw std::runtime_error("cannot read " + path);

	Rgba8 image{static_cast<uint32_t>(cairo_image_surface_get_width(surface.get())),
		static_cast<uint32_t>(cairo_image_surface_get_height(surface.get())), {}};
	const unsigned char* data = cairo_image_surface_get_data(surface.get());
	const auto stride = static_cast<std::size_t>(cairo_image_surface_get_stride(surface.get()));

	for(uint32_t row = 0; row < image.height; row++) {
		for(uint32_t col = 0; col < image.width; col++) {
			uint32_t argb = 0;

			std::memcpy(&argb, data + row * stride + col * 4, 4);
			for(const int shift : {16, 8, 0, 24}) image.bytes.push_back(static_cast<uint8_t>(argb >> shift));
		}
	}

	return image;
}

Rgba8 toBytes(const render::ColorGrid& grid) {
	Rgba8 image{grid.width, grid.height, {}};

	for(const Color& c : grid.pixels)
		for(const slug_t v : {c.r, c.g, c.b, c.a}) image.bytes.push_back(static_cast<uint8_t>(std::lround(std::clamp(double(v), 0.0, 1.0) * 255)));

	return image;
}

// Pixels of FRAME that no visible layer's edge comes within EDGE_MARGIN pixels of, by exact
// coverage: where both renderers' anti-aliasing has nothing to do.
std::vector<bool> awayFromEdges(const Atlas& atlas, const CompositeShape& composite) {
	std::vector<bool> away(std::size_t(PIXELS) * PIXELS, true);

	for(const Layer& layer : composite.layers) {
		if(!layer.visible) continue;

		// The layer's shape in its em space (scale 1, as 1.x files store no scale).
		const GridFrame local{FRAME.left - layer.transform.x, FRAME.top - layer.transform.y, FRAME.pixelsPerEm, PIXELS, PIXELS};
		const std::vector<double> coverage = exact::coverage(atlas.getShape(layer.key)->curves, local);

		for(int row = 0; row < int(PIXELS); row++) {
			for(int col = 0; col < int(PIXELS); col++) {
				const auto edge = [&](int r, int c) {
					if(r < 0 || c < 0 || r >= int(PIXELS) || c >= int(PIXELS)) return false;
					const double v = coverage[std::size_t(r) * PIXELS + std::size_t(c)];
					return v > 1e-9 && v < 1 - 1e-9;
				};

				for(int dr = -EDGE_MARGIN; dr <= EDGE_MARGIN; dr++)
					for(int dc = -EDGE_MARGIN; dc <= EDGE_MARGIN; dc++)
						if(edge(row + dr, col + dc)) away[std::size_t(row) * PIXELS + std::size_t(col)] = false;
			}
		}
	}

	return away;
}

// Renders `key` of `atlas` and compares it with the 1.x render on the pixels away from edges;
// returns how many were compared.
std::size_t expectMatchesUpstreamRender(const Atlas& atlas, const std::string& key) {
	const CompositeShape* composite = atlas.getComposite(key);

	if(!composite) {
		ADD_FAILURE() << "no composite " << key;
		return 0;
	}

	const Rgba8 want = readPng(SLUGHORN_DATA_DIR "/slughorn1/gradients-" + key + ".png");
	const Rgba8 got = toBytes(render::renderComposite(atlas, *composite, FRAME));
	const std::vector<bool> away = awayFromEdges(atlas, *composite);
	std::size_t compared = 0;
	int worst = 0;

	EXPECT_EQ(want.width, PIXELS);
	EXPECT_EQ(want.height, PIXELS);

	for(uint32_t row = 0; row < PIXELS; row++) {
		for(uint32_t col = 0; col < PIXELS; col++) {
			if(!away[std::size_t(row) * PIXELS + col]) continue;

			compared++;

			for(int c = 0; c < 4; c++) {
				const int d = std::abs(got.at(row, col, c) - want.at(row, col, c));

				if(d > worst) worst = d;
				EXPECT_LE(d, TOLERANCE) << key << " pixel (row " << row << ", col " << col << ") channel " << c;
			}
		}
	}

	EXPECT_LE(worst, TOLERANCE) << key;

	return compared;
}

std::string fileBytes(const std::string& path) {
	std::ifstream file(path, std::ios::binary);

	return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

Atlas readJson(const nlohmann::json& document, const std::string& source, std::string& warnings) {
	const std::string text = document.dump();

	return serial::read(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()), source,
		[&warnings](int level, const std::string& message) {
			EXPECT_EQ(level, LOG_WARN);
			warnings += message + "\n";
		});
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

} // namespace

class UpstreamGradientFixture : public testing::TestWithParam<std::string> {};

TEST_P(UpstreamGradientFixture, EveryCompositeRendersAsTheUpstreamLibraryRenderedIt) {
	std::string warnings;
	const Atlas atlas = serial::read(GetParam(), [&warnings](int, const std::string& message) { warnings += message + "\n"; });

	EXPECT_EQ(warnings, "");
	ASSERT_EQ(atlas.gradients().size(), 7u);

	// Layers keep their gradients: the linear composite has two, under and over a flat layer.
	const CompositeShape* linear = atlas.getComposite("linear");

	ASSERT_NE(linear, nullptr);
	ASSERT_EQ(linear->size(), 4u);
	EXPECT_EQ((*linear)[0].gradientId, 0u);
	EXPECT_EQ((*linear)[1].gradientId, 1u);
	EXPECT_EQ((*linear)[2].gradientId, 0u);
	EXPECT_EQ((*linear)[3].gradientId, 2u);

	for(const char* key : {"linear", "radial", "sweep"}) {
		// Most of each picture is away from edges; the rest is where 1.x's anti-aliasing differs.
		EXPECT_GT(expectMatchesUpstreamRender(atlas, key), std::size_t(PIXELS) * PIXELS / 2) << key;
	}
}

INSTANTIATE_TEST_SUITE_P(Forms, UpstreamGradientFixture, testing::Values(FIXTURE_JSON, FIXTURE_BINARY));

TEST(UpstreamGradients, JsonAndBinaryGiveTheSameAtlas) {
	test::expectSameAtlas(serial::read(FIXTURE_JSON, {}), serial::read(FIXTURE_BINARY, {}));
}

TEST(UpstreamGradients, LinearAndRadialKeepTheirStops) {
	const Atlas atlas = serial::read(FIXTURE_JSON, {});
	const nlohmann::json document = nlohmann::json::parse(fileBytes(FIXTURE_JSON));

	// The opaque ones (gradient 2 fades in alpha, so it is re-sampled; 4 runs inwards, so reversed).
	for(const std::size_t i : {0u, 2u}) {
		const nlohmann::json& stops = document["gradients"][i]["stops"];

		ASSERT_EQ(atlas.gradients()[i].stops.size(), stops.size()) << "gradient " << i + 1;

		for(std::size_t s = 0; s < stops.size(); s++) {
			EXPECT_EQ(atlas.gradients()[i].stops[s].t, stops[s]["t"].get<slug_t>());
			EXPECT_EQ(atlas.gradients()[i].stops[s].color.g, stops[s]["color"][1].get<slug_t>());
		}
	}

	EXPECT_EQ(atlas.gradients()[2].innerRadius, cv(double(0.1f) / double(0.42f)));
}

// The parameters the fixtures' canvas cannot make (an elliptical radial with an inner radius, a
// clockwise sweep starting off an axis), against 1.x's formulas and its straight ramp.
TEST(UpstreamGradients, AffineRadialAndClockwiseSweepPaintWhatUpstreamPaints) {
	nlohmann::json document = nlohmann::json::parse(fileBytes(FIXTURE_JSON));
	nlohmann::json& affine = document["gradients"][2];
	nlohmann::json& sweep = document["gradients"][6];
	const double b00 = 2.5, b01 = 0.7, b10 = -0.4, b11 = 1.6, cx = 0.4, cy = 0.55, r0 = 0.3;
	const double start = 2.0, span = -4.0, sx = 0.5, sy = 0.45;

	affine["type"] = "affine_radial";
	affine["transform"] = {b00, b10, b01, b11, cx, cy};
	affine["inner_radius"] = r0;
	sweep["transform"] = {start, 0, span, 1, sx, sy};

	std::string warnings;
	const Atlas atlas = readJson(document, "edited.slug", warnings);

	EXPECT_EQ(warnings, "");

	// 1.x's color of gradient `index` (opaque stops: straight and premultiplied agree) at t1.
	const auto upstream = [&](std::size_t index, double t1, std::size_t channel) {
		const nlohmann::json& stops = document["gradients"][index]["stops"];
		t1 = std::clamp(t1, 0.0, 1.0);

		for(std::size_t s = 0; s + 1 < stops.size(); s++) {
			const double t0 = stops[s]["t"], t2 = stops[s + 1]["t"];

			if(t1 <= t2) {
				const double f = t1 <= t0 ? 0 : (t1 - t0) / (t2 - t0);
				const double c0 = stops[s]["color"][channel], c1 = stops[s + 1]["color"][channel];
				return c0 + (c1 - c0) * f;
			}
		}

		return stops.back()["color"][channel].get<double>();
	};
	const auto channelOf = [](const Color& color, std::size_t channel) { return double(channel == 0 ? color.r : channel == 1 ? color.g : color.b); };
	double worst = 0;

	for(int i = 0; i < 40; i++) {
		for(int j = 0; j < 40; j++) {
			const double x = (i + 0.37) / 40, y = (j + 0.61) / 40;
			const double qx = b00 * (x - cx) + b01 * (y - cy), qy = b10 * (x - cx) + b11 * (y - cy);
			const double affineT = std::hypot(qx, qy) - r0;
			const double sweepT = (std::atan2(y - sy, x - sx) - start) / span;
			const Color gotAffine = render::sampleGradient(atlas, 3, x, y);
			const Color gotSweep = render::sampleGradient(atlas, 7, x, y);

			for(std::size_t c = 0; c < 3; c++) {
				worst = std::max(worst, std::fabs(channelOf(gotAffine, c) - upstream(2, affineT, c)));
				worst = std::max(worst, std::fabs(channelOf(gotSweep, c) - upstream(6, sweepT, c)));
			}
		}
	}

	// Two 8-bit ramps sampled linearly: their roundings and the texels across a knot.
	EXPECT_LT(worst, 2.0 / 255) << worst * 255 << "/255";
}

TEST(UpstreamGradients, WhatHasNoEquivalentIsLeftOutWithAWarningAndTheRestLoads) {
	nlohmann::json document = nlohmann::json::parse(fileBytes(FIXTURE_JSON));
	const auto layerIndex = [&](const std::string& composite, const std::string& shape) {
		for(const nlohmann::json& c : document["composites"]) {
			if(c["key"]["value"] != composite) continue;

			for(std::size_t i = 0; i < c["layers"].size(); i++)
				if(c["layers"][i]["key"]["value"] == shape) return i;
		}

		throw std::logic_error("no layer " + shape);
	};
	const auto compositeIndex = [&](const std::string& composite) {
		for(std::size_t i = 0; i < document["composites"].size(); i++)
			if(document["composites"][i]["key"]["value"] == composite) return i;

		throw std::logic_error("no composite " + composite);
	};
	const std::size_t radial = compositeIndex("radial"), linear = compositeIndex("linear");

	// Gradient 4 (the radial composite's small disc) with a negative radius; the linear
	// composite's flat disc blended with 1.x's Xor.
	document["gradients"][3]["inner_radius"] = -0.5;
	document["composites"][linear]["layers"][layerIndex("linear", "lin_disc")]["blend_mode"] = 9;

	std::string warnings;
	const Atlas atlas = readJson(document, "edited.slug", warnings);
	const std::string dot = "composites[" + std::to_string(radial) + "].layers[" + std::to_string(layerIndex("radial", "rad_dot")) + "]";
	const std::string disc = "composites[" + std::to_string(linear) + "].layers[" + std::to_string(layerIndex("linear", "lin_disc")) + "]";

	EXPECT_TRUE(contains(warnings, "slughorn::serial: 'edited.slug': gradients[3].inner_radius: is -0.5"));
	EXPECT_TRUE(contains(warnings, "gradient 4 is not imported"));
	EXPECT_TRUE(contains(warnings, "'edited.slug': " + dot + ": left out: its gradient 4 is not imported")) << warnings;
	EXPECT_TRUE(contains(warnings, "'edited.slug': " + disc + ".blend_mode: is 9")) << warnings;
	EXPECT_EQ(std::count(warnings.begin(), warnings.end(), '\n'), 3) << warnings;

	// The rest: six gradients, the later ones renumbered, and the composites without the two layers.
	ASSERT_EQ(atlas.gradients().size(), 6u);
	ASSERT_NE(atlas.getComposite("radial"), nullptr);
	EXPECT_EQ(atlas.getComposite("radial")->size(), 2u);
	EXPECT_EQ(atlas.getComposite("linear")->size(), 3u);
	EXPECT_GT(expectMatchesUpstreamRender(atlas, "sweep"), 0u);

	// With no callback the warnings go nowhere and the atlas is the same.
	const std::string text = document.dump();
	test::expectSameAtlas(serial::read(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()), "quiet", {}), atlas);
}

TEST(UpstreamGradients, HiddenLayersStayHiddenAndMalformedGradientsAreErrors) {
	nlohmann::json document = nlohmann::json::parse(fileBytes(FIXTURE_JSON));
	std::string warnings;

	document["composites"][0]["layers"][1]["draw_mode"] = 2; // Geometry: a path source, never drawn
	EXPECT_FALSE((*readJson(document, "hidden.slug", warnings).getComposite(document["composites"][0]["key"]["value"].get<std::string>()))[1].visible);
	EXPECT_EQ(warnings, "");

	document["gradients"][1].erase("stops");

	try {
		readJson(document, "broken.slug", warnings);
		ADD_FAILURE() << "no ReadError";
	} catch(const serial::ReadError& error) {
		EXPECT_EQ(error.field(), "gradients[1].stops");
	}
}

#ifdef SLUGHORN_CLI_PATH
TEST(UpstreamGradients, ConvertWritesTheImportAndPrintsTheWarnings) {
	nlohmann::json document = nlohmann::json::parse(fileBytes(FIXTURE_JSON));
	const std::string edited = testing::TempDir() + "slughorn_upstream_edited.slug";
	const std::string converted = testing::TempDir() + "slughorn_upstream_converted.slugb";

	document["gradients"][3]["inner_radius"] = -0.5;
	std::ofstream(edited) << document.dump();

	const RunResult result = runCli("convert '" + edited + "' '" + converted + "'");

	EXPECT_EQ(result.exitCode, 0) << result.output;
	EXPECT_TRUE(contains(result.output, "gradients[3].inner_radius: is -0.5")) << result.output;

	const Atlas atlas = serial::read(converted, {});

	EXPECT_EQ(atlas.gradients().size(), 6u);
	EXPECT_GT(expectMatchesUpstreamRender(atlas, "sweep"), 0u);
	EXPECT_GT(expectMatchesUpstreamRender(atlas, "linear"), 0u);
}
#endif
