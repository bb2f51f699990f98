#pragma once

// Rendered coverage against exact coverage: the error statistics every accuracy test reports.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <slughorn/render.hpp>

namespace slughorn::test {

// Errors of a rendered grid against exact coverage.
struct ErrorStats {
	double meanAbs = 0;
	double rms = 0;
	double max = 0;
	std::size_t streaks = 0; // pixels off by more than 0.5 (DESIGN.md)
	std::size_t pixels = 0;
	std::size_t cases = 0;   // grids compared
};

// Streak threshold for 8-bit renderings (the GPU's): 0.5 plus the channel's rounding.
inline constexpr double STREAK_8BIT = 0.5 + 0.5 / 255;

inline ErrorStats compare(const render::Grid& grid, const std::vector<double>& exact, double streakAbove = 0.5) {
	ErrorStats stats;

	for(std::size_t i = 0; i < exact.size(); i++) {
		const double e = std::fabs(double(grid.pixels[i]) - exact[i]);

		stats.meanAbs += e;
		stats.rms += e * e;
		stats.max = std::max(stats.max, e);
		stats.streaks += e > streakAbove ? 1 : 0;
	}

	stats.pixels = exact.size();
	stats.cases = 1;
	stats.meanAbs /= double(std::max<std::size_t>(1, exact.size()));
	stats.rms = std::sqrt(stats.rms / double(std::max<std::size_t>(1, exact.size())));

	return stats;
}

// Adds one comparison (or a total) to a running total; the mean is weighted by pixels.
inline void accumulate(ErrorStats& total, const ErrorStats& s) {
	const std::size_t pixels = total.pixels + s.pixels;

	if(pixels > 0) {
		total.meanAbs = (total.meanAbs * double(total.pixels) + s.meanAbs * double(s.pixels)) / double(pixels);
		total.rms = std::sqrt((total.rms * total.rms * double(total.pixels) + s.rms * s.rms * double(s.pixels)) / double(pixels));
	}

	total.max = std::max(total.max, s.max);
	total.streaks += s.streaks;
	total.pixels = pixels;
	total.cases += s.cases;
}

// What an accuracy test allows: no streaks, and mean absolute and RMS errors at most these,
// set a little (10-20 %) above the figures measured when the bounds were set. A renderer that
// lost its anti-aliasing, or half a pixel of precision, has no pixel off by 0.5 but fails these.
struct ErrorBounds {
	double meanAbs = 0;
	double rms = 0;
};

// Expects `s` within `bounds` (and no streaks); `what` names the comparison in a failure.
inline void expectWithin(const ErrorStats& s, const ErrorBounds& bounds, const std::string& what) {
	EXPECT_EQ(s.streaks, 0u) << what << ": max error " << s.max;
	EXPECT_LE(s.meanAbs, bounds.meanAbs) << what << ": mean abs error";
	EXPECT_LE(s.rms, bounds.rms) << what << ": rms error";
}

// One line of the accuracy report that the tests print.
inline void report(const char* name, const ErrorStats& s) {
	std::cout << "[coverage] " << name << ": " << (s.cases > 1 ? std::to_string(s.cases) + " cases, " : std::string()) << "pixels " << s.pixels << ", mean abs error " << s.meanAbs
		<< ", rms " << s.rms << ", max " << s.max << ", streaks " << s.streaks << "\n";
}

} // namespace slughorn::test
