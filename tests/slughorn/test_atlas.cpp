#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <set>

#include <slughorn/slughorn.hpp>

#include "test_shapes.hpp"

using namespace slughorn;
using namespace slughorn::literals;

namespace {

// Reads the band and curve textures as FORMAT.md documents them, independently of the
// renderer, so the layout itself is what the invariant tests check.
struct BlockView {
	const Atlas& atlas;
	const Shape& shape;

	uint16_t band(std::size_t texel, uint32_t channel) const {
		const auto& t = atlas.getBandTextureData();
		const std::size_t base = std::size_t(shape.bandTexY) * t.width + shape.bandTexX;
		uint16_t v = 0;

		std::memcpy(&v, t.bytes.data() + ((base + texel) * 4 + channel) * 2, 2);
		return v;
	}

	float curveChannel(std::size_t texel, uint32_t channel) const {
		const auto& t = atlas.getCurveTextureData();
		const std::size_t base = std::size_t(shape.curveTexY) * t.width + shape.curveTexX;
		float v = 0;

		std::memcpy(&v, t.bytes.data() + ((base + texel) * 4 + channel) * 4, 4);
		return v;
	}

	uint32_t tables() const { return (shape.bandIndirectY ? 8u : 0u) + (shape.bandIndirectX ? 8u : 0u); }

	uint32_t bands(bool xAxis) const {
		const bool indirect = xAxis ? shape.bandIndirectX : shape.bandIndirectY;

		if(!indirect) return (xAxis ? shape.bandMaxX : shape.bandMaxY) + 1;

		const uint32_t table = xAxis && shape.bandIndirectY ? 8 : 0;

		return uint32_t(band(table + 7, 3)) + 1;
	}

	// The curve list (as local-unit curves) of header h.
	std::vector<Curve> list(uint32_t h) const {
		const uint16_t count = band(tables() + h / 2, (h % 2) * 2);
		const uint16_t offset = band(tables() + h / 2, (h % 2) * 2 + 1);
		std::vector<Curve> curves;

		for(uint32_t i = 0; i < count; i++) {
			const uint16_t ref = band(offset + i / 4u, i % 4);

			curves.push_back({curveChannel(ref, 0), curveChannel(ref, 1), curveChannel(ref, 2), curveChannel(ref, 3),
				curveChannel(ref + 1u, 0), curveChannel(ref + 1u, 1)});
		}

		return curves;
	}
};

Curve toLocal(const Shape& shape, const Curve& c) {
	Curve l;

	shape.toLocal(c.x1, c.y1, l.x1, l.y1);
	shape.toLocal(c.x2, c.y2, l.x2, l.y2);
	shape.toLocal(c.x3, c.y3, l.x3, l.y3);
	return l;
}

std::string captureLog(Atlas& atlas, std::string& sink) {
	atlas.setLogCallback([&sink](int, const std::string& msg) { sink += msg + "\n"; });
	return sink;
}

} // namespace

TEST(Atlas, WidthMustBeAPowerOfTwo) {
	EXPECT_NO_THROW(Atlas(512));
	EXPECT_NO_THROW(Atlas());

	try {
		Atlas bad(500);
		FAIL();
	} catch(const std::invalid_argument& e) {
		EXPECT_NE(std::string(e.what()).find("width 500 must be a power of two"), std::string::npos) << e.what();
	}

	EXPECT_THROW(Atlas(8), std::invalid_argument);
	EXPECT_THROW(Atlas(32768), std::invalid_argument);
}

TEST(Atlas, DuplicateKeysAreSkippedAndReported) {
	Atlas atlas(64);
	std::string log;
	Atlas::ShapeInfo a;
	Atlas::ShapeInfo b;

	captureLog(atlas, log);
	a.curves = test::rectangle(0, 0, 1, 1);
	b.curves = test::rectangle(0, 0, 3, 3);

	EXPECT_TRUE(atlas.addShape("s", a));
	EXPECT_FALSE(atlas.addShape("s", b));
	EXPECT_EQ(atlas.getShape("s")->width, 1_cv); // never overwritten
	EXPECT_NE(log.find("shape 's' is already present"), std::string::npos) << log;

	EXPECT_TRUE(atlas.addComposite("c", {}));
	EXPECT_FALSE(atlas.addComposite("c", {}));
	EXPECT_NE(log.find("composite 'c' is already present"), std::string::npos) << log;
}

namespace {

// A batch large enough to be checked on several threads (16 rectangles a shape), with what
// addShape logs or rejects mixed in: a key already in the atlas, a key repeated in the batch,
// splits that merge, and (when `failing`) a non-finite curve followed by more shapes.
std::vector<std::pair<Key, Atlas::ShapeInfo>> mixedBatch(bool failing) {
	std::vector<std::pair<Key, Atlas::ShapeInfo>> entries;

	for(uint32_t s = 0; s < 1200; s++) {
		Atlas::ShapeInfo info;

		for(uint32_t r = 0; r < 16; r++) {
			const double x = s * 0.25 + r * 0.125;
			const Curves box = test::rectangle(x, r * 0.5, x + 0.1, r * 0.5 + 0.3);

			info.curves.insert(info.curves.end(), box.begin(), box.end());
		}

		if(s % 7 == 0) info.splitsX = {0.5_cv, 0.501_cv};
		if(s == 900 && failing) info.curves[5].x2 = std::numeric_limits<slug_t>::infinity();

		entries.emplace_back(Key(s == 600 ? 17 : s), std::move(info));
	}

	entries.emplace_back(Key("present"), entries[3].second);

	return entries;
}

// Everything an atlas holds and said, for comparing two.
struct AtlasRecord {
	std::vector<Shape> shapes;
	std::string log;
	std::string failure;
	std::vector<std::optional<Transform>> results;
};

} // namespace

// addShapes() adds, skips, logs and throws exactly as addShape() one entry at a time.
TEST(Atlas, AddShapesIsAddShapeInOrder) {
	for(const bool failing : {false, true}) {
		AtlasRecord one;
		AtlasRecord batch;
		Atlas serial(64);
		Atlas parallel(64);

		captureLog(serial, one.log);
		captureLog(parallel, batch.log);

		Atlas::ShapeInfo present;

		present.curves = test::rectangle(0, 0, 1, 1);

		for(Atlas* atlas : {&serial, &parallel}) atlas->addShape("present", present);

		try {
			for(auto& [key, info] : mixedBatch(failing)) one.results.push_back(serial.addShape(key, std::move(info)));
		} catch(const std::invalid_argument& e) {
			one.failure = e.what();
		}

		try {
			batch.results = parallel.addShapes(mixedBatch(failing));
		} catch(const std::invalid_argument& e) {
			batch.failure = e.what();
		}

		EXPECT_EQ(batch.failure, one.failure);
		EXPECT_EQ(failing, !one.failure.empty());
		EXPECT_NE(one.log.find("shape 'U+0011' is already present"), std::string::npos);
		EXPECT_NE(one.log.find("splits that snap"), std::string::npos);
		EXPECT_EQ(batch.log, one.log);
		EXPECT_TRUE(parallel.shapes() == serial.shapes());
		EXPECT_EQ(serial.shapes().size(), failing ? 900u : 1200u);

		if(!failing) {
			EXPECT_TRUE(batch.results == one.results);
		}
	}
}

TEST(Atlas, NonFiniteCurvesNameTheShape) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;

	info.curves = test::rectangle(0, 0, 1, 1);
	info.curves[2].y2 = std::numeric_limits<slug_t>::infinity();

	try {
		atlas.addShape(0x41, info);
		FAIL();
	} catch(const std::invalid_argument& e) {
		EXPECT_NE(std::string(e.what()).find("shape 'U+0041' curve 2 has a non-finite coordinate"), std::string::npos) << e.what();
	}

	info.curves[2].y2 = std::nanf("");
	EXPECT_THROW(atlas.addShape("nan", info), std::invalid_argument);
	EXPECT_EQ(atlas.getShape("nan"), nullptr);
}

TEST(Atlas, BadSplitsAndBandCountsAreRejected) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;

	info.curves = test::rectangle(0, 0, 1, 1);
	info.splitsY = {0.5_cv, 1.5_cv};

	try {
		atlas.addShape("s", info);
		FAIL();
	} catch(const std::invalid_argument& e) {
		EXPECT_NE(std::string(e.what()).find("shape 's' has splitY 1.5, outside (0, 1)"), std::string::npos) << e.what();
	}

	info.splitsY = {};
	info.numBandsX = Atlas::MAX_BANDS + 1;
	EXPECT_THROW(atlas.addShape("s", info), std::invalid_argument);
}

TEST(Atlas, AddsAfterBuildWaitForTheNextBuild) {
	Atlas atlas(64);

	EXPECT_FALSE(atlas.is_built());
	EXPECT_TRUE(atlas.hasPendingChanges());
	atlas.build();
	EXPECT_TRUE(atlas.is_built());
	EXPECT_FALSE(atlas.hasPendingChanges());

	Atlas::ShapeInfo square;

	square.curves = test::rectangle(0, 0, 1, 1);
	ASSERT_TRUE(atlas.addShape("late", square));
	EXPECT_TRUE(atlas.addComposite("c", {}));
	GradientInfo white;

	white.stops = {{0_cv, {1, 1, 1, 1}}};
	white.transform = buildLinearGradientMatrix(0, 0, 1, 0);
	EXPECT_EQ(atlas.addGradient(white), 1u);
	EXPECT_TRUE(atlas.hasPendingChanges());
	EXPECT_EQ(atlas.builtShapeCount(), 0u);
	atlas.build();
	EXPECT_EQ(atlas.builtShapeCount(), 1u);
	EXPECT_EQ(atlas.getPackingStats().shapes, 1u);
	EXPECT_EQ(atlas.getGradientTextureData().height, 1u);
}

TEST(Atlas, LocalOriginConventions) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;

	info.curves = test::rectangle(2, 3, 6, 5);

	const auto corner = atlas.addShape("corner", info);

	ASSERT_TRUE(corner);
	EXPECT_EQ(*corner, (Transform{2, 3, 0}));

	const Shape* c = atlas.getShape("corner");

	EXPECT_EQ(c->bearingX, 0);
	EXPECT_EQ(c->bearingY, 2);
	EXPECT_EQ(c->width, 4);
	EXPECT_EQ(c->height, 2);
	EXPECT_EQ(c->curves[0].x1, 0);

	info.origin = Origin(Origin::Type::Centered);

	EXPECT_EQ(*atlas.addShape("centered", info), (Transform{4, 4, 0}));
	EXPECT_EQ(atlas.getShape("centered")->bearingX, -2);
	EXPECT_EQ(atlas.getShape("centered")->bearingY, 1);

	info.origin = Origin(1_cv, 1_cv);

	EXPECT_EQ(*atlas.addShape("pivot", info), (Transform{1, 1, 0}));
	EXPECT_EQ(atlas.getShape("pivot")->bearingX, 1);
	EXPECT_EQ(atlas.getShape("pivot")->bearingY, 4);

	// autoMetrics = false: curves untouched, zero transform, the given metrics.
	info.autoMetrics = false;
	info.bearingX = 0.5_cv;
	info.bearingY = 7;
	info.width = 9;
	info.height = 8;
	info.advance = 10;

	EXPECT_EQ(*atlas.addShape("asis", info), Transform{});

	const Shape* asis = atlas.getShape("asis");

	EXPECT_EQ(asis->curves, info.curves);
	EXPECT_EQ(asis->bearingX, 0.5_cv);
	EXPECT_EQ(asis->width, 9);
	EXPECT_EQ(asis->advance, 10);

	// ... and without metrics, the curve extent, unshifted.
	info.width = info.height = 0;
	atlas.addShape("extent", info);
	EXPECT_EQ(atlas.getShape("extent")->bearingX, 2);
	EXPECT_EQ(atlas.getShape("extent")->bearingY, 5);
}

TEST(Atlas, ContoursSplitWhereCurvesDoNotConnect) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;

	info.curves = test::joined(test::rectangle(0, 0, 3, 3), test::circle(1.5, 1.5, 1, 8, true));
	atlas.addShape("ring", info);

	const auto contours = atlas.getShapeContours("ring");

	ASSERT_EQ(contours.size(), 2u);
	EXPECT_EQ(contours[0].size(), 4u);
	EXPECT_EQ(contours[1].size(), 8u);
	EXPECT_TRUE(atlas.getShapeContours("nothing").empty());
}

TEST(Atlas, EmptyShapesAreAllowedAndDrawNothing) {
	Atlas atlas(64);
	Atlas::ShapeInfo space;

	space.advance = 0.3_cv;
	ASSERT_TRUE(atlas.addShape(' ', space));
	atlas.build();

	const Shape* s = atlas.getShape(' ');

	ASSERT_NE(s, nullptr);
	EXPECT_TRUE(s->empty());
	EXPECT_EQ(s->advance, 0.3_cv);
	EXPECT_EQ(atlas.getPackingStats().emptyShapes, 1u);

	BlockView view{atlas, *s};

	EXPECT_EQ(view.bands(false), 1u);
	EXPECT_EQ(view.list(0).size(), 0u);
	EXPECT_EQ(view.list(1).size(), 0u);
}

TEST(Atlas, StoredCurvesAreExactFloats) {
	// g++ can drop double->float->double rounding (DESIGN.md); every stored value must be the
	// float nearest to its double computation.
	Atlas atlas(64);
	Atlas::ShapeInfo info;

	info.curves = test::circle(1e4, -3e3, 0.37, 12);
	atlas.addShape("far", info);
	atlas.build();

	const Shape& s = *atlas.getShape("far");
	BlockView view{atlas, s};

	for(uint32_t h = 0; h < view.bands(false); h++) {
		for(const Curve& c : view.list(h)) {
			for(slug_t v : {c.x1, c.y1, c.x2, c.y2, c.x3, c.y3}) {
				volatile float stored = v;
				volatile double widened = double(stored);

				EXPECT_EQ(static_cast<float>(widened), v);
				EXPECT_GE(v, -1e-6f);
				EXPECT_LE(v, 1 + 1e-6f);
			}
		}
	}

	for(std::size_t i = 0; i < s.curves.size(); i++) {
		// The shift is one rounding of the double difference.
		const double expected = double(info.curves[i].x2) - double(s.originX);

		EXPECT_EQ(s.curves[i].x2, static_cast<float>(expected));
	}
}

// Build/pack invariants on many random shapes: every curve reachable, lists sorted, each band
// holds exactly the curves its rule says, indirection consistent, axis-parallel lines dropped.
TEST(Atlas, PackInvariantsOnRandomShapes) {
	std::mt19937 rng(1234);
	Atlas atlas(256);
	std::vector<Key> keys;

	for(int i = 0; i < 150; i++) {
		Atlas::ShapeInfo info;
		const int contours = 1 + i % 3;

		for(int c = 0; c < contours; c++) {
			info.curves = test::joined(info.curves, test::randomContour(rng, 0.4 * c, 0.2 * c, 1.0 + c, 3 + (i * 7 + c) % 20));
		}

		// A mix of automatic, uniform and explicit (indirect) band placement.
		if(i % 5 == 1) info.numBandsX = info.numBandsY = 1 + uint32_t(i % 13);
		if(i % 5 == 2) info.splitsX = {Atlas::SPLIT_03, Atlas::SPLIT_04, Atlas::SPLIT_20};
		if(i % 5 == 3) info.splitsY = {0.5_cv};

		keys.push_back(i);
		atlas.addShape(i, info);
	}

	// Axis-parallel lines.
	Atlas::ShapeInfo box;

	box.curves = test::rectangle(0, 0, 2, 1);
	keys.push_back("box");
	atlas.addShape("box", box);
	atlas.build();

	for(const Key& key : keys) {
		const Shape& s = *atlas.getShape(key);
		BlockView view{atlas, s};
		const uint32_t bandsY = view.bands(false);
		const uint32_t bandsX = view.bands(true);
		std::set<std::tuple<float, float, float, float, float, float>> reached;

		for(uint32_t h = 0; h < bandsY + bandsX; h++) {
			const bool horizontal = h < bandsY;
			const auto list = view.list(h);

			for(std::size_t i = 0; i < list.size(); i++) {
				const Curve& c = list[i];

				reached.insert({c.x1, c.y1, c.x2, c.y2, c.x3, c.y3});

				if(horizontal) EXPECT_FALSE(c.y1 == c.y2 && c.y2 == c.y3) << key;
				else EXPECT_FALSE(c.x1 == c.x2 && c.x2 == c.x3) << key;

				if(i > 0) {
					const Curve& p = list[i - 1];

					if(horizontal) EXPECT_GE(std::max({p.x1, p.x2, p.x3}), std::max({c.x1, c.x2, c.x3})) << key;
					else EXPECT_GE(std::max({p.y1, p.y2, p.y3}), std::max({c.y1, c.y2, c.y3})) << key;
				}
			}
		}

		// Every stored curve that is not a point is in some list, on the axis where it can
		// cross a ray.
		for(const Curve& em : s.curves) {
			const Curve c = toLocal(s, em);
			const bool point = c.x1 == c.x3 && c.x1 == c.x2 && c.y1 == c.y2 && c.y2 == c.y3;

			if(!point) {
				EXPECT_TRUE(reached.count({c.x1, c.y1, c.x2, c.y2, c.x3, c.y3})) << key;
			}
		}

		// Indirection tables: monotone runs starting at band 0, slots follow the splits.
		if(s.bandIndirectX) {
			EXPECT_EQ(s.bandMaxX, 31u);
			EXPECT_EQ(s.splitsX.size() + 1, bandsX);
			EXPECT_EQ(view.band(8 * s.bandIndirectY + 0, 0), 0);

			for(uint32_t slot = 0; slot < 32; slot++) {
				uint32_t expected = 0;

				for(slug_t split : s.splitsX) expected += slot >= uint32_t(std::lround(split * 32)) ? 1 : 0;

				EXPECT_EQ(view.band(8 * s.bandIndirectY + slot / 4, slot % 4), expected) << key << " slot " << slot;
			}
		}
	}

	const auto& stats = atlas.getPackingStats();

	EXPECT_EQ(stats.shapes, keys.size());
	EXPECT_GT(stats.axisParallelDropped, 0u);
	EXPECT_GT(stats.indirectionTables, 0u);
	EXPECT_LE(stats.curveTexels, stats.curves + stats.contourRuns);
	EXPECT_EQ(atlas.getCurveTextureData().bytes.size(), std::size_t(256) * stats.curveTextureHeight * 16);
	EXPECT_EQ(atlas.getBandTextureData().bytes.size(), std::size_t(256) * stats.bandTextureHeight * 8);
}

TEST(Atlas, SplitsSnapToSlotsAndUniformSplitsNeedNoTable) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;
	std::string log;

	captureLog(atlas, log);
	info.curves = test::circle(0, 0, 1, 16);
	info.splitsX = {Atlas::SPLIT_08, Atlas::SPLIT_16, Atlas::SPLIT_24};  // uniform quarters
	info.splitsY = {0.26_cv, 0.5_cv, 0.51_cv};                         // 0.26 -> 8/32, 0.51 -> 16/32 again
	atlas.addShape("c", info);
	atlas.build();

	const Shape& s = *atlas.getShape("c");

	EXPECT_FALSE(s.bandIndirectX);
	EXPECT_EQ(s.bandMaxX, 3u);
	EXPECT_TRUE(s.bandIndirectY);
	EXPECT_EQ(s.splitsY, (std::vector<slug_t>{Atlas::SPLIT_08, Atlas::SPLIT_16}));
	EXPECT_NE(log.find("merged"), std::string::npos) << log;
}

TEST(Atlas, SplitStrategies) {
	const Curves curves = test::rectangle(0, 0, 1, 1);
	const auto [ux, uy] = Atlas::computeUniformSplits(curves, 16, 4);

	ASSERT_EQ(ux.size(), 15u);
	EXPECT_EQ(ux[0], 0.0625_cv);
	EXPECT_EQ(uy, (std::vector<slug_t>{0.25_cv, 0.5_cv, 0.75_cv}));

	// Valleys: a shape with curves only near both ends gets its splits in the empty middle.
	Curves bars = test::joined(test::rectangle(0, 0, 0.1, 1), test::rectangle(0.9, 0, 1, 1));
	const auto [ax, ay] = Atlas::computeAdaptiveSplits(bars, 3, 1);

	ASSERT_EQ(ax.size(), 2u);
	EXPECT_TRUE(ay.empty());

	for(slug_t s : ax) {
		EXPECT_GT(s, 0.1_cv);
		EXPECT_LT(s, 0.9_cv);
	}
}

TEST(Atlas, LayoutLimitsGiveClearErrors) {
	// A shape whose curves need more than 65536 texels cannot be addressed by 16-bit refs.
	Atlas atlas(1024);
	Atlas::ShapeInfo info;

	for(int i = 0; i < 40000; i++) {
		const double x = i * 1e-3;

		// Disconnected segments: two texels each.
		info.curves.push_back(test::line(x, 0, x + 5e-4, 1));
	}

	atlas.addShape("huge", info);

	try {
		atlas.build();
		FAIL();
	} catch(const std::length_error& e) {
		EXPECT_NE(std::string(e.what()).find("shape 'huge' needs 80000 curve texels; a shape may use at most 65536"), std::string::npos) << e.what();
	}

	EXPECT_FALSE(atlas.is_built());

	// Too many rows for a narrow atlas.
	Atlas narrow(16);

	Atlas::ShapeInfo ring;

	ring.curves = test::circle(0, 0, 1, 8000);

	// 40 x 8001 texels need 20006 rows of 16.
	for(int i = 0; i < 40; i++) narrow.addShape(i, ring);

	try {
		narrow.build();
		FAIL();
	} catch(const std::length_error& e) {
		EXPECT_NE(std::string(e.what()).find("use a wider atlas"), std::string::npos) << e.what();
	}
}

TEST(Atlas, GradientTexture) {
	Atlas plain(64);

	plain.build();
	EXPECT_EQ(plain.getGradientTextureData().height, 0u);
	EXPECT_EQ(plain.getGradientTextureData().width, 256u);
	EXPECT_TRUE(plain.getGradientTextureData().bytes.empty());

	Atlas atlas(64);
	GradientInfo g;

	g.stops = {{1_cv, {0, 0, 1, 1}}, {0_cv, {1, 0, 0, 1}}, {0.5_cv, {0, 1, 0, 0.5_cv}}}; // unsorted on purpose
	g.transform = buildLinearGradientMatrix(0, 0, 1, 0);

	EXPECT_EQ(atlas.addGradient(g), 1u);

	GradientInfo pad;

	pad.stops = {{0.25_cv, {1, 1, 1, 1}}, {0.75_cv, {0, 0, 0, 1}}};
	EXPECT_EQ(atlas.addGradient(pad), 2u);

	try {
		atlas.addGradient({});
		FAIL();
	} catch(const std::invalid_argument& e) {
		EXPECT_NE(std::string(e.what()).find("gradient 3 is unusable: it has no stops"), std::string::npos) << e.what();
	}

	atlas.build();

	const auto& tex = atlas.getGradientTextureData();

	ASSERT_EQ(tex.height, 2u);
	ASSERT_EQ(tex.bytes.size(), 256u * 2 * 4);

	const auto texel = [&](uint32_t row, uint32_t i, uint32_t c) { return tex.bytes[(row * 256 + i) * 4 + c]; };

	EXPECT_EQ(texel(0, 0, 0), 255);   // red at t = 0
	EXPECT_EQ(texel(0, 255, 2), 255); // blue at t = 1
	// Premultiplied: green at half alpha is stored as (0, 128, 0, 128) around t = 0.5.
	EXPECT_NEAR(texel(0, 128, 1), 128, 2);
	EXPECT_NEAR(texel(0, 128, 3), 128, 2);
	// Pad spread: white before 0.25, black after 0.75.
	EXPECT_EQ(texel(1, 10, 0), 255);
	EXPECT_EQ(texel(1, 250, 0), 0);
	EXPECT_EQ(texel(1, 250, 3), 255);
}

TEST(Atlas, RestoreFromBuiltParts) {
	Atlas atlas(64);
	Atlas::ShapeInfo info;
	GradientInfo g;

	info.curves = test::circle(0, 0, 1, 8);
	atlas.addShape("c", info);
	atlas.addShape("e", {});
	atlas.addComposite("both", {{Layer{.key = "c"}, Layer{.key = "e"}}, 0.5_cv});
	g.stops = {{0, {1, 0, 0, 1}}};
	atlas.addGradient(g);
	atlas.build();

	const auto parts = [&] {
		Atlas::BuiltParts p;

		p.width = atlas.width();
		p.shapes = atlas.shapes();
		p.composites = {{"both", *atlas.getComposite("both")}};
		p.gradients = atlas.gradients();
		p.textures = atlas.textures();
		p.stats = atlas.getPackingStats();
		return p;
	};

	const Atlas restored = Atlas::restore(parts());

	EXPECT_TRUE(restored.is_built());
	EXPECT_EQ(restored.getCurveTextureData(), atlas.getCurveTextureData());
	EXPECT_EQ(restored.getBandTextureData(), atlas.getBandTextureData());
	EXPECT_EQ(restored.getGradientTextureData(), atlas.getGradientTextureData());
	EXPECT_EQ(*restored.getShape("c"), *atlas.getShape("c"));
	EXPECT_EQ(*restored.getComposite("both"), *atlas.getComposite("both"));
	EXPECT_EQ(restored.getPackingStats(), atlas.getPackingStats());

	const auto expectError = [](Atlas::BuiltParts p, const std::string& what) {
		try {
			(void)Atlas::restore(std::move(p));
			ADD_FAILURE() << "no error for " << what;
		} catch(const std::invalid_argument& e) {
			EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
		}
	};

	auto duplicate = parts();

	duplicate.shapes[1].key = "c";
	expectError(duplicate, "shape 'c' appears twice");

	auto narrow = parts();

	narrow.width = 32;
	expectError(narrow, "the curve texture is 64 wide, not 32");

	auto outside = parts();

	outside.shapes[0].bandTexY = 1000;
	expectError(outside, "Atlas::restore: shape 'c': band_tex_y: is 1000: the band block is outside the band texture");

	auto gradients = parts();

	gradients.gradients.clear();
	expectError(gradients, "the gradient texture has 1 rows for 0 gradients");
}
