// Load + build of DejaVu Sans through the FreeType backend: time, glyphs, curves and atlas bytes.
// Prints only what it measures (other libraries' figures, measured elsewhere, are not comparable
// run for run); never a pass/fail test.
//
//   ./build.sh bench font_load
//
// Counters: glyphs and curves stored, atlas_bytes (curve + band + gradient texture bytes) and
// ms (mean wall time of one load + build).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstddef>
#include <string>

#include <slughorn/atlas.hpp>
#include <slughorn/freetype.hpp>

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

void printContext() {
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
