#include "slughorn/detail/parallel_chunks.hpp"

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

#if defined(__linux__)
#include <sched.h>
#endif

namespace slughorn {

std::size_t usableThreads() {
#if defined(__linux__)
	// The CPUs this thread may run on (taskset, cgroup cpusets): threads beyond them would share
	// those CPUs and only add their start and switches. One system call.
	cpu_set_t allowed;

	if(sched_getaffinity(0, sizeof allowed, &allowed) == 0) return std::size_t(CPU_COUNT(&allowed));
#endif
	// Asked once: glibc reads it from /sys on every call (three system calls).
	static const std::size_t hardware = std::thread::hardware_concurrency();

	return hardware;
}

std::size_t chunkCount(std::size_t work, std::size_t minPerChunk) {
	if(work / minPerChunk <= 1) return 1;

	return std::max<std::size_t>(1, std::min<std::size_t>(usableThreads(), work / minPerChunk));
}

std::vector<std::size_t> chunkBounds(std::size_t count, const std::function<std::size_t(std::size_t)>& weight, std::size_t minPerChunk) {
	std::size_t total = 0;

	for(std::size_t i = 0; i < count; i++) total += weight(i);

	const std::size_t chunks = chunkCount(total, minPerChunk);
	std::vector<std::size_t> bounds{0};
	std::size_t done = 0;

	for(std::size_t i = 0; i < count && bounds.size() < chunks; i++) {
		done += weight(i);

		if(done * chunks >= total * bounds.size()) bounds.push_back(i + 1);
	}

	bounds.push_back(count);

	return bounds;
}

void runChunks(std::size_t count, const std::function<void(std::size_t)>& task) {
	std::vector<std::exception_ptr> failures(count);
	const auto guarded = [&](std::size_t c) {
		try {
			task(c);
		} catch(...) {
			failures[c] = std::current_exception();
		}
	};
	std::vector<std::thread> threads;
	std::vector<std::size_t> unstarted;

	// Reserved up front, so that only the thread start itself can fail (std::system_error, or
	// std::bad_alloc for its state); such a chunk runs on the calling thread instead.
	threads.reserve(count);
	unstarted.reserve(count);

	for(std::size_t c = 1; c < count; c++) {
		try {
			threads.emplace_back(guarded, c);
		} catch(...) {
			unstarted.push_back(c);
		}
	}

	guarded(0);

	for(const std::size_t c : unstarted) guarded(c);
	for(std::thread& thread : threads) thread.join();

	for(const std::exception_ptr& failure : failures)
		if(failure) std::rethrow_exception(failure);
}

} // namespace slughorn
