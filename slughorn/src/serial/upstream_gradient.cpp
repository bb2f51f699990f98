// slughorn 1.x gradients (upstream-format.md; 1.x's slughorn.hpp documents the formulas its
// shader evaluates) mapped onto gradient.hpp's model:
//   linear         t = xx x + xy y + dx                       (transform = xx, yx, xy, yy, dx, dy)
//   radial         t = (|p - (dx, dy)| - inner_radius) / (xx - inner_radius)
//   affine_radial  t = |B (p - (dx, dy))| - inner_radius,     B = (xx xy; yx yy)
//   sweep          t = (atan2(y - dy, x - dx) - xx) / xy      (xx = start angle, xy = arc span)
// and 1.x's ramp: the stops sorted by t, end colors outside them, straight (not premultiplied)
// interpolation between them, then clamped t. Each becomes one of ours with the same colors at
// every point: the geometry maps exactly, and where ours needs another parameter (a reversed
// radial, a sweep whose seam and span differ from ours) the 1.x ramp is re-sampled at the knots
// of its colors through the affine map from our parameter to 1.x's.

#include "serial/upstream_gradient.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "atlas/gradient_ramp.hpp"

namespace slughorn::serial::detail {

namespace {

constexpr double PI = std::numbers::pi;
// Our ramp's texel spacing in t.
constexpr double RAMP_STEP = 1.0 / double(GRADIENT_RAMP_WIDTH - 1);
// 1.x's rasterizeGradients gives a segment between stops closer than this its first color.
constexpr double UPSTREAM_MIN_SEGMENT = 1e-9;

struct Straight {
	double r, g, b, a;
};

Straight straight(const Color& c) { return {c.r, c.g, c.b, c.a}; }

Color color(const Straight& c) { return {cv(c.r), cv(c.g), cv(c.b), cv(c.a)}; }

Straight mix(const Straight& x, const Straight& y, double f) {
	return {x.r + (y.r - x.r) * f, x.g + (y.g - x.g) * f, x.b + (y.b - x.b) * f, x.a + (y.a - x.a) * f};
}

// 1.x's ramp color at its parameter t (stops sorted by t): as its rasterizeGradients computes it,
// with t clamped as its ramp texture clamps.
Straight upstreamColor(const std::vector<GradientStop>& stops, double t) {
	t = std::clamp(t, 0.0, 1.0);

	if(t <= stops.front().t) return straight(stops.front().color);
	if(t >= stops.back().t) return straight(stops.back().color);

	std::size_t s = 0;

	while(!(t >= stops[s].t && t <= stops[s + 1].t)) s++;

	const double range = double(stops[s + 1].t) - double(stops[s].t);

	return mix(straight(stops[s].color), straight(stops[s + 1].color), range > UPSTREAM_MIN_SEGMENT ? (t - stops[s].t) / range : 0);
}

// Our stops for the 1.x ramp `stops` (sorted by t) seen through t1 = a t + b (t ours, a != 0).
// 1.x's colors are piecewise linear in t1 with knots at its stops and at the clamp (0, 1), so
// they are exactly our stops at those knots that fall inside [0, 1] plus the ends. Between two
// knots of different alpha and color, 1.x's straight interpolation is not our premultiplied one:
// there every texel of our ramp gets a stop of 1.x's color.
std::vector<GradientStop> remapStops(const std::vector<GradientStop>& stops, double a, double b) {
	// 1.x's knots in its t1: the clamp's two and the stops between (a hard edge's two colors in order).
	std::vector<GradientStop> upstream{{0, color(upstreamColor(stops, 0))}};

	for(const GradientStop& stop : stops)
		if(stop.t > 0 && stop.t < 1) upstream.push_back(stop);

	upstream.push_back({1, color(upstreamColor(stops, 1))});

	// A reversed map visits them backwards.
	if(a < 0) std::reverse(upstream.begin(), upstream.end());

	std::vector<GradientStop> knots{{0, color(upstreamColor(stops, b))}};

	for(const GradientStop& knot : upstream) {
		const double t = (double(knot.t) - b) / a;

		if(t > 0 && t < 1) knots.push_back({cv(t), knot.color});
	}

	knots.push_back({1, color(upstreamColor(stops, a + b))});

	std::vector<GradientStop> out;

	for(std::size_t k = 0; k < knots.size(); k++) {
		out.push_back(knots[k]);

		if(k + 1 == knots.size()) break;

		const Straight lo = straight(knots[k].color), hi = straight(knots[k + 1].color);
		const double from = knots[k].t, to = knots[k + 1].t;

		if(lo.a == hi.a || (lo.r == hi.r && lo.g == hi.g && lo.b == hi.b)) continue;

		for(double i = std::floor(from / RAMP_STEP) + 1; i * RAMP_STEP < to; i++)
			out.push_back({cv(i * RAMP_STEP), color(mix(lo, hi, (i * RAMP_STEP - from) / (to - from)))});
	}

	return out;
}

// The stops in file order.
std::vector<GradientStop> stopsOf(const Field& entry) {
	const Field stops = entry["stops"];
	const std::size_t n = stops.size();
	std::vector<GradientStop> out;

	for(std::size_t i = 0; i < n; i++) {
		const Field stop = stops.at(i);
		const Field c = stop["color"];

		if(c.size() != 4) c.fail("has " + std::to_string(c.size()) + " components, not 4");

		out.push_back({stop["t"].f32(), {c.at(0).f32(), c.at(1).f32(), c.at(2).f32(), c.at(3).f32()}});
	}

	return out;
}

} // namespace

std::variant<GradientInfo, NoEquivalent> importGradient(const Field& entry) {
	const std::string& type = entry["type"].str();
	const Field m = entry["transform"];

	if(m.size() != 6) m.fail("has " + std::to_string(m.size()) + " entries, not 6 (xx, yx, xy, yy, dx, dy)");

	const double xx = m.at(0).f32(), yx = m.at(1).f32(), xy = m.at(2).f32(), yy = m.at(3).f32();
	const double dx = m.at(4).f32(), dy = m.at(5).f32();
	const double inner = entry["inner_radius"].f32();
	std::vector<GradientStop> stops = stopsOf(entry);
	const Field stopsField = entry["stops"];

	for(std::size_t i = 0; i < stops.size(); i++) {
		const Color& c = stops[i].color;

		for(slug_t channel : {c.r, c.g, c.b, c.a})
			if(channel < 0 || channel > 1)
				return NoEquivalent{stopsField.path() + "[" + std::to_string(i) + "].color",
					"has a channel " + std::to_string(channel) + " outside [0, 1] (1.x clamps after interpolating; colors here are in [0, 1])"};
	}

	// 1.x sorts its stops when it builds its ramp (equal t values keep their order here), and
	// leaves the ramp row of a gradient without stops transparent.
	std::stable_sort(stops.begin(), stops.end(), [](const GradientStop& x, const GradientStop& y) { return x.t < y.t; });

	if(stops.empty()) stops.push_back({0, {0, 0, 0, 0}});

	if((type == "radial" || type == "affine_radial") && inner < 0)
		return NoEquivalent{entry["inner_radius"].path(), "is " + describe(entry["inner_radius"].json()) + ": a negative radius has no equivalent"};

	GradientInfo g;
	double a = 1, b = 0;

	if(type == "linear") {
		// Row y of ours is the perpendicular, which keeps the matrix invertible (1.x reads only row x).
		g.type = GradientInfo::Type::Linear;
		g.transform = {cv(xx), cv(-xy), cv(xy), cv(xx), cv(dx), 0};
	} else if(type == "radial") {
		// 1.x reads only the outer radius xx and the center (dx, dy).
		if(xx < 0) return NoEquivalent{m.at(0).path(), "is " + describe(m.at(0).json()) + ": a negative (outer) radius has no equivalent"};
		if(xx == inner) return NoEquivalent{m.at(0).path(), "the outer radius equals inner_radius (1.x divides by their difference)"};

		// An inner radius larger than the outer one runs the ramp inwards: ours, reversed.
		const double outer = std::max(xx, inner);

		g.type = GradientInfo::Type::Radial;
		g.transform = buildRadialGradientMatrix(cv(dx), cv(dy), cv(outer));
		g.innerRadius = cv(std::min(xx, inner) / outer);

		if(inner > xx) {
			a = -1;
			b = 1;
		}
	} else if(type == "affine_radial") {
		// t = |B (p - c)| - r0 is ours with the matrix scaled by 1 / (1 + r0) and innerRadius r0 / (1 + r0).
		const double k = 1 / (1 + inner);

		g.type = GradientInfo::Type::AffineRadial;
		g.transform = {cv(k * xx), cv(k * yx), cv(k * xy), cv(k * yy), cv(-k * (xx * dx + xy * dy)), cv(-k * (yx * dx + yy * dy))};
		g.innerRadius = cv(inner * k);
	} else if(type == "sweep") {
		if(xy == 0) return NoEquivalent{m.at(2).path(), "is 0: a sweep without an arc span has no parameter"};

		// A half turn about the center puts our seam (t = 0 at +x) on atan2's cut (-x), so our
		// t = (atan2 + pi) / (2 pi) over a full turn and 1.x's t1 = (2 pi t - pi - start) / span.
		g.type = GradientInfo::Type::Sweep;
		g.transform = {-1, 0, 0, -1, cv(dx), cv(dy)};
		a = 2 * PI / xy;
		b = (-PI - xx) / xy;
	} else {
		return NoEquivalent{entry["type"].path(), "is '" + type + "', not linear, radial, affine_radial or sweep"};
	}

	g.stops = remapStops(stops, a, b);

	if(const std::string problem = validateGradient(g); !problem.empty()) return NoEquivalent{m.path(), "gives no usable gradient: " + problem};

	return g;
}

} // namespace slughorn::serial::detail
