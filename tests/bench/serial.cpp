// Atlas file sizes and write/read times (in memory, so disk speed does not count) for DejaVu Sans:
// printable ASCII and the full charmap, both forms. Prints a table with ratios to the slughorn
// 1.x figures measured on this kind of machine (full charmap .slugb: 17.0 MB, read 73 ms, write
// 113 ms; DESIGN.md). Run: ./build.sh bench serial
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <slughorn/freetype.hpp>
#include <slughorn/serial.hpp>

using namespace slughorn;

namespace {

constexpr int REPETITIONS = 7;
constexpr double UPSTREAM_BYTES = 17.0e6;
constexpr double UPSTREAM_READ_MS = 73;
constexpr double UPSTREAM_WRITE_MS = 113;

// Median wall time of `run` in milliseconds.
double medianMs(const std::function<void()>& run) {
	std::vector<double> times;

	for(int i = 0; i < REPETITIONS; i++) {
		const auto start = std::chrono::steady_clock::now();

		run();
		times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
	}

	std::sort(times.begin(), times.end());

	return times[times.size() / 2];
}

void measure(const char* name, const Atlas& atlas, bool binary, bool compare) {
	std::string bytes;
	const double writeMs = medianMs([&] {
		std::ostringstream out;

		if(binary) serial::writeBinary(atlas, out);
		else serial::writeJSON(atlas, out);

		bytes = std::move(out).str();
	});
	const std::span<const uint8_t> view(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
	const double readMs = medianMs([&] { serial::read(view, name); });
	const double mb = double(bytes.size()) / 1e6;

	std::printf("%-14s %-6s %10.3f %10.2f %10.2f %9.1f", name, binary ? ".slugb" : ".slug", mb, writeMs, readMs,
		mb / (readMs / 1e3));

	if(compare)
		std::printf("   bytes x%.3f  write x%.3f  read x%.3f", double(bytes.size()) / UPSTREAM_BYTES, writeMs / UPSTREAM_WRITE_MS,
			readMs / UPSTREAM_READ_MS);

	std::printf("\n");
}

} // namespace

int main() {
	const std::string font = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";
	Atlas ascii;
	Atlas full;

	freetype::loadAsciiFont(font, ascii);
	freetype::loadAllFontGlyphs(font, full);
	ascii.build();
	full.build();

#ifdef NDEBUG
	const char* buildType = "optimized (NDEBUG)";
#else
	const char* buildType = "debug (assertions on)";
#endif

	std::printf("slughorn serialization benchmark: %u hardware threads, %s build, median of %d runs, in memory\n",
		std::thread::hardware_concurrency(), buildType, REPETITIONS);
	std::printf("ascii: %zu shapes, %u curves; full charmap: %zu shapes, %u curves\n", ascii.shapes().size(),
		ascii.getPackingStats().curves, full.shapes().size(), full.getPackingStats().curves);
	std::printf("ratios compare with slughorn 1.x full charmap .slugb (17.0 MB, write 113 ms, read 73 ms)\n\n");
	std::printf("%-14s %-6s %10s %10s %10s %9s\n", "atlas", "form", "MB", "write ms", "read ms", "MB/s read");

	for(const bool binary : {true, false}) {
		measure("ascii", ascii, binary, false);
		measure("full charmap", full, binary, true);
	}

	return 0;
}
