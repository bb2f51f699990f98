// Atlas file sizes and write/read times (in memory, so disk speed does not count) for DejaVu Sans:
// printable ASCII and the full charmap, both forms. Prints a table of what it measured (median
// and 10th..90th percentile of the repetitions). Run: ./build.sh bench serial
#include <cstdio>
#include <sstream>
#include <string>

#include <slughorn/freetype.hpp>
#include <slughorn/serial.hpp>

#include "measure/machine.hpp"
#include "measure/timings.hpp"

using namespace slughorn;

namespace {

constexpr int REPETITIONS = 7;

void measure(const char* name, const Atlas& atlas, bool binary) {
	std::string bytes;
	const bench::Timings write = bench::timeMs(REPETITIONS, [&] {
		std::ostringstream out;

		if(binary) serial::writeBinary(atlas, out);
		else serial::writeJSON(atlas, out);

		bytes = std::move(out).str();
	});
	const std::span<const uint8_t> view(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
	const bench::Timings read = bench::timeMs(REPETITIONS, [&] { serial::read(view, name); });
	const double mb = double(bytes.size()) / 1e6;

	std::printf("%-14s %-6s %10.3f %24s %24s %9.1f\n", name, binary ? ".slugb" : ".slug", mb, write.medianAndSpread().c_str(),
		read.medianAndSpread().c_str(), mb / (read.median() / 1e3));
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

	std::printf("slughorn serialization benchmark: %s; build %s; %d repetitions each, in memory\n", bench::describeMachine().c_str(),
		SLUGHORN_BUILD_TYPE, REPETITIONS);
	std::printf("ascii: %zu shapes, %u curves; full charmap: %zu shapes, %u curves\n\n", ascii.shapes().size(),
		ascii.getPackingStats().curves, full.shapes().size(), full.getPackingStats().curves);
	std::printf("%-14s %-6s %10s %24s %24s %9s\n", "atlas", "form", "MB", "write ms [p10 .. p90]", "read ms [p10 .. p90]", "MB/s read");

	for(const bool binary : {true, false}) {
		measure("ascii", ascii, binary);
		measure("full charmap", full, binary);
	}

	return 0;
}
