// Load + build of DejaVu Sans through the FreeType backend: time, glyphs, curves and atlas bytes.
// Prints only what it measures (other libraries' figures, measured elsewhere, are not comparable
// run for run); never a pass/fail test.
//
//   ./build.sh bench font_load
//
// Counters: glyphs and curves stored, atlas_bytes (curve + band + gradient texture bytes) and
// ms (mean wall time of one load + build).
//
// appendOneGlyph/charmap: the full-charmap atlas built without every APPEND_STRIDE-th glyph, then
// those glyphs appended one load + build() at a time (what a Font does for a glyph a Text asks
// for). Counters, all measured in this run: append_us (median of the appends), full_ms (median
// load + build of the whole charmap in one go), full_over_append (their ratio), upload_bytes
// (median bytes a renderer uploads per append: the rows getLastBuildChanges() names times each
// texture's row bytes, plus a shape record per new shape), atlas_bytes (all texture bytes) and
// upload_percent (the one over the other).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <slughorn/atlas.hpp>
#include <slughorn/freetype.hpp>

#include "measure/machine.hpp"

namespace {

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

enum class GlyphSet { Ascii, Charmap };

std::size_t load(GlyphSet set, slughorn::Atlas& atlas) {
	return set == GlyphSet::Ascii ? slughorn::freetype::loadAsciiFont(FONT, atlas)
		: slughorn::freetype::loadAllFontGlyphs(FONT, atlas);
}

std::size_t atlasBytes(const slughorn::Atlas& atlas) {
	const slughorn::Atlas::Textures& t = atlas.textures();

	return t.curveTexture.bytes.size() + t.bandTexture.bytes.size() + t.gradientTexture.bytes.size();
}

// One load + build per iteration.
void loadAndBuild(benchmark::State& state, GlyphSet set) {
	std::size_t glyphs = 0;
	std::size_t curves = 0;
	std::size_t bytes = 0;
	double seconds = 0;

	for(auto _ : state) {
		const auto start = std::chrono::steady_clock::now();
		slughorn::Atlas atlas;

		glyphs = load(set, atlas);
		atlas.build();
		seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

		curves = atlas.getPackingStats().curves;
		bytes = atlasBytes(atlas);
		benchmark::DoNotOptimize(atlas.textures().curveTexture.bytes.data());
	}

	const double ms = seconds * 1e3 / static_cast<double>(state.iterations());

	state.counters["glyphs"] = static_cast<double>(glyphs);
	state.counters["curves"] = static_cast<double>(curves);
	state.counters["atlas_bytes"] = static_cast<double>(bytes);
	state.counters["ms"] = ms;
}

// The two halves apart, to see where the time goes.
void loadOnly(benchmark::State& state, GlyphSet set) {
	for(auto _ : state) {
		slughorn::Atlas atlas;

		benchmark::DoNotOptimize(load(set, atlas));
	}
}

void buildOnly(benchmark::State& state, GlyphSet set) {
	for(auto _ : state) {
		state.PauseTiming();
		slughorn::Atlas atlas;

		load(set, atlas);
		state.ResumeTiming();
		benchmark::DoNotOptimize(atlas.build().curveTexture.bytes.data());
	}
}

// Every APPEND_STRIDE-th charmap glyph is held out of the atlas and appended (about 200 of 5,918).
constexpr std::size_t APPEND_STRIDE = 30;
// Full load + builds timed for the in-run baseline.
constexpr int FULL_BUILDS = 5;
// osgSlug::Atlas::SHAPE_RECORD_BYTES: a shape's record in the shape buffer a renderer uploads.
constexpr std::size_t SHAPE_RECORD_BYTES = 48;

template<typename T>
T median(std::vector<T> values) {
	std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());

	return values[values.size() / 2];
}

double secondsSince(std::chrono::steady_clock::time_point start) {
	return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The rows the last build() changed times each texture's row bytes, plus the new shapes' records.
std::size_t uploadBytes(const slughorn::Atlas& atlas) {
	const slughorn::Atlas::BuildChanges& changes = atlas.getLastBuildChanges();
	const auto rowBytes = [](const slughorn::Atlas::TextureData& texture, slughorn::Atlas::Range rows) {
		return std::size_t(rows.end - rows.begin) * (texture.height ? texture.bytes.size() / texture.height : 0);
	};

	return rowBytes(atlas.getCurveTextureData(), changes.curveRows) + rowBytes(atlas.getBandTextureData(), changes.bandRows) +
		rowBytes(atlas.getGradientTextureData(), changes.gradientRows) + std::size_t(changes.shapes.end - changes.shapes.begin) * SHAPE_RECORD_BYTES;
}

// The bench's own FreeType face, so that each append loads one glyph without opening the font.
class BenchFace {
public:
	explicit BenchFace(const std::string& path) {
		if(FT_Init_FreeType(&_library) != 0 || FT_New_Face(_library, path.c_str(), 0, &_face) != 0) throw std::runtime_error("cannot open " + path);
	}

	~BenchFace() {
		if(_face) FT_Done_Face(_face);
		if(_library) FT_Done_FreeType(_library);
	}

	BenchFace(const BenchFace&) = delete;
	BenchFace& operator=(const BenchFace&) = delete;

	FT_Face get() const { return _face; }

private:
	FT_Library _library = nullptr;
	FT_Face _face = nullptr;
};

std::vector<uint32_t> charmap(FT_Face face) {
	std::vector<uint32_t> codepoints;
	FT_UInt index = 0;

	for(FT_ULong c = FT_Get_First_Char(face, &index); index != 0; c = FT_Get_Next_Char(face, c, &index)) codepoints.push_back(static_cast<uint32_t>(c));

	return codepoints;
}

// One iteration is the whole experiment; its time (manual) is the median append.
void appendOneGlyph(benchmark::State& state) {
	const BenchFace face(FONT);
	const std::vector<uint32_t> codepoints = charmap(face.get());
	std::vector<uint32_t> kept;
	std::vector<uint32_t> appended;

	for(std::size_t i = 0; i < codepoints.size(); i++) (i % APPEND_STRIDE == APPEND_STRIDE / 2 ? appended : kept).push_back(codepoints[i]);

	for(auto _ : state) {
		std::vector<double> fullSeconds;

		for(int run = 0; run < FULL_BUILDS; run++) {
			const auto start = std::chrono::steady_clock::now();
			slughorn::Atlas full;

			slughorn::freetype::loadAllGlyphs(face.get(), full);
			benchmark::DoNotOptimize(full.build().curveTexture.bytes.data());
			fullSeconds.push_back(secondsSince(start));
		}

		slughorn::Atlas atlas;

		slughorn::freetype::loadGlyphs(face.get(), kept, atlas);
		atlas.build();

		std::vector<double> appendSeconds;
		std::vector<double> buildSeconds;
		std::vector<std::size_t> uploads;

		for(const uint32_t c : appended) {
			const auto start = std::chrono::steady_clock::now();

			slughorn::freetype::loadGlyph(face.get(), c, atlas);

			const auto loaded = std::chrono::steady_clock::now();

			benchmark::DoNotOptimize(atlas.build().curveTexture.bytes.data());
			appendSeconds.push_back(secondsSince(start));
			buildSeconds.push_back(secondsSince(loaded));
			uploads.push_back(uploadBytes(atlas));
		}

		const double appendUs = median(appendSeconds) * 1e6;
		const double fullMs = median(fullSeconds) * 1e3;

		state.SetIterationTime(median(appendSeconds));
		state.counters["glyphs"] = static_cast<double>(atlas.shapes().size());
		state.counters["appends"] = static_cast<double>(appended.size());
		state.counters["append_us"] = appendUs;
		state.counters["append_build_us"] = median(buildSeconds) * 1e6;
		state.counters["full_ms"] = fullMs;
		state.counters["full_over_append"] = fullMs * 1e3 / appendUs;
		state.counters["upload_bytes"] = static_cast<double>(median(uploads));
		state.counters["atlas_bytes"] = static_cast<double>(atlasBytes(atlas));
		state.counters["upload_percent"] = 100.0 * static_cast<double>(median(uploads)) / static_cast<double>(atlasBytes(atlas));
	}
}

void printContext() {
	benchmark::AddCustomContext("machine", slughorn::bench::describeMachine());
	benchmark::AddCustomContext("build_type", SLUGHORN_BUILD_TYPE);
	benchmark::AddCustomContext("font", FONT);
}

const int CONTEXT = (printContext(), 0);

} // namespace

BENCHMARK_CAPTURE(loadAndBuild, ascii, GlyphSet::Ascii)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(loadAndBuild, charmap, GlyphSet::Charmap)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(loadOnly, ascii, GlyphSet::Ascii)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(loadOnly, charmap, GlyphSet::Charmap)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(buildOnly, ascii, GlyphSet::Ascii)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(buildOnly, charmap, GlyphSet::Charmap)->Unit(benchmark::kMillisecond);
BENCHMARK(appendOneGlyph)->Name("appendOneGlyph/charmap")->Iterations(1)->UseManualTime()->Unit(benchmark::kMicrosecond);
