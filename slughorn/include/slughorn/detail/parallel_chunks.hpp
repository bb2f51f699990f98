#pragma once

#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace slughorn {

// The CPUs the calling thread may run on (its affinity mask where the system has one, else the
// hardware thread count; 0 when that is unknown).
std::size_t usableThreads();

// How many chunks `work` units justify: one per usable CPU (usableThreads()) at most, each with
// at least `minPerChunk` units (1 when there is too little work or the CPU count is unknown).
std::size_t chunkCount(std::size_t work, std::size_t minPerChunk);

// Curves a thread building, checking or reading shapes should get at least: starting a thread
// costs about as much as packing a few hundred curves or checking a few thousand, so small
// atlases stay on the calling thread.
inline constexpr std::size_t MIN_CURVES_PER_THREAD = 16384;

// Bounds of `count` items cut into contiguous chunks of about equal total weight (weight(i) for
// item i), as many as chunkCount(total weight, minPerChunk): chunk c is items
// [bounds[c], bounds[c + 1]).
std::vector<std::size_t> chunkBounds(std::size_t count, const std::function<std::size_t(std::size_t)>& weight, std::size_t minPerChunk);

// Items [begin, end) of chunk c when `count` items are split into `chunks` equal runs.
inline std::pair<std::size_t, std::size_t> chunkRange(std::size_t count, std::size_t chunks, std::size_t c) {
	return {count * c / chunks, count * (c + 1) / chunks};
}

// Runs task(c) for every chunk c in [0, count): chunk 0 on the calling thread, the others each
// on a thread of their own (or on the calling thread when a thread cannot be started). Waits
// for all, then rethrows the exception of the lowest failing chunk, so that results and errors
// never depend on scheduling as long as each task writes only its own chunk.
void runChunks(std::size_t count, const std::function<void(std::size_t)>& task);

} // namespace slughorn
