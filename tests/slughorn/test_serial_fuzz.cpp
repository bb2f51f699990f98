// Thousands of deterministically mutated atlas files (bit flips, truncations, lying lengths,
// counts and offsets, edited JSON numbers): every read must succeed or throw an error that names
// the file, within bounded memory. tests/fuzz has the libFuzzer harness over the same seeds.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <new>
#include <random>
#include <sstream>
#include <string>
#include <utility>

#include <slughorn/serial.hpp>

#include "feature_atlas.hpp"

namespace {

// Largest single allocation while `trackAllocations` is set (operator new is replaced below).
std::atomic<bool> trackAllocations{false};
std::atomic<std::size_t> largestAllocation{0};

const std::string CORPUS = SLUGHORN_DATA_DIR "/../tests/fuzz/corpus/";

std::string fileBytes(const std::string& path) {
	std::ifstream file(path, std::ios::binary);

	EXPECT_TRUE(file) << path;

	return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

// One mutation of `bytes`, chosen by `rng`.
std::string mutate(std::string bytes, std::mt19937& rng) {
	const auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
	static const char* const NUMBERS[] = {"0", "-1", "1", "31", "255", "256", "65535", "65536", "4294967295", "4294967296",
		"1e39", "-1e39", "0.5", "1e-45", "null", "\"x\"", "[]", "{}"};

	switch(pick(6)) {
	case 0: // flip a few bits
		for(std::size_t n = 1 + pick(4); n > 0; n--) bytes[pick(bytes.size())] ^= static_cast<char>(1u << pick(8));
		break;
	case 1: // truncate
		bytes.resize(pick(bytes.size()));
		break;
	case 2: { // a lying u32 (a length, count or offset of the binary form)
		const std::size_t at = pick(bytes.size() / 4) * 4;
		const uint32_t size = static_cast<uint32_t>(bytes.size());
		const uint32_t lies[] = {0, 1, 0xFFFFFFFFu, 0x7FFFFFFFu, size, size + 4, size - 4, static_cast<uint32_t>(rng())};
		const uint32_t lie = lies[pick(std::size(lies))];

		for(std::size_t i = 0; i < 4 && at + i < bytes.size(); i++) bytes[at + i] = static_cast<char>((lie >> (8 * i)) & 0xFF);
		break;
	}
	case 3: { // a JSON number (a count, index, offset or size) replaced by an extreme one
		std::size_t at = bytes.find_first_of("0123456789", pick(bytes.size()));

		if(at == std::string::npos) at = bytes.find_first_of("0123456789");
		if(at == std::string::npos) break;

		const std::size_t end = bytes.find_first_not_of("0123456789.e-", at);

		bytes.replace(at, (end == std::string::npos ? bytes.size() : end) - at, NUMBERS[pick(std::size(NUMBERS))]);
		break;
	}
	case 4: { // cut out a range
		const std::size_t at = pick(bytes.size());

		bytes.erase(at, 1 + pick(std::min<std::size_t>(64, bytes.size() - at)));
		break;
	}
	default: // random bytes
		for(std::size_t n = 1 + pick(8); n > 0; n--) bytes[pick(bytes.size())] = static_cast<char>(rng());
		break;
	}

	return bytes;
}

struct Outcome {
	std::size_t read = 0;
	std::size_t rejected = 0;
};

// Reads `mutations` mutations of `seed`; every failure must be a ReadError naming the source.
Outcome fuzz(const std::string& seed, std::size_t mutations, uint32_t rngSeed) {
	std::mt19937 rng(rngSeed);
	Outcome outcome;

	for(std::size_t i = 0; i < mutations; i++) {
		const std::string bytes = mutate(seed, rng);
		const std::string source = "mutation " + std::to_string(i);
		// Generous: textures are copied once and nlohmann's document is a few times the text.
		const std::size_t allowance = 16 * bytes.size() + (1u << 20);

		largestAllocation = 0;
		trackAllocations = true;

		try {
			// Warnings about what a (mutated) 1.x file holds without an equivalent name the file, as errors do.
			slughorn::serial::read(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), source,
				[&source](int, const std::string& warning) { EXPECT_NE(warning.find("'" + source + "'"), std::string::npos) << warning; });
			outcome.read++;
		} catch(const slughorn::serial::ReadError& error) {
			EXPECT_NE(std::string(error.what()).find("'" + source + "'"), std::string::npos) << error.what();
			outcome.rejected++;
		} catch(const std::exception& error) {
			ADD_FAILURE() << source << ": not a ReadError: " << error.what();
		}

		trackAllocations = false;
		EXPECT_LE(largestAllocation.load(), allowance) << source << " of " << bytes.size() << " bytes";
	}

	return outcome;
}

} // namespace

// The replacement pairs malloc with free by design; g++ cannot see that new and delete match.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
	if(trackAllocations) largestAllocation = std::max(largestAllocation.load(), size);

	if(void* p = std::malloc(size ? size : 1)) return p;

	throw std::bad_alloc();
}

void operator delete(void* p) noexcept {
	std::free(p);
}

void operator delete(void* p, std::size_t) noexcept {
	std::free(p);
}

// The nothrow forms too (std::stable_sort's temporary buffer uses them): every allocation of
// this program then pairs malloc with free, which sanitizers check.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
	if(trackAllocations) largestAllocation = std::max(largestAllocation.load(), size);

	return std::malloc(size ? size : 1);
}

void operator delete(void* p, const std::nothrow_t&) noexcept {
	std::free(p);
}

#pragma GCC diagnostic pop

TEST(SerialFuzz, CorpusSeedsAreTheFeatureAtlasesAsWritten) {
	for(const auto& [stem, atlas] : {std::pair{"features", slughorn::test::featureAtlas()}, std::pair{"gradient-modes", slughorn::test::gradientModesAtlas()}}) {
		std::ostringstream json;
		std::ostringstream binary;

		slughorn::serial::writeJSON(atlas, json);
		slughorn::serial::writeBinary(atlas, binary);

		// After a format change: SLUGHORN_REGENERATE_CORPUS=1 build/bin/slughorn_tests --gtest_filter=SerialFuzz.*
		if(std::getenv("SLUGHORN_REGENERATE_CORPUS")) {
			std::ofstream(CORPUS + stem + ".slug", std::ios::binary) << json.str();
			std::ofstream(CORPUS + stem + ".slugb", std::ios::binary) << binary.str();
		}

		EXPECT_EQ(fileBytes(CORPUS + stem + ".slug"), json.str()) << stem;
		EXPECT_EQ(fileBytes(CORPUS + stem + ".slugb"), binary.str()) << stem;
	}
}

TEST(SerialFuzz, MutatedFilesReadOrFailCleanly) {
	for(const char* name : {"features.slug", "features.slugb", "gradient-modes.slug", "gradient-modes.slugb"}) {
		const Outcome outcome = fuzz(fileBytes(CORPUS + name), 5000, 1234);

		EXPECT_GT(outcome.rejected, 0u) << name;
		EXPECT_GT(outcome.read, 0u) << name;
	}
}

TEST(SerialFuzz, MutatedUpstreamFilesReadOrFailCleanly) {
	for(const char* name : {"dejavu-ascii.slug", "dejavu-ascii.slugb", "gradients.slug", "gradients.slugb"}) {
		const Outcome outcome = fuzz(fileBytes(SLUGHORN_DATA_DIR "/slughorn1/" + std::string(name)), 150, 99);

		EXPECT_GT(outcome.rejected, 0u) << name;
		EXPECT_GT(outcome.read, 0u) << name;
	}
}
