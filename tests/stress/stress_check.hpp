#pragma once

// Runs a stress family through a renderer and compares every case with exact coverage: the
// totals (cases, pixels, streaks, mean abs and RMS error, max error), checked against bounds,
// and the names of streaking cases.

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <slughorn/exact_coverage.hpp>
#include <slughorn/render.hpp>

#include "../slughorn/coverage_check.hpp"
#include "stress_cases.hpp"

namespace slughorn::stress {

// Exact coverage of every case (computed once, compared with every renderer).
inline std::vector<std::vector<double>> exactCoverage(const Family& family) {
	std::vector<std::vector<double>> exact;

	for(const StressCase& c : family) exact.push_back(exact::coverage(c.curves, c.frame, c.rule));

	return exact;
}

// The CPU renderer's banded coverage of every case of a built atlas made by addCases().
inline std::vector<render::Grid> cpuCoverage(const Atlas& atlas, const Family& family, render::Quality quality = render::Quality::Rays) {
	std::vector<render::Grid> grids;

	for(std::size_t i = 0; i < family.size(); i++) grids.push_back(render::decode(atlas, "case" + std::to_string(i)).renderFrame(family[i].frame, true, quality));

	return grids;
}

struct FamilyErrors {
	test::ErrorStats total;
	std::vector<std::string> streaking; // "case name: N streaks, max E"
};

// Every grid against its reference (exact coverage, or another renderer as a reference).
inline FamilyErrors compareFamily(const Family& family, const std::vector<render::Grid>& grids, const std::vector<std::vector<double>>& reference,
	double streakAbove = 0.5) {
	FamilyErrors errors;

	for(std::size_t i = 0; i < family.size(); i++) {
		const test::ErrorStats s = test::compare(grids[i], reference[i], streakAbove);

		test::accumulate(errors.total, s);

		if(s.streaks > 0) errors.streaking.push_back(family[i].name + ": " + std::to_string(s.streaks) + " streaks, max " + std::to_string(s.max));
	}

	return errors;
}

// A grid as the reference type of compareFamily().
inline std::vector<std::vector<double>> asReference(const std::vector<render::Grid>& grids) {
	std::vector<std::vector<double>> reference;

	for(const render::Grid& g : grids) reference.emplace_back(g.pixels.begin(), g.pixels.end());

	return reference;
}

// The report line of a family, and the streaking cases (at most 20) for a failure message.
inline std::string describe(const FamilyErrors& errors) {
	std::string text;

	for(std::size_t i = 0; i < errors.streaking.size() && i < 20; i++) text += "\n  " + errors.streaking[i];

	return text;
}

// Builds the family into one atlas, renders it with the CPU renderer in `quality` and checks
// that no case streaks against exact coverage and that the totals are within `bounds`; prints
// the totals.
inline void checkCpu(const std::string& name, const Family& family, const test::ErrorBounds& bounds, render::Quality quality = render::Quality::Rays) {
	Atlas atlas(1024);

	addCases(atlas, family);
	atlas.build();

	const FamilyErrors errors = compareFamily(family, cpuCoverage(atlas, family, quality), exactCoverage(family));
	const std::string what = "CPU " + name + (quality == render::Quality::Exact ? " exact" : "");

	test::report(what.c_str(), errors.total);
	EXPECT_EQ(errors.total.streaks, 0u) << describe(errors);
	test::expectWithin(errors.total, bounds, what);
}

} // namespace slughorn::stress
