#include "atlas/gradient_ramp.hpp"

#include <algorithm>
#include <cmath>

namespace slughorn {

namespace {

struct Premultiplied {
	double r, g, b, a;
};

Premultiplied premultiply(const Color& c) {
	const double a = c.a;

	return {c.r * a, c.g * a, c.b * a, a};
}

uint8_t toByte(double v) {
	return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
}

} // namespace

void appendGradientRamp(const GradientInfo& gradient, std::vector<uint8_t>& bytes) {
	std::vector<GradientStop> stops = gradient.stops;

	std::stable_sort(stops.begin(), stops.end(), [](const GradientStop& a, const GradientStop& b) { return a.t < b.t; });

	for(uint32_t i = 0; i < GRADIENT_RAMP_WIDTH; i++) {
		const double t = double(i) / double(GRADIENT_RAMP_WIDTH - 1);

		// The last stop with stop.t <= t, so the later of two equal stops wins past a hard edge.
		const auto after = std::upper_bound(stops.begin(), stops.end(), t,
			[](double value, const GradientStop& stop) { return value < double(stop.t); });

		Premultiplied c;

		if(after == stops.begin()) c = premultiply(stops.front().color);

		else if(after == stops.end()) c = premultiply(stops.back().color);

		else {
			const GradientStop& lo = *(after - 1);
			const GradientStop& hi = *after;
			const double f = (t - double(lo.t)) / (double(hi.t) - double(lo.t));
			const Premultiplied a = premultiply(lo.color);
			const Premultiplied b = premultiply(hi.color);

			c = {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f, a.a + (b.a - a.a) * f};
		}

		bytes.push_back(toByte(c.r));
		bytes.push_back(toByte(c.g));
		bytes.push_back(toByte(c.b));
		bytes.push_back(toByte(c.a));
	}
}

} // namespace slughorn
