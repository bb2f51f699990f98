#pragma once

// The calling thread pinned to one CPU for a scope, as `taskset -c N` runs a program: chunked
// work (slughorn/detail/parallel_chunks.hpp) then runs in one chunk. Linux only.

#if defined(__linux__)

#include <sched.h>

namespace slughorn::test {

class OneCpu {
public:
	// Pins to the first CPU the thread may use; pinned() says whether that worked.
	OneCpu() {
		if(sched_getaffinity(0, sizeof _before, &_before) != 0) return;

		int first = 0;

		while(!CPU_ISSET(first, &_before)) first++;

		cpu_set_t one;

		CPU_ZERO(&one);
		CPU_SET(first, &one);
		_pinned = sched_setaffinity(0, sizeof one, &one) == 0;
	}

	// The mask comes back however the scope ends (a throw included), so no later test runs pinned.
	~OneCpu() {
		if(_pinned) sched_setaffinity(0, sizeof _before, &_before);
	}

	OneCpu(const OneCpu&) = delete;
	OneCpu& operator=(const OneCpu&) = delete;

	bool pinned() const { return _pinned; }

	// The CPUs the thread could use before.
	const cpu_set_t& before() const { return _before; }

private:
	cpu_set_t _before{};
	bool _pinned = false;
};

} // namespace slughorn::test

#endif
