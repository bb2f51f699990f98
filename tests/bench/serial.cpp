// Atlas file sizes and write/read times for DejaVu Sans: printable ASCII and the full charmap,
// both forms, in memory (so disk speed does not count). Then the full charmap .slugb read from a
// file path and from a std::istream (an std::ifstream of the same file), each beside the time of
// reading that file's bytes into memory the same way (fileBytes, bytesInto), measured in the same
// run and interleaved repetition by repetition, so that load on the machine hits both alike.
// Prints what it measured (median and 10th..90th percentile of the repetitions).
// Run: ./build.sh bench serial
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <slughorn/freetype.hpp>
#include <slughorn/serial.hpp>

#include "measure/machine.hpp"
#include "measure/timings.hpp"

using namespace slughorn;

namespace {

constexpr int REPETITIONS = 7;
// The file and stream rows are the read target: more repetitions, as their ratio matters.
constexpr int FILE_REPETITIONS = 15;

std::string encode(const Atlas& atlas, bool binary) {
	std::ostringstream out;

	if(binary) serial::writeBinary(atlas, out);
	else serial::writeJSON(atlas, out);

	return std::move(out).str();
}

void measure(const char* name, const Atlas& atlas, bool binary) {
	std::string bytes;
	const bench::Timings write = bench::timeMs(REPETITIONS, [&] { bytes = encode(atlas, binary); });
	const std::span<const uint8_t> view(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
	const bench::Timings read = bench::timeMs(REPETITIONS, [&] { serial::read(view, name); });
	const double mb = double(bytes.size()) / 1e6;

	std::printf("%-14s %-6s %10.3f %24s %24s %9.1f\n", name, binary ? ".slugb" : ".slug", mb, write.medianAndSpread().c_str(),
		read.medianAndSpread().c_str(), mb / (read.median() / 1e3));
}

// The baselines: the file's bytes into one uninitialized buffer, its length from a seek to the
// end, read from a file path (an std::ifstream) or through an std::istream's buffer.
std::size_t bytesInto(std::streambuf& buffer) {
	const auto size = static_cast<std::size_t>(buffer.pubseekoff(0, std::ios::end, std::ios::in));

	buffer.pubseekpos(0, std::ios::in);

	const std::unique_ptr<char[]> bytes = std::make_unique_for_overwrite<char[]>(size);

	return static_cast<std::size_t>(buffer.sgetn(bytes.get(), static_cast<std::streamsize>(size)));
}

std::size_t fileBytes(const std::string& path) {
	std::ifstream file(path, std::ios::binary | std::ios::ate);
	const auto size = static_cast<std::size_t>(file.tellg());
	const std::unique_ptr<char[]> bytes = std::make_unique_for_overwrite<char[]>(size);

	file.seekg(0);
	file.read(bytes.get(), static_cast<std::streamsize>(size));

	return static_cast<std::size_t>(file.gcount());
}

// Wall time of `run` and of `baseline`, alternating.
template<typename Run, typename Baseline>
std::pair<bench::Timings, bench::Timings> interleaved(Run&& run, Baseline&& baseline) {
	bench::Timings runs;
	bench::Timings baselines;

	for(int i = 0; i < FILE_REPETITIONS; i++) {
		runs.add(bench::timeMs(1, run));
		baselines.add(bench::timeMs(1, baseline));
	}

	return {runs, baselines};
}

void printRead(const char* way, const std::pair<bench::Timings, bench::Timings>& times) {
	std::printf("%-10s %24s %24s %8.2f\n", way, times.first.medianAndSpread().c_str(), times.second.medianAndSpread().c_str(),
		times.first.median() / times.second.median());
}

void measureFileReads(const Atlas& atlas) {
	const std::string path = (std::filesystem::temp_directory_path() / ("slughorn_bench_serial_" + std::to_string(getpid()) + ".slugb")).string();

	serial::write(atlas, path);

	const auto file = interleaved([&] { serial::read(path); }, [&] { fileBytes(path); });
	const auto stream = interleaved(
		[&] {
			std::ifstream file(path, std::ios::binary);
			std::istream& in = file;

			serial::read(in, path);
		},
		[&] {
			std::ifstream file(path, std::ios::binary);
			std::istream& in = file;

			bytesInto(*in.rdbuf());
		});

	std::printf("\nfull charmap .slugb (%.3f MB) from a file, %d repetitions each, alternating with reading its bytes into memory the same way\n",
		double(std::filesystem::file_size(path)) / 1e6, FILE_REPETITIONS);
	std::printf("%-10s %24s %24s %8s\n", "read", "serial::read ms", "bytes into memory ms", "ratio");
	printRead("file", file);
	printRead("istream", stream);
	std::filesystem::remove(path);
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

	measureFileReads(full);

	return 0;
}
