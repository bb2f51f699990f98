#pragma once

// Rendered coverage against exact coverage: the error statistics every accuracy test reports.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <vector>

#include <slughorn/render.hpp>

namespace slughorn::test {

// Errors of a rendered grid against exact coverage.
struct ErrorStats {
	double meanAbs = 0;
	double max = 0;
	std::size_t streaks = 0; // pixels off by more than 0.5
	std::size_t pixels = 0;
};

inline ErrorStats compare(const render::Grid& grid, const std::vector<double>& exact) {
	ErrorStats stats;

	for(std::size_t i = 0; i < exact.size(); i++) {
		const double e = std::fabs(double(grid.pixels[i]) - exact[i]);

		stats.meanAbs += e;
		stats.max = std::max(stats.max, e);
		stats.streaks += e > 0.5 ? 1 : 0;
	}

	stats.pixels = exact.size();
	stats.meanAbs /= double(std::max<std::size_t>(1, exact.size()));

	return stats;
}

// One line of the accuracy report that the tests print.
inline void report(const char* name, const ErrorStats& s) {
	std::cout << "[coverage] " << name << ": pixels " << s.pixels << ", mean abs error " << s.meanAbs
		<< ", max " << s.max << ", streaks " << s.streaks << "\n";
}

} // namespace slughorn::test
