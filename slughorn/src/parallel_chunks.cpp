#include "parallel_chunks.hpp"

#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace slughorn {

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

	for(std::size_t c = 1; c < count; c++) {
		try {
			threads.emplace_back(guarded, c);
		} catch(const std::system_error&) {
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
