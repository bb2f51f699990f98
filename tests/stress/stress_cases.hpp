#pragma once

// The numerical stability stress cases (issue 9): deterministic, seeded generators of shapes
// and the pixel grids to render them on, grouped in families. Each renderer under test (CPU,
// GPU) renders every case and is compared with exact coverage; no case may streak.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <slughorn/atlas.hpp>
#include <slughorn/grid_frame.hpp>
#if SLUGHORN_HAS_FREETYPE
#include <slughorn/freetype.hpp>
#endif

#include "../slughorn/test_shapes.hpp"

namespace slughorn::stress {

// Every case is rendered on a square grid of this many pixels (one GL renderer serves them all).
inline constexpr uint32_t FRAME_PIXELS = 40;

// Authoring scales (issue 9: 1e-5 to 1e5) and translations (in ems of the scaled shape).
inline const std::vector<double> SCALES = {1e-5, 1e-4, 1e-3, 1e-2, 0.1, 1, 10, 100, 1e3, 1e4, 1e5};
inline const std::vector<double> TRANSLATIONS = {1e2, 1e3, 1e4};

struct StressCase {
	std::string name;
	Curves curves; // em-space, stored as authored (autoMetrics = false)
	FillRule rule = FillRule::NonZero;
	GridFrame frame;
	// Explicit band placement (empty: automatic).
	std::vector<slug_t> splitsX;
	std::vector<slug_t> splitsY;
};

using Family = std::vector<StressCase>;

// The frame of FRAME_PIXELS square around the curves' extent with a 2-pixel margin, shifted by a
// fraction of a pixel so that edges do not line up with the grid by accident.
inline GridFrame frameAround(const Curves& curves, double shiftX = 0.37, double shiftY = 0.21) {
	const CurveExtent e = exactExtent(curves);
	const double size = std::max(e.maxX - e.minX, e.maxY - e.minY);
	const double ppem = (FRAME_PIXELS - 4) / size;

	return {e.minX - (2 + shiftX) / ppem, e.maxY + (2 + shiftY) / ppem, ppem, FRAME_PIXELS, FRAME_PIXELS};
}

// `curves` authored at `scale` and moved by `offset` ems of the scaled shape: each coordinate is
// computed in double and rounded once, as an application would store it. The frame follows.
inline StressCase placed(const std::string& name, const Curves& curves, FillRule rule, double scale, double offset) {
	StressCase c;
	const auto f = [&](slug_t v) { return cv((double(v) + offset) * scale); };

	for(const Curve& k : curves) c.curves.push_back({f(k.x1), f(k.y1), f(k.x2), f(k.y2), f(k.x3), f(k.y3)});

	const GridFrame unit = frameAround(curves);

	c.name = name + " x" + std::to_string(scale) + (offset != 0 ? " +" + std::to_string(offset) + "em" : std::string());
	c.rule = rule;
	c.frame = {(unit.left + offset) * scale, (unit.top + offset) * scale, unit.pixelsPerEm / scale, FRAME_PIXELS, FRAME_PIXELS};

	return c;
}

// Each shape at every scale, and at every translation at the smallest, unit and largest scale.
inline Family scaledAndTranslated(const std::vector<std::pair<std::string, Curves>>& shapes, FillRule rule = FillRule::NonZero) {
	Family family;

	for(const auto& [name, curves] : shapes) {
		for(double scale : SCALES) family.push_back(placed(name, curves, rule, scale, 0));

		for(double scale : {SCALES.front(), 1.0, SCALES.back()}) {
			for(double offset : TRANSLATIONS) family.push_back(placed(name, curves, rule, scale, offset));
		}
	}

	return family;
}

#if SLUGHORN_HAS_FREETYPE
// DejaVu Sans printable ASCII (the space has no outline) at every scale and translation.
inline Family glyphFamily() {
	Atlas font;
	std::vector<std::pair<std::string, Curves>> glyphs;

	freetype::loadAsciiFont(SLUGHORN_DATA_DIR "/DejaVuSans.ttf", font);

	for(const Shape& glyph : font.shapes()) {
		if(!glyph.curves.empty()) glyphs.emplace_back("glyph " + glyph.key.str(), glyph.curves);
	}

	return scaledAndTranslated(glyphs);
}
#endif

// Canvas-like shapes (the Canvas API is not merged, so their analytic outlines): the guide's
// stroked rounded rectangle, a filled rounded rectangle, a ring, a star polygon.
inline Family canvasFamily() {
	const Curves ring = test::joined(test::circle(0.5, 0.5, 0.45, 16), test::circle(0.5, 0.5, 0.3, 16, true));
	std::vector<double> star;

	for(int i = 0; i < 10; i++) {
		const double a = std::numbers::pi * (0.5 + 0.2 * i);
		const double r = i % 2 == 0 ? 0.5 : 0.2;

		star.push_back(0.5 + r * std::cos(a));
		star.push_back(0.5 + r * std::sin(a));
	}

	return scaledAndTranslated({{"stroked rounded rect", test::strokedRoundedRect()},
		{"rounded rect", test::roundedRectangle(0.1, 0.2, 0.9, 0.7, 0.15)}, {"ring", ring}, {"star", test::polygon(star)}});
}

// Rotates (x, y) about (0.5, 0.5) by `angle`.
inline std::pair<double, double> rotated(double x, double y, double angle) {
	const double c = std::cos(angle);
	const double s = std::sin(angle);

	return {0.5 + c * (x - 0.5) - s * (y - 0.5), 0.5 + s * (x - 0.5) + c * (y - 0.5)};
}

// Degenerate curves: control points on the chord (inside it, at an endpoint, beyond it),
// zero-length curves, hairpins, exactly horizontal and vertical lines, slivers down to 1e-4 of
// the shape, thin rotated needles.
inline Family degenerateFamily() {
	Family family;
	const auto add = [&](const std::string& name, const Curves& curves, FillRule rule = FillRule::NonZero) {
		family.push_back({name, curves, rule, frameAround(curves), {}, {}});
	};

	// A triangle whose first edge is a quadratic with its control point at chord position t.
	for(double angle : {0.0, 0.5 * std::numbers::pi, 0.3, 2.0}) {
		for(double t : {0.5, 0.1, 1e-3, 0.0, 1.0, -0.5, 1.5, 3.0}) {
			const auto [ax, ay] = rotated(0.1, 0.2, angle);
			const auto [bx, by] = rotated(0.9, 0.2, angle);
			const auto [cx, cy] = rotated(0.5, 0.9, angle);
			Curves tri = test::polygon({ax, ay, bx, by, cx, cy});

			tri[0].x2 = cv(ax + t * (bx - ax));
			tri[0].y2 = cv(ay + t * (by - ay));
			add("control at chord t=" + std::to_string(t) + " angle " + std::to_string(angle), tri);
		}
	}

	// Zero-length curves at every vertex of a polygon and in the middle of an edge.
	{
		const Curves base = test::polygon({0.1, 0.1, 0.9, 0.3, 0.6, 0.9, 0.2, 0.7});
		Curves withPoints;

		for(const Curve& c : base) {
			withPoints.push_back({c.x1, c.y1, c.x1, c.y1, c.x1, c.y1});
			const slug_t mx = cv(0.5 * (double(c.x1) + double(c.x3)));
			const slug_t my = cv(0.5 * (double(c.y1) + double(c.y3)));

			// Float inputs survive line()'s double math unchanged, so the contour stays closed.
			withPoints.push_back(test::line(c.x1, c.y1, mx, my));
			withPoints.push_back({mx, my, mx, my, mx, my});
			withPoints.push_back(test::line(mx, my, c.x3, c.y3));
		}

		add("zero-length curves", withPoints);
	}

	// Hairpins: a quadratic that runs out to a tip and comes back almost onto itself.
	for(double gap : {0.2, 1e-2, 1e-3, 1e-5, 0.0}) {
		for(double angle : {0.0, 0.25 * std::numbers::pi, 1.1}) {
			const auto [ax, ay] = rotated(0.1, 0.5, angle);
			const auto [px, py] = rotated(1.7, 0.5 + 0.5 * gap, angle); // the tip lands near x = 0.9
			const auto [bx, by] = rotated(0.1, 0.5 + gap, angle);
			const auto [cx, cy] = rotated(0.1, 0.1, angle);
			// Box corner -> a -> tip -> b -> box corner, closed bit-exactly.
			Curves pin = {test::line(cx, cy, ax, ay), Curve{cv(ax), cv(ay), cv(px), cv(py), cv(bx), cv(by)}, test::line(bx, by, cx, cy)};

			pin[1].x1 = pin[0].x3;
			pin[1].y1 = pin[0].y3;
			pin[2].x1 = pin[1].x3;
			pin[2].y1 = pin[1].y3;
			pin[0].x1 = pin[2].x3;
			pin[0].y1 = pin[2].y3;
			add("hairpin gap " + std::to_string(gap) + " angle " + std::to_string(angle), pin);
		}
	}

	// Exactly horizontal and vertical edges: on pixel boundaries, on pixel centers, in between
	// (the frame is fixed at 32 pixels per em from (0, 1), so k / 64 is a boundary or a center).
	for(int k = 0; k < 8; k++) {
		const double lo = (4.0 + k * 0.25) / 32;
		const double hi = (27.0 + k * 0.5) / 32;
		const Curves box = test::rectangle(lo, lo, hi, hi);

		family.push_back({"axis-aligned box " + std::to_string(k), box, FillRule::NonZero, {0, 1, 32, FRAME_PIXELS, FRAME_PIXELS}, {}, {}});
	}

	// Slivers of width 1e-1 .. 1e-4 of the shape, beside a unit square.
	for(double width : {1e-1, 1e-2, 1e-3, 1e-4}) {
		for(double angle : {0.0, 0.05, 0.5 * std::numbers::pi}) {
			const auto [ax, ay] = rotated(0.05, 0.5, angle);
			const auto [bx, by] = rotated(0.95, 0.5, angle);
			const auto [cx, cy] = rotated(0.5, 0.5 + width, angle);

			add("sliver " + std::to_string(width) + " angle " + std::to_string(angle),
				test::joined(test::rectangle(0, 0, 1, 0.3), test::polygon({ax, ay, bx, by, cx, cy})));
		}
	}

	// Thin needles (long rectangles) at many angles.
	for(double width : {1e-2, 1e-3}) {
		for(int deg = 0; deg < 180; deg += 7) {
			const double a = deg * std::numbers::pi / 180;
			const double dx = 0.5 * std::cos(a);
			const double dy = 0.5 * std::sin(a);
			const double nx = -0.5 * width * std::sin(a);
			const double ny = 0.5 * width * std::cos(a);

			add("needle " + std::to_string(width) + " at " + std::to_string(deg) + " deg",
				test::polygon({0.5 - dx - nx, 0.5 - dy - ny, 0.5 + dx - nx, 0.5 + dy - ny, 0.5 + dx + nx, 0.5 + dy + ny, 0.5 - dx + nx, 0.5 - dy + ny}));
		}
	}

	return family;
}

// Alignment and topology: vertices exactly on pixel centers and on band boundaries, curves
// tangent to the sample rays, 30 concentric annuli, random self-intersecting quadratic soups,
// overlapping contours under both rules, shapes with long band lists (500 curves).
inline Family alignmentFamily() {
	Family family;
	std::mt19937 rng(20260914);
	// 32 pixels per em from (0, 1): pixel centers at (k + 0.5) / 32, exact in float.
	const GridFrame grid32{0, 1, 32, FRAME_PIXELS, FRAME_PIXELS};

	// Random polygons with every vertex on a pixel center.
	for(int i = 0; i < 12; i++) {
		std::uniform_int_distribution<int> cell(2, 33);
		std::vector<double> v;

		for(int k = 0; k < 3 + i % 6; k++) {
			v.push_back((cell(rng) + 0.5) / 32);
			v.push_back(1 - (cell(rng) + 0.5) / 32);
		}

		family.push_back({"vertices on pixel centers " + std::to_string(i), test::polygon(v), i % 2 ? FillRule::EvenOdd : FillRule::NonZero, grid32, {}, {}});
	}

	// Vertices and horizontal/vertical edges on band boundaries: the extent is exactly [0, 1],
	// bands are split at k / 8 (uniform) or at the slots k / 32 (indirect), and every vertex sits
	// on one of those boundaries.
	for(int i = 0; i < 12; i++) {
		const double step = i % 2 == 0 ? 1.0 / 8 : 1.0 / 32;
		std::uniform_int_distribution<int> k(0, int(std::lround(1 / step)));
		std::vector<double> v = {0, 0, 1, 0, 1, 1};

		for(int n = 0; n < 5; n++) {
			v.push_back(k(rng) * step);
			v.push_back(k(rng) * step);
		}

		v.push_back(0);
		v.push_back(1);

		StressCase c{"vertices on band boundaries " + std::to_string(i), test::polygon(v), FillRule::NonZero, {}, {}, {}};

		c.frame = frameAround(c.curves);

		if(i % 2 == 0) c.splitsX = c.splitsY = Atlas::computeUniformSplits(c.curves, 8, 8).first;
		else c.splitsX = c.splitsY = {Atlas::SPLIT_03, Atlas::SPLIT_05, Atlas::SPLIT_11, Atlas::SPLIT_17, Atlas::SPLIT_29};

		family.push_back(c);
	}

	// Curves tangent to sample rays: circles whose top, bottom, left and right extrema lie on
	// pixel-center lines, and parabolic arcs whose interior extremum does.
	for(int i = 0; i < 8; i++) {
		const double r = (8.0 + i) / 32;
		const double cx = 20.5 / 32;
		const double cy = 1 - 20.5 / 32;

		family.push_back({"circle tangent to rays " + std::to_string(i), test::circle(cx, cy, r, 8 + 4 * (i % 3)), FillRule::NonZero, grid32, {}, {}});

		// y(t) = (1-t)^2 y0 + 2t(1-t) yc + t^2 y0 peaks at t = 1/2 with y0 + (yc - y0) / 2.
		const double peak = 1 - (6.5 + i) / 32;
		const double y0 = 1 - 30.5 / 32;
		const double xl = (3.0 + i * 0.125) / 32;
		const double xr = (35.0 - i * 0.25) / 32;
		Curves arch = {Curve{cv(xl), cv(y0), cv(0.5 * (xl + xr)), cv(y0 + 2 * (peak - y0)), cv(xr), cv(y0)}, test::line(xr, y0, xl, y0)};

		arch[1].x1 = arch[0].x3;
		arch[1].y1 = arch[0].y3;
		arch[1].x3 = arch[0].x1;
		arch[1].y3 = arch[0].y1;
		family.push_back({"arch tangent to a ray " + std::to_string(i), arch, FillRule::NonZero, grid32, {}, {}});
	}

	// 30 concentric annuli: 60 circles alternating in direction (nonzero), or all one way
	// (even-odd).
	for(FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
		Curves rings;

		for(int k = 0; k < 60; k++) rings = test::joined(rings, test::circle(0.5, 0.5, 0.5 * (60 - k) / 60.0, 16, rule == FillRule::NonZero && k % 2 == 1));

		family.push_back({std::string("30 annuli ") + (rule == FillRule::NonZero ? "nonzero" : "even-odd"), rings, rule, frameAround(rings), {}, {}});

		StressCase large = family.back();

		large.name += " at 200 px";
		large.frame = {0.3, 0.7, 200, FRAME_PIXELS, FRAME_PIXELS};
		family.push_back(large);
	}

	// Random quadratic soups: several self-intersecting contours, both rules.
	for(int i = 0; i < 24; i++) {
		Curves soup;

		for(int c = 0; c < 1 + i % 4; c++) {
			std::uniform_real_distribution<double> at(0.2, 0.8);
			soup = test::joined(soup, test::randomContour(rng, at(rng), at(rng), 0.4, 4 + (i * 7 + c) % 20));
		}

		family.push_back({"quadratic soup " + std::to_string(i), soup, i % 2 ? FillRule::EvenOdd : FillRule::NonZero, frameAround(soup), {}, {}});
	}

	// Overlapping contours, same and opposite directions, both rules.
	for(FillRule rule : {FillRule::NonZero, FillRule::EvenOdd}) {
		const Curves same = test::joined(test::joined(test::circle(0.35, 0.5, 0.3), test::circle(0.65, 0.5, 0.3)), test::rectangle(0.2, 0.35, 0.8, 0.65));
		const Curves opposite = test::joined(test::circle(0.4, 0.5, 0.35), test::circle(0.6, 0.5, 0.3, 16, true));
		const Curves coincident = test::joined(test::rectangle(0.1, 0.1, 0.9, 0.9), test::rectangle(0.1, 0.1, 0.9, 0.9));
		const char* suffix = rule == FillRule::NonZero ? " nonzero" : " even-odd";

		family.push_back({std::string("overlap same direction") + suffix, same, rule, frameAround(same), {}, {}});
		family.push_back({std::string("overlap opposite direction") + suffix, opposite, rule, frameAround(opposite), {}, {}});
		family.push_back({std::string("coincident contours") + suffix, coincident, rule, frameAround(coincident), {}, {}});
	}

	// Long band lists: a 500-curve star and a comb of 125 teeth (500 lines) that every
	// horizontal band crosses, with automatic and few bands.
	{
		const Curves star = test::randomContour(rng, 0.5, 0.5, 0.5, 500);
		std::vector<double> comb = {0, 0, 1, 0};

		for(int t = 124; t >= 0; t--) {
			comb.push_back((t + 0.75) / 125);
			comb.push_back(1);
			comb.push_back((t + 0.25) / 125);
			comb.push_back(1);
			comb.push_back((t + 0.25) / 125);
			comb.push_back(0.1);
			comb.push_back(t / 125.0);
			comb.push_back(0.1);
		}

		const Curves teeth = test::polygon(comb);

		for(const auto& [name, curves] : {std::pair{"500-curve star", star}, std::pair{"500-line comb", teeth}}) {
			StressCase c{name, curves, FillRule::NonZero, frameAround(curves), {}, {}};

			family.push_back(c);
			c.name += ", 2 bands";
			c.splitsX = c.splitsY = {Atlas::SPLIT_16};
			family.push_back(c);

			StressCase zoomed = c;

			zoomed.name = std::string(name) + " at 400 px";
			zoomed.frame = {0.45, 0.55, 400, FRAME_PIXELS, FRAME_PIXELS};
			family.push_back(zoomed);
		}
	}

	return family;
}

// Every `stride`-th case, starting at `first` (a quick subset for the default test suite).
inline Family subset(const Family& family, std::size_t stride, std::size_t first = 0) {
	Family picked;

	for(std::size_t i = first; i < family.size(); i += stride) picked.push_back(family[i]);

	return picked;
}

// Adds every case to `atlas` under the key "case<i>" (curves as authored).
inline void addCases(Atlas& atlas, const Family& family) {
	for(std::size_t i = 0; i < family.size(); i++) {
		Atlas::ShapeInfo info;

		info.curves = family[i].curves;
		info.autoMetrics = false;
		info.fillRule = family[i].rule;
		info.splitsX = family[i].splitsX;
		info.splitsY = family[i].splitsY;
		atlas.addShape("case" + std::to_string(i), info);
	}
}

} // namespace slughorn::stress
