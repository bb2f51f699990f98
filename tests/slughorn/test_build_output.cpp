// Atlas::build() output pinned byte for byte: textures, every Shape field and the packing
// stats of DejaVu Sans builds hash to the values this file printed when built against the
// straightforward packer (commit 7a29cde, before the build-path optimizations), updated where
// the automatic band count's penalty went from 0.1 to 0.02 per band. A different hash means the
// packed atlas changed: intended format changes update these values deliberately, speed work on
// the build never does.

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "slughorn/atlas.hpp"
#include "slughorn/freetype.hpp"

namespace {

using namespace slughorn;

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

// FNV-1a over the raw bytes of everything build() produces.
class OutputHash {
public:
	void bytes(const void* data, std::size_t size) {
		const auto* b = static_cast<const uint8_t*>(data);

		for(std::size_t i = 0; i < size; i++) _hash = (_hash ^ b[i]) * 0x100000001b3ull;
	}

	template<typename T>
	void value(const T& v) { bytes(&v, sizeof v); }

	template<typename T>
	void vector(const std::vector<T>& v) {
		value(v.size());
		bytes(v.data(), v.size() * sizeof(T));
	}

	std::string hex() const {
		char text[17];

		std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(_hash));

		return text;
	}

private:
	uint64_t _hash = 0xcbf29ce484222325ull;
};

std::string hashOf(const Atlas& atlas) {
	OutputHash h;
	const Atlas::Textures& t = atlas.textures();

	for(const Atlas::TextureData* texture : {&t.curveTexture, &t.bandTexture, &t.gradientTexture}) {
		h.value(texture->width);
		h.value(texture->height);
		h.value(texture->format);
		h.vector(texture->bytes);
	}

	for(const Shape& s : atlas.shapes()) {
		const std::string key = s.key.str();

		h.bytes(key.data(), key.size());

		for(const slug_t v : {s.bearingX, s.bearingY, s.width, s.height, s.advance, s.originX, s.originY}) h.value(v);

		h.value(s.fillRule);
		h.vector(s.curves);

		for(const slug_t v : {s.frameX, s.frameY, s.frameSize}) h.value(v);
		for(const uint32_t v : {s.index, s.curveTexX, s.curveTexY, s.bandTexX, s.bandTexY, s.bandMaxX, s.bandMaxY}) h.value(v);
		for(const slug_t v : {s.bandScaleX, s.bandScaleY, s.bandOffsetX, s.bandOffsetY}) h.value(v);

		h.value(s.bandIndirectX);
		h.value(s.bandIndirectY);
		h.value(s.bandCells);
		h.value(s.windingOverlaps);
		h.vector(s.splitsX);
		h.vector(s.splitsY);
	}

	h.value(atlas.getPackingStats());

	return h.hex();
}

TEST(BuildOutput, AsciiWithAutomaticBands) {
	Atlas atlas;

	freetype::loadAsciiFont(FONT, atlas);
	atlas.build();
	EXPECT_EQ(hashOf(atlas), "074016a530122871");
}

// 141k curves: large enough to be packed in several chunks on a multi-core machine.
TEST(BuildOutput, FullCharmapWithAutomaticBands) {
	Atlas atlas;

	freetype::loadAllFontGlyphs(FONT, atlas);
	atlas.build();
	EXPECT_EQ(atlas.getPackingStats().curves, 141435u);
	EXPECT_EQ(hashOf(atlas), "1031b6cade18b65d");
}

// Indirect (non-uniform) axes from the adaptive strategy, and the uniform-box loader path.
TEST(BuildOutput, AsciiWithAdaptiveSplitsAndUniformBox) {
	Atlas atlas;
	freetype::LoadConfig config;

	config.uniform = true;
	config.strategy = [](const Curves& curves) { return Atlas::computeAdaptiveSplits(curves, 5, 7); };
	freetype::loadAsciiFont(FONT, atlas, config);
	atlas.build();
	EXPECT_EQ(hashOf(atlas), "9b23c8760556964e");
}

// Explicit band counts (0 = automatic) and centered local origins (autoMetrics).
TEST(BuildOutput, ExplicitBandCountsAndCenteredOrigins) {
	Atlas glyphs;

	freetype::loadAsciiFont(FONT, glyphs);

	Atlas atlas;
	uint32_t i = 0;

	for(const Shape& shape : glyphs.shapes()) {
		Atlas::ShapeInfo info;

		info.curves = shape.curves;
		info.numBandsX = i % 7;
		info.numBandsY = (i * 3) % 11;
		info.origin = Origin(Origin::Type::Centered);
		atlas.addShape(Key(1000 + i), std::move(info));
		i++;
	}

	atlas.build();
	EXPECT_EQ(hashOf(atlas), "e0b769d63bf8fb70");
}

// A closed polygon of lines (quadratics with the control point at the midpoint).
Curves polygon(const std::vector<std::pair<double, double>>& points) {
	Curves curves;

	for(std::size_t i = 0; i < points.size(); i++) {
		const auto [x1, y1] = points[i];
		const auto [x2, y2] = points[(i + 1) % points.size()];

		curves.push_back({cv(x1), cv(y1), cv((x1 + x2) * 0.5), cv((y1 + y2) * 0.5), cv(x2), cv(y2)});
	}

	return curves;
}

// Curve ends exactly one margin (1/1024) beside the boundaries of many band counts, where the
// automatic count must compare against the exact boundary values, and a shape too thin for
// estimates on one axis.
TEST(BuildOutput, CurveEndsOnBandBoundariesAndThinShapes) {
	Atlas atlas;
	uint32_t key = 0;

	for(const uint32_t n : {3u, 5u, 7u, 12u, 24u, 31u, 32u}) {
		std::vector<std::pair<double, double>> points{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};

		for(uint32_t k = n; k-- > 0;) {
			const double side = k % 2 ? 1.0 : -1.0;

			points.push_back({double(k) / double(n) + side / 1024.0, 0.3 + 0.4 * double(k % 3) / 2.0});
		}

		Atlas::ShapeInfo info;

		info.curves = polygon(points);
		atlas.addShape(Key(key++), std::move(info));
	}

	for(const double height : {1e-5, 1e-3}) {
		Atlas::ShapeInfo info;

		info.curves = polygon({{0.0, 0.0}, {0.5, height}, {1.0, 0.0}, {0.75, height * 0.5}, {0.25, height * 0.5}});
		atlas.addShape(Key(key++), std::move(info));
	}

	atlas.build();
	EXPECT_EQ(hashOf(atlas), "cef234d93d9af059");
}

} // namespace
