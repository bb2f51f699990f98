#include "slughorn/gradient.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace slughorn {

namespace {

bool allFinite(std::initializer_list<slug_t> values) {
	for(slug_t v : values)
		if(!std::isfinite(v)) return false;

	return true;
}

} // namespace

Matrix buildLinearGradientMatrix(slug_t x0, slug_t y0, slug_t x1, slug_t y1) {
	if(!allFinite({x0, y0, x1, y1})) throw std::invalid_argument("buildLinearGradientMatrix: non-finite endpoint");

	const double dx = double(x1) - double(x0);
	const double dy = double(y1) - double(y0);
	const double len2 = dx * dx + dy * dy;

	if(len2 == 0.0) throw std::invalid_argument("buildLinearGradientMatrix: the two endpoints coincide");

	// Row x projects onto the axis (p0 -> 0, p1 -> 1); row y is the perpendicular, keeping the
	// matrix invertible.
	const double ux = dx / len2;
	const double uy = dy / len2;

	return {cv(ux), cv(-uy), cv(uy), cv(ux),
		cv(-(ux * double(x0) + uy * double(y0))),
		cv(uy * double(x0) - ux * double(y0))};
}

Matrix buildRadialGradientMatrix(slug_t cx, slug_t cy, slug_t r) {
	if(!allFinite({cx, cy, r}) || !(r > 0)) throw std::invalid_argument("buildRadialGradientMatrix: the radius must be finite and > 0");

	const double inv = 1.0 / double(r);

	return {cv(inv), 0, 0, cv(inv), cv(-double(cx) * inv), cv(-double(cy) * inv)};
}

Matrix buildSweepGradientMatrix(slug_t cx, slug_t cy, slug_t startAngle, slug_t arcSpan) {
	const double span = std::fabs(double(arcSpan));

	if(!allFinite({cx, cy, startAngle, arcSpan}) || span == 0.0 || span > 2.0 * std::numbers::pi + 1e-6)
		throw std::invalid_argument("buildSweepGradientMatrix: arcSpan must be finite with 0 < |arcSpan| <= 2 pi");

	// q = k * F * R(-start) * (p - c): the start direction maps to +x, a clockwise span is a
	// reflection (F), and the uniform scale k = 2 pi / span carries the span (see GradientInfo).
	const double k = 2.0 * std::numbers::pi / span;
	const double flip = arcSpan < 0 ? -1.0 : 1.0;
	const double c = std::cos(double(startAngle));
	const double s = std::sin(double(startAngle));
	const double xx = k * c;
	const double xy = k * s;
	const double yx = -k * s * flip;
	const double yy = k * c * flip;

	return {cv(xx), cv(yx), cv(xy), cv(yy),
		cv(-(xx * double(cx) + xy * double(cy))),
		cv(-(yx * double(cx) + yy * double(cy)))};
}

std::string validateGradient(const GradientInfo& gradient) {
	std::ostringstream why;

	if(gradient.stops.empty()) return "it has no stops";

	for(std::size_t i = 0; i < gradient.stops.size(); i++) {
		const GradientStop& stop = gradient.stops[i];
		const Color& c = stop.color;

		if(!std::isfinite(stop.t) || stop.t < 0 || stop.t > 1) {
			why << "stop " << i << " has t = " << stop.t << ", outside [0, 1]";
			return why.str();
		}

		for(slug_t channel : {c.r, c.g, c.b, c.a}) {
			if(!std::isfinite(channel) || channel < 0 || channel > 1) {
				why << "stop " << i << " has a color channel " << channel << " outside [0, 1]";
				return why.str();
			}
		}
	}

	if(!gradient.transform.inverse()) return "its transform is singular or not finite";

	const bool radial = gradient.type == GradientInfo::Type::Radial || gradient.type == GradientInfo::Type::AffineRadial;

	if(!std::isfinite(gradient.innerRadius) || gradient.innerRadius < 0 || gradient.innerRadius > MAX_FOCAL_REACH) {
		why << "its innerRadius " << gradient.innerRadius << " is outside [0, " << MAX_FOCAL_REACH << "]";
		return why.str();
	}

	if(!std::isfinite(gradient.focalX) || !std::isfinite(gradient.focalY) || std::fabs(gradient.focalX) > MAX_FOCAL_REACH ||
		std::fabs(gradient.focalY) > MAX_FOCAL_REACH) {
		why << "its focal point (" << gradient.focalX << ", " << gradient.focalY << ") is not finite or beyond " << MAX_FOCAL_REACH
			<< " radii";
		return why.str();
	}

	if(!radial && gradient.offCenter()) return "a focal point belongs to radial gradients only";

	if(radial && !gradient.offCenter() && gradient.innerRadius == 1)
		return "its start and end circles coincide";

	return {};
}

double spreadParameter(GradientInfo::Spread spread, double t) {
	// No period of an infinite t can be told (inf - floor(inf) is NaN): the first stop's.
	if(spread != GradientInfo::Spread::Pad && !std::isfinite(t)) return 0;

	switch(spread) {
	case GradientInfo::Spread::Reflect: {
		const double period = t - 2 * std::floor(t / 2);

		return period > 1 ? 2 - period : period;
	}
	case GradientInfo::Spread::Repeat: return t - std::floor(t);
	case GradientInfo::Spread::Pad: break;
	}

	return std::clamp(t, 0.0, 1.0);
}

} // namespace slughorn
