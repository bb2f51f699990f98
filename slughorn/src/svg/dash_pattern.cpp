// Dashing: each segment's arc length tabulated at fixed parameter steps, dash ends found in the
// table, the pieces cut out exactly by de Casteljau subdivision.

#include "svg/dash_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "svg/path_replay.hpp"

namespace slughorn::svg {

namespace {

using canvas::PathPoint;
using canvas::PathSegment;

// Chords per curved segment in its length table: the length error of a chord polyline falls as
// the square of the step, far below what a dash end at a pixel's precision needs.
constexpr int CURVE_STEPS = 64;

PathPoint lerp(const PathPoint& a, const PathPoint& b, double t) {
	return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

PathPoint evaluate(const PathSegment& s, double t) {
	PathPoint p[4];
	const std::size_t n = s.order();

	std::copy(s.points, s.points + n + 1, p);

	for(std::size_t level = n; level > 0; level--) {
		for(std::size_t i = 0; i < level; i++) p[i] = lerp(p[i], p[i + 1], t);
	}

	return p[0];
}

// De Casteljau at t: the halves ending and starting at t.
void split(const PathPoint* p, std::size_t n, double t, PathPoint* left, PathPoint* right) {
	PathPoint w[4];

	std::copy(p, p + n + 1, w);

	for(std::size_t level = 0; level <= n; level++) {
		left[level] = w[0];
		right[n - level] = w[n - level];

		for(std::size_t i = 0; i + level < n; i++) w[i] = lerp(w[i], w[i + 1], t);
	}
}

// The part of `s` between parameters t0 < t1, as a segment of the same order.
PathSegment cut(const PathSegment& s, double t0, double t1) {
	const std::size_t n = s.order();
	PathPoint left[4], unused[4];
	PathSegment out = s;

	split(s.points, n, t1, left, unused);
	split(left, n, t1 > 0 ? t0 / t1 : 0, unused, out.points);

	return out;
}

// Arc length at parameter steps of one segment.
struct LengthTable {
	std::vector<double> t;
	std::vector<double> length;

	explicit LengthTable(const PathSegment& s) {
		const int steps = s.kind == PathSegment::Kind::Line ? 1 : CURVE_STEPS;
		PathPoint previous = s.start();

		t.push_back(0);
		length.push_back(0);

		for(int i = 1; i <= steps; i++) {
			const double ti = double(i) / steps;
			const PathPoint p = i == steps ? s.end() : evaluate(s, ti);

			t.push_back(ti);
			length.push_back(length.back() + std::hypot(p.x - previous.x, p.y - previous.y));
			previous = p;
		}
	}

	double total() const { return length.back(); }

	// The parameter at arc length `at` (interpolated within a step).
	double parameterAt(double at) const {
		if(at <= 0) return 0;
		if(at >= total()) return 1;

		const std::size_t i = static_cast<std::size_t>(std::upper_bound(length.begin(), length.end(), at) - length.begin());
		const double span = length[i] - length[i - 1];
		const double f = span > 0 ? (at - length[i - 1]) / span : 0;

		return t[i - 1] + (t[i] - t[i - 1]) * f;
	}
};

} // namespace

std::optional<canvas::Path> dashPath(const canvas::Path& path, const std::vector<double>& array, double offset,
	std::string& problem) {
	std::vector<double> pattern = array;

	if(pattern.size() % 2 == 1) pattern.insert(pattern.end(), array.begin(), array.end());

	const double period = std::accumulate(pattern.begin(), pattern.end(), 0.0);

	if(pattern.empty() || !(period > 0) || !std::isfinite(period)) return std::nullopt;

	std::vector<std::vector<LengthTable>> tables;
	double total = 0;

	for(const canvas::SubPath& sub : path.subPaths()) {
		tables.emplace_back();

		for(const PathSegment& s : sub.segments) {
			tables.back().emplace_back(s);
			total += tables.back().back().total();
		}
	}

	// Dashes a path of this length gets (each sub-path may add a partial period).
	if(total / period * double(pattern.size()) + double(pattern.size() * path.subPaths().size()) > MAX_DASHES) {
		problem = "the dash pattern would cut the path into more than " + std::to_string(int(MAX_DASHES)) +
			" dashes; stroked solid";
		return std::nullopt;
	}

	canvas::Path out;
	const double phase = offset - std::floor(offset / period) * period;

	for(std::size_t k = 0; k < path.subPaths().size(); k++) {
		const canvas::SubPath& sub = path.subPaths()[k];
		// Where the pattern stands: entry `index` with `left` of it to go.
		std::size_t index = 0;
		double left = pattern[0];

		for(double skip = phase; skip > 0;) {
			if(skip < left) {
				left -= skip;
				break;
			}

			skip -= left;
			index = (index + 1) % pattern.size();
			left = pattern[index];
		}

		bool dashOpen = false;

		for(std::size_t j = 0; j < sub.segments.size(); j++) {
			const PathSegment& s = sub.segments[j];
			const LengthTable& table = tables[k][j];
			double at = 0;

			while(true) {
				const double take = std::min(left, table.total() - at);
				const bool on = index % 2 == 0;

				if(on && take > 0) {
					appendSegment(out, cut(s, table.parameterAt(at), table.parameterAt(at + take)), !dashOpen);
					dashOpen = true;
				}

				at += take;
				left -= take;

				if(left > 0) break; // the segment ended inside this entry

				index = (index + 1) % pattern.size();
				left = pattern[index];
				dashOpen = false;

				if(at >= table.total()) break;
			}
		}
	}

	return out;
}

} // namespace slughorn::svg
