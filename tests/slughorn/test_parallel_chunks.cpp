// Chunked parallel work (slughorn/detail/parallel_chunks.hpp): how many chunks a load or build
// splits into (never more than the CPUs the calling thread may use), and that every chunk runs
// once with the lowest failing chunk's error rethrown.

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

#include <slughorn/atlas.hpp>
#include <slughorn/detail/parallel_chunks.hpp>
#include <slughorn/freetype.hpp>

#include "one_cpu.hpp"

using namespace slughorn;

namespace {

const std::string FONT = SLUGHORN_DATA_DIR "/DejaVuSans.ttf";

} // namespace

TEST(ParallelChunks, ChunksAreBoundedByWorkAndUsableCpus) {
	const std::size_t cpus = usableThreads();

	ASSERT_GE(cpus, 1u);
	EXPECT_EQ(chunkCount(0, 100), 1u);
	EXPECT_EQ(chunkCount(199, 100), 1u);
	EXPECT_EQ(chunkCount(200, 100), std::min<std::size_t>(2, cpus));
	EXPECT_EQ(chunkCount(100 * 1000, 100), cpus);
}

// Contiguous chunks covering every item in order, at most as many as the total weight justifies,
// each within one item's weight of an equal share (the read and build split shapes by their
// curve counts so).
TEST(ParallelChunks, ChunkBoundsShareTheWeightOut) {
	const std::vector<std::size_t> weights{5, 1, 1, 9, 2, 2, 2, 7, 1, 1, 3, 6};
	std::size_t total = 0;

	for(std::size_t w : weights) total += w;

	for(const std::size_t minPerChunk : {std::size_t(1), std::size_t(10), std::size_t(100)}) {
		const std::vector<std::size_t> bounds = chunkBounds(weights.size(), [&](std::size_t i) { return weights[i]; }, minPerChunk);
		const std::size_t chunks = chunkCount(total, minPerChunk);

		ASSERT_GE(bounds.size(), 2u);
		ASSERT_LE(bounds.size(), chunks + 1) << minPerChunk;
		EXPECT_EQ(bounds.front(), 0u);
		EXPECT_EQ(bounds.back(), weights.size());

		for(std::size_t c = 0; c + 1 < bounds.size(); c++) {
			std::size_t weight = 0;

			EXPECT_LE(bounds[c], bounds[c + 1]) << "chunk " << c;

			for(std::size_t i = bounds[c]; i < bounds[c + 1]; i++) weight += weights[i];

			EXPECT_LE(weight, total / chunks + 9) << "chunk " << c;
		}
	}

	EXPECT_EQ(chunkBounds(0, [](std::size_t) { return std::size_t(1); }, 1), (std::vector<std::size_t>{0, 0}));
}

#if defined(__linux__)
TEST(ParallelChunks, AThreadPinnedToOneCpuWorksInOneChunk) {
	// What `taskset -c N` or a one-CPU cpuset gives a program: a thread that may run on one CPU
	// starts no other (they would only take turns on it).
	std::size_t pinned = 0;
	std::size_t chunks = 0;
	std::size_t before = 0;
	Atlas atlas;

	{
		const test::OneCpu one;

		ASSERT_TRUE(one.pinned());
		before = std::size_t(CPU_COUNT(&one.before()));
		pinned = usableThreads();
		chunks = chunkCount(100 * 1000, 100);
		// The charmap build still gives the same atlas on one chunk.
		freetype::loadAllFontGlyphs(FONT, atlas);
		atlas.build();
	}

	EXPECT_EQ(pinned, 1u);
	EXPECT_EQ(chunks, 1u);
	EXPECT_EQ(usableThreads(), before);

	Atlas unpinned;

	freetype::loadAllFontGlyphs(FONT, unpinned);
	unpinned.build();

	EXPECT_EQ(atlas.getCurveTextureData().bytes, unpinned.getCurveTextureData().bytes);
	EXPECT_EQ(atlas.getBandTextureData().bytes, unpinned.getBandTextureData().bytes);
}
#endif

TEST(ParallelChunks, EveryChunkRunsOnceAndTheLowestFailureIsRethrown) {
	constexpr std::size_t CHUNKS = 6;
	std::vector<std::atomic<int>> runs(CHUNKS);

	runChunks(CHUNKS, [&](std::size_t c) { runs[c]++; });

	for(std::size_t c = 0; c < CHUNKS; c++) EXPECT_EQ(runs[c].load(), 1) << "chunk " << c;

	for(auto& r : runs) r = 0;

	try {
		runChunks(CHUNKS, [&](std::size_t c) {
			runs[c]++;

			if(c == 2 || c == 4) throw std::runtime_error("chunk " + std::to_string(c) + " failed");
		});
		FAIL() << "runChunks did not rethrow";
	} catch(const std::runtime_error& e) {
		EXPECT_STREQ(e.what(), "chunk 2 failed");
	}

	// A failing chunk does not stop the others.
	for(std::size_t c = 0; c < CHUNKS; c++) EXPECT_EQ(runs[c].load(), 1) << "chunk " << c;
}
