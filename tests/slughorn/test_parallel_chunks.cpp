// Chunked parallel work (slughorn/detail/parallel_chunks.hpp): how many chunks a load or build
// splits into (never more than the CPUs the calling thread may use), and that every chunk runs
// once with the lowest failing chunk's error rethrown.

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sched.h>
#endif

#include <slughorn/atlas.hpp>
#include <slughorn/detail/parallel_chunks.hpp>
#include <slughorn/freetype.hpp>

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

#if defined(__linux__)
TEST(ParallelChunks, AThreadPinnedToOneCpuWorksInOneChunk) {
	// What `taskset -c N` or a one-CPU cpuset gives a program: a thread that may run on one CPU
	// starts no other (they would only take turns on it).
	cpu_set_t before;

	ASSERT_EQ(sched_getaffinity(0, sizeof before, &before), 0);

	int first = 0;

	while(!CPU_ISSET(first, &before)) first++;

	cpu_set_t one;

	CPU_ZERO(&one);
	CPU_SET(first, &one);

	std::size_t pinned = 0;
	std::size_t chunks = 0;
	Atlas atlas;

	{
		// The mask comes back however this block ends (a throw included), so no later test runs pinned.
		ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);

		const std::unique_ptr<cpu_set_t, void (*)(cpu_set_t*)> restore(&before, [](cpu_set_t* mask) { sched_setaffinity(0, sizeof *mask, mask); });

		pinned = usableThreads();
		chunks = chunkCount(100 * 1000, 100);
		// The charmap build still gives the same atlas on one chunk.
		freetype::loadAllFontGlyphs(FONT, atlas);
		atlas.build();
	}

	EXPECT_EQ(pinned, 1u);
	EXPECT_EQ(chunks, 1u);
	EXPECT_EQ(usableThreads(), std::size_t(CPU_COUNT(&before)));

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
