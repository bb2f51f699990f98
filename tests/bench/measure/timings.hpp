#pragma once

// Repeated timings of one measurement, summarized as benches print them: the count, the median
// and the spread (min / max and the 10th / 90th percentiles), so a reader sees how far one run
// can be trusted.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace slughorn::bench {

class Timings {
public:
	Timings() = default;
	explicit Timings(std::vector<double> samples): _sorted(std::move(samples)) { std::sort(_sorted.begin(), _sorted.end()); }

	// More samples of the same measurement.
	void add(const Timings& more) {
		_sorted.insert(_sorted.end(), more._sorted.begin(), more._sorted.end());
		std::sort(_sorted.begin(), _sorted.end());
	}

	std::size_t count() const { return _sorted.size(); }
	double min() const { return _sorted.empty() ? 0.0 : _sorted.front(); }
	double max() const { return _sorted.empty() ? 0.0 : _sorted.back(); }
	double median() const { return percentile(0.5); }

	// The sample at rank round(p (count - 1)), p in [0, 1] (the median of an even count is the upper middle one).
	double percentile(double p) const {
		if(_sorted.empty()) return 0.0;

		const auto rank = std::size_t(std::lround(p * double(_sorted.size() - 1)));

		return _sorted[std::min(rank, _sorted.size() - 1)];
	}

	// The median's standard error, from the spread: sigma ~ (p90 - p10) / 2.563 and
	// 1.2533 sigma / sqrt(n) for a normal sample. Infinite below MIN_SAMPLES_FOR_SPREAD samples,
	// where the spread says nothing.
	static constexpr std::size_t MIN_SAMPLES_FOR_SPREAD = 5;

	double medianError() const {
		if(count() < MIN_SAMPLES_FOR_SPREAD) return std::numeric_limits<double>::infinity();

		return 1.2533 * (percentile(0.9) - percentile(0.1)) / 2.563 / std::sqrt(double(count()));
	}

	// "median [p10 .. p90]" with `decimals` digits.
	std::string medianAndSpread(int decimals = 2) const {
		char text[96];

		std::snprintf(text, sizeof text, "%.*f [%.*f .. %.*f]", decimals, median(), decimals, percentile(0.1), decimals, percentile(0.9));

		return text;
	}

private:
	std::vector<double> _sorted;
};

// A difference of medians with its standard error; it is resolved when larger than twice the error.
struct Difference {
	double value = 0;
	double error = 0;

	bool resolved() const { return value > 2 * error; }

	Difference& operator+=(const Difference& other) {
		value += other.value;
		error = std::hypot(error, other.error);

		return *this;
	}
};

inline Difference medianDifference(const Timings& a, const Timings& b) {
	return {a.median() - b.median(), std::hypot(a.medianError(), b.medianError())};
}

// Wall time of `run` in milliseconds, `repetitions` times.
template<typename Run>
Timings timeMs(int repetitions, Run&& run) {
	std::vector<double> samples;

	for(int i = 0; i < repetitions; i++) {
		const auto start = std::chrono::steady_clock::now();

		run();
		samples.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
	}

	return Timings(std::move(samples));
}

} // namespace slughorn::bench
